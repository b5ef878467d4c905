#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>

#include <cmath>
#include <limits>
#include <random>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/scene/MotionCheck.h"

using namespace ompl_hnt;

namespace
{
    // A wall 0.02 thick across a 10 x 10 square: thinner than a step of the default resolution (0.01 of
    // the diagonal, 0.14), thicker than one of 0.001.
    std::shared_ptr<const Scene> thinWall(const test::TempDir& dir)
    {
        return test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]],
            "obstacles": [{"type": "box", "center": [5,5], "size": [0.02,10]}]})");
    }
}  // namespace

TEST(MotionCheck, ParsesExactAndDiscreteWithOrWithoutAResolution)
{
    EXPECT_FALSE(MotionCheck::parse("exact", "--motion-check").isDiscrete());
    EXPECT_EQ(MotionCheck::parse("discrete", "--motion-check").resolution(1.0),
              MotionCheck::kDefaultResolution);
    const MotionCheck fine = MotionCheck::parse("discrete:0.005", "--motion-check");
    EXPECT_TRUE(fine.isDiscrete());
    EXPECT_EQ(fine.resolution(30.0), 0.005);
    EXPECT_EQ(fine.name(), "discrete:0.005");
    EXPECT_EQ(MotionCheck::parse(fine.name(), "x").resolution(30.0), 0.005);
    EXPECT_EQ(MotionCheck().name(), "exact");
}

TEST(MotionCheck, ParsesStatesPerUnitOfDistanceWhateverTheBounds)
{
    const MotionCheck vamp = MotionCheck::parse("discrete/32", "--motion-check");
    EXPECT_TRUE(vamp.isDiscrete());
    EXPECT_EQ(vamp.longestSegment(30.0), 1.0 / 32);
    EXPECT_EQ(vamp.longestSegment(2.0), 1.0 / 32);
    EXPECT_DOUBLE_EQ(vamp.resolution(2.0), 1.0 / 64);
    EXPECT_EQ(vamp.resolution(0.01), 1.0);  // OMPL's resolution is at most 1
    EXPECT_EQ(vamp.name(), "discrete/32");
    EXPECT_EQ(MotionCheck::parse(vamp.name(), "x").longestSegment(1.0), 1.0 / 32);
    for (const char* bad :
         {"discrete/0", "discrete/0.5", "discrete/-3", "discrete/nan", "discrete/", "discrete/2e6"})
        EXPECT_THROW(MotionCheck::parse(bad, "--motion-check"), ArgumentError) << bad;
}

TEST(MotionCheck, RefusesAResolutionThatIsNotInZeroToOneAndOtherWordsNamingTheOption)
{
    for (const char* bad : {"discrete:0", "discrete:-0.01", "discrete:nan", "discrete:inf", "discrete:1.5",
                            "discrete:", "discrete:0.01x", "discrete0.01", "fast", "", "EXACT"})
    {
        try
        {
            MotionCheck::parse(bad, "--motion-check");
            ADD_FAILURE() << "accepted '" << bad << "'";
        }
        catch (const ArgumentError& e)
        {
            EXPECT_NE(std::string(e.what()).find("--motion-check"), std::string::npos) << e.what();
        }
    }
    EXPECT_THROW(MotionCheck::discrete(0.0), ArgumentError);
    EXPECT_THROW(MotionCheck::discrete(std::nan("")), ArgumentError);
}

TEST(MotionCheck, TheDiscreteCheckStepsOverAThinWallThatTheExactOneNeverCrosses)
{
    test::TempDir dir;
    const auto exact = thinWall(dir);
    const auto coarse = exact->withMotionCheck(MotionCheck::discrete(0.01));
    const auto fine = exact->withMotionCheck(MotionCheck::discrete(0.001));
    EXPECT_EQ(coarse->fingerprint(), exact->fingerprint());
    // 58 segments of 0.1414: states at x = 4.96 and 5.10, none at the wall (nor at the middle or the
    // quarters, where a segment's check looks first).
    const Eigen::Vector2d a(1, 5), b(9.2, 5);
    EXPECT_FALSE(exact->isSegmentValid(a, b));
    EXPECT_TRUE(coarse->isSegmentValid(a, b));
    EXPECT_FALSE(fine->isSegmentValid(a, b));
    EXPECT_NEAR(fine->segmentValidFraction(a, b, 0), 3.99 / 8.2, 0.0142 / 8.2);
    // The roadmap's edge times follow the scene's check too.
    EXPECT_EQ(SpeedField(exact).freeSegmentTime(a, b), std::numeric_limits<double>::infinity());
    EXPECT_TRUE(std::isfinite(SpeedField(coarse).freeSegmentTime(a, b)));
    EXPECT_EQ(SpeedField(fine).freeSegmentTime(a, b), std::numeric_limits<double>::infinity());
}

TEST(MotionCheck, TheDiscreteSceneAndOmplsDiscreteMotionValidatorAgreeOnRandomMotions)
{
    test::TempDir dir;
    const auto scene = thinWall(dir)->withMotionCheck(MotionCheck::discrete(0.01));
    const auto si = makeSpaceInformation(scene);
    EXPECT_EQ(si->getStateValidityCheckingResolution(), 0.01);
    const auto omplOwn = std::make_shared<ompl::base::DiscreteMotionValidator>(si);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> coordinate(0.0, 10.0);
    ompl::base::ScopedState<> s1(si), s2(si), last(si);
    int blocked = 0, steppedOver = 0;
    for (int i = 0; i < 500; ++i)
    {
        Eigen::Vector2d a(coordinate(rng), coordinate(rng)), b(coordinate(rng), coordinate(rng));
        if (!scene->isValid(a))
            continue;
        vectorToState(a, s1.get());
        vectorToState(b, s2.get());
        const bool valid = scene->isSegmentValid(a, b);
        ASSERT_EQ(omplOwn->checkMotion(s1.get(), s2.get()), valid) << i;
        ASSERT_EQ(si->checkMotion(s1.get(), s2.get()), valid) << i;
        std::pair<ompl::base::State*, double> lastValid{last.get(), 0.0}, ours{last.get(), 0.0};
        ASSERT_EQ(omplOwn->checkMotion(s1.get(), s2.get(), lastValid), valid) << i;
        ASSERT_EQ(si->checkMotion(s1.get(), s2.get(), ours), valid) << i;
        if (!valid)
        {
            EXPECT_NEAR(lastValid.second, scene->segmentValidFraction(a, b, 0), 1e-12) << i;
            EXPECT_NEAR(ours.second, lastValid.second, 1e-12) << i;
        }
        blocked += !valid;
        steppedOver += valid && (a.x() - 5) * (b.x() - 5) < 0;
    }
    EXPECT_GT(blocked, 50);
    EXPECT_GT(steppedOver, 10);  // what the exact check is for
}

TEST(MotionCheck, AnExactSceneGetsTheClearanceValidatorThatNeverCrossesTheWall)
{
    test::TempDir dir;
    const auto scene = thinWall(dir);
    const auto si = makeSpaceInformation(scene);
    ompl::base::ScopedState<> s1(si), s2(si);
    for (double y = 0.5; y < 10; y += 0.5)
    {
        vectorToState(Eigen::Vector2d(1, y), s1.get());
        vectorToState(Eigen::Vector2d(9, 10 - y), s2.get());
        EXPECT_FALSE(si->checkMotion(s1.get(), s2.get())) << y;
    }
}
