#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/scene/FreeStateSampler.h"

using namespace ompl_hnt;

TEST(FreeStateSampler, DrawsStatesWithTheClearanceAskedForAndTheSameOnesFromTheSameSeed)
{
    const auto scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=1");
    FreeStateSampler a(scene, 3, 0.5), b(scene, 3, 0.5);
    for (int i = 0; i < 50; ++i)
    {
        const Eigen::VectorXd q = a.sample();
        EXPECT_GT(scene->clearance(q), 0.5);
        EXPECT_EQ(q, b.sample());
    }
}

TEST(FreeStateSampler, AClearanceNoStateHasFallsBackToAnyFreeState)
{
    // What an arm meets: d_min in joint units, clearance in metres that never reaches it.
    const auto scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=1");
    FreeStateSampler sampler(scene, 3, 1e6);
    for (int i = 0; i < 10; ++i)
        EXPECT_TRUE(scene->isValid(sampler.sample()));
}

TEST(FreeStateSampler, ASceneWithoutFreeSpaceIsAnError)
{
    const auto scene = loadScene(std::string(OMPL_HNT_TEST_DATA) + "/solid.json");
    FreeStateSampler sampler(scene, 1, 0.0);
    EXPECT_THROW(sampler.sample(30000), ArgumentError);
}
