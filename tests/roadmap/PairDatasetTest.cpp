#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "roadmap/RoomsPairs.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(PairDataset, RoundTripAndBadFiles)
{
    test::TempDir dir;
    const PairDataset data = PairGenerator(rooms()).generate(few(200));
    const std::string path = dir.path("pairs.hntp");
    data.save(path);
    const PairDataset back = PairDataset::load(path);
    EXPECT_EQ(back.start, data.start);
    EXPECT_EQ(back.gradientGoal, data.gradientGoal);
    EXPECT_EQ(back.upper, data.upper);
    EXPECT_EQ(back.lower, data.lower);
    EXPECT_THROW(PairDataset::load(dir.file("x.hntp", "HNTPAIR1 but nothing else")), FileError);
    EXPECT_THROW(PairDataset::load(dir.path("missing.hntp")), FileError);
    EXPECT_THROW(PairGenerator(rooms()).generate(few(0)), ArgumentError);
    PairOptions bad = few(10);
    bad.nearShare = 1.5;
    EXPECT_THROW(PairGenerator(rooms()).generate(bad), ArgumentError);
    bad = few(10);
    bad.freeShare = std::nan("");
    EXPECT_THROW(PairGenerator(rooms()).generate(bad), ArgumentError);
    for (const double stretch : {0.9, std::nan(""), std::numeric_limits<double>::infinity()})
    {
        bad = few(10);
        bad.lowerStretch = stretch;
        EXPECT_THROW(PairGenerator(rooms()).generate(bad), ArgumentError) << stretch;
    }
}
