#include <gtest/gtest.h>

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "TestUtil.h"
#include "ompl_hnt/ompl/ClearanceMotionValidator.h"
#include "ompl_hnt/ompl/SceneSpace.h"

using namespace ompl_hnt;

namespace ob = ompl::base;

TEST(ClearanceMotionValidator, CatchesAThinWallThatCoarseStepsMiss)
{
    test::TempDir dir;
    const auto scene = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]],
        "obstacles": [{"type": "box", "center": [5,5], "size": [0.01,4]}]})");
    auto si = makeSpaceInformation(scene);
    ob::ScopedState<> a(si), b(si), c(si);
    vectorToState(Eigen::Vector2d(1, 5), a.get());
    vectorToState(Eigen::Vector2d(9, 5), b.get());
    vectorToState(Eigen::Vector2d(9, 9.5), c.get());  // passes 0.25 above the wall
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
    EXPECT_TRUE(si->checkMotion(a.get(), c.get()));
    std::pair<ob::State*, double> last{si->allocState(), 0.0};
    EXPECT_FALSE(si->checkMotion(a.get(), b.get(), last));
    EXPECT_NEAR(last.second, (5 - 0.005 - 1) / 8.0, 1e-6);
    EXPECT_TRUE(si->isValid(last.first));
    si->freeState(last.first);
}

TEST(ClearanceMotionValidator, AMotionThatLeavesTheBoundsIsInvalid)
{
    // Open space beyond the bounds has no obstacles: the clearance alone would let the motion through.
    test::TempDir dir;
    const auto scene =
        test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]], "obstacles": []})");
    const Eigen::Vector2d inside(5, 5), outside(5, 10.5);
    EXPECT_FALSE(scene->isSegmentValid(inside, outside));
    EXPECT_NEAR(scene->segmentValidFraction(inside, outside, 1e-9), 5.0 / 5.5, 1e-9);
    EXPECT_TRUE(scene->isSegmentValid(inside, Eigen::Vector2d(5, 10)));
    auto si = makeSpaceInformation(scene);
    ob::ScopedState<> a(si), b(si);
    vectorToState(inside, a.get());
    vectorToState(outside, b.get());
    EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
}
