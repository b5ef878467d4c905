#include <gtest/gtest.h>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/nn/TimeNetwork.h"

using namespace ompl_hnt;

TEST(Architecture, RefusesShapesWhoseWeightsWouldNotFitInMemory)
{
    nn::Architecture a;
    EXPECT_NO_THROW(a.check());
    EXPECT_EQ(a.parameterCount(), static_cast<std::uint64_t>(nn::TimeNetwork<float>(a).parameters().size()));
    a.frequencies = 4096;  // what a hostile model header declared: 2 GB of weights per block
    a.blocks = 64;
    a.headWidth = 8192;
    EXPECT_THROW(a.check(), ArgumentError);
    a = nn::Architecture();
    a.frequencies = 2048;
    a.blocks = 32;
    EXPECT_GT(a.parameterCount(), nn::Architecture::kMaxParameters);
    EXPECT_THROW(a.check(), ArgumentError);
}
