#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "roadmap/RoomsPairs.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(PairGenerator, BoundsHoldAgainstFastMarching)
{
    const auto rm = rooms();
    const PairDataset data = PairGenerator(rm).generate(few(100));
    data.check();
    PairOptions paper = few(100);  // the same pairs with the paper's unshrunk lower bound
    paper.lowerStretch = 1;
    const PairDataset unshrunk = PairGenerator(rm).generate(paper);
    const FastMarching fm(rm->field(), 320);
    int upperOk = 0, lowerOk = 0, unshrunkOk = 0;
    std::vector<double> ratio;
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(data.size()); ++i)
    {
        const Eigen::VectorXd s = data.start.col(i).cast<double>(), g = data.goal.col(i).cast<double>();
        const double truth = fm.solve(g)->time(s);
        ASSERT_TRUE(std::isfinite(truth));
        upperOk += data.upper[i] >= 0.98 * truth;
        lowerOk += data.lower[i] <= 1.02 * truth;
        unshrunkOk += unshrunk.lower[i] <= 1.02 * truth;
        ratio.push_back(data.upper[i] / truth);
        EXPECT_GE(data.lower[i], (s - g).norm() - 1e-4);
        EXPECT_LE(data.lower[i], data.upper[i]);
    }
    EXPECT_GE(upperOk, 99);  // a real path: never (beyond FMM's own error) below the optimum
    // Graph times overestimate, so the paper's bound (d_G less the joins) is often above the optimum;
    // shrunk by the stretch it holds nearly always (benchmarks/results/roadmap/roadmap.md has both per
    // scene).
    EXPECT_GE(lowerOk, 95);
    EXPECT_LT(unshrunkOk, lowerOk - 10);
    RecordProperty("lower_bound_holds", lowerOk);
    RecordProperty("unshrunk_lower_bound_holds", unshrunkOk);
    std::nth_element(ratio.begin(), ratio.begin() + 50, ratio.end());
    EXPECT_GT(ratio[50], 1.0);
    EXPECT_LT(ratio[50], 1.5);
}

// One free pocket of 4e-5 of the bounds: uniform free ends would cost 25,000 draws each (the default 80,000
// ends took minutes); they are drawn inside the roadmap's spheres, free, and the plan says so.
TEST(PairGenerator, FreeEndsInATinyPocketComeFromTheSpheres)
{
    const auto pocket = loadScene(std::string(OMPL_HNT_TEST_DATA) + "/pocket.json");
    const auto rm = SphereRoadmap::build(std::make_shared<SpeedField>(pocket));
    PairOptions o = few(2000);
    o.freeShare = 1;
    const PairGenerator generator(rm);
    const PairGenerator::FreeEnds plan = generator.freeEnds(o);
    EXPECT_TRUE(plan.insideSpheres);
    EXPECT_LT(plan.freeShare, 1e-3);
    const PairDataset data = generator.generate(o);
    data.check();
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(data.size()); ++i)
    {
        EXPECT_TRUE(pocket->isValid(data.start.col(i).cast<double>())) << i;
        EXPECT_TRUE(pocket->isValid(data.goal.col(i).cast<double>())) << i;
    }
    EXPECT_FALSE(PairGenerator(rooms()).freeEnds(o).insideSpheres);
}

TEST(PairGenerator, EndsCarrySpeedAndLieInTheirSpheres)
{
    const auto rm = rooms();
    const PairDataset data = PairGenerator(rm).generate(few(300));
    const SpeedField& field = rm->field();
    for (Eigen::Index i = 0; i < 300; ++i)
    {
        const Eigen::VectorXd s = data.start.col(i).cast<double>();
        Eigen::VectorXd g;
        EXPECT_NEAR(data.speedStart[i], field.speed(s, &g), 1e-6);
        EXPECT_NEAR((data.gradientStart.col(i).cast<double>() - g).norm(), 0.0, 1e-5);
        EXPECT_TRUE(field.scene().isValid(s));
        EXPECT_TRUE(rm->index().contains(s));
    }
}

// Pairs focused on two nodes (as a repair focuses them where the edit is): every node-drawn pair starts in
// one of their spheres; a share of a half leaves the other sources where they were.
TEST(PairGenerator, FocusedPairsStartAtTheFocusNodes)
{
    const auto rm = rooms();
    PairOptions o = few(400);
    o.freeShare = 0;
    o.focusNodes = {5, 77};
    o.focusShare = 1;
    auto startsInFocus = [&](const PairDataset& data)
    {
        int n = 0;
        for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(data.size()); ++i)
            n += std::any_of(o.focusNodes.begin(), o.focusNodes.end(),
                             [&](std::uint32_t k) {
                                 return (data.start.col(i).cast<double>() - rm->centers().col(k)).norm() <=
                                        rm->radii()[k] + 1e-5;
                             });
        return n;
    };
    EXPECT_EQ(startsInFocus(PairGenerator(rm).generate(o)), 400);
    o.focusShare = 0.5;
    const int half = startsInFocus(PairGenerator(rm).generate(o));
    EXPECT_GE(half, 190);
    EXPECT_LT(half, 300);
    o.focusNodes = {static_cast<std::uint32_t>(rm->size())};
    EXPECT_THROW(PairGenerator(rm).generate(o), ArgumentError);
}

TEST(PairGenerator, SameSeedSamePairsOnAnyThreadCount)
{
    const auto rm = rooms();
    const PairGenerator gen(rm);
    omp_set_num_threads(1);
    const PairDataset one = gen.generate(few(500));
    omp_set_num_threads(2);
    const PairDataset two = gen.generate(few(500));
    EXPECT_EQ(one.start, two.start);
    EXPECT_EQ(one.upper, two.upper);
    PairOptions other = few(500);
    other.seed = 2;
    EXPECT_NE(gen.generate(other).start, one.start);
}

TEST(PairGenerator, VolumeWeightingMovesPairsAwayFromWallsAndMixedWeightingHalfway)
{
    const auto rm = rooms();
    PairOptions o = few(2000);
    o.nearShare = 0;
    auto meanSpeed = [&](NodeWeighting w)
    {
        o.weighting = w;
        return PairGenerator(rm).generate(o).speedStart.mean();
    };
    const float uniform = meanSpeed(NodeWeighting::Uniform), volume = meanSpeed(NodeWeighting::Volume),
                mixed = meanSpeed(NodeWeighting::Mixed);
    EXPECT_GT(volume, uniform + 0.05);
    EXPECT_GT(mixed, uniform + 0.02);
    EXPECT_LT(mixed, volume - 0.02);
}

TEST(PairGenerator, FreeShareDrawsEndsUniformlyInFreeSpaceWithBoundsThatHold)
{
    const auto rm = rooms();
    PairOptions o = few(400);
    o.freeShare = 0.5;
    const PairDataset data = PairGenerator(rm).generate(o);
    data.check();
    const PairDataset nodesOnly = PairGenerator(rm).generate(few(400));
    // The node-drawn half is unchanged; the free half reaches the open rooms the nodes leave out.
    EXPECT_EQ(data.start.leftCols(200), nodesOnly.start.leftCols(200));
    EXPECT_GT(data.speedStart.tail(200).mean(), nodesOnly.speedStart.tail(200).mean() + 0.15f);
    const FastMarching fm(rm->field(), 320);
    int routed = 0, bounded = 0;
    for (Eigen::Index i = 200; i < 400; ++i)
    {
        const Eigen::VectorXd s = data.start.col(i).cast<double>(), g = data.goal.col(i).cast<double>();
        EXPECT_GE(rm->field().scene().clearance(s), rm->field().dMin());
        EXPECT_GE(rm->field().scene().clearance(g), rm->field().dMin());
        if (i >= 230 || !std::isfinite(data.upper[i]))  // FMM solves for 30 of them
            continue;
        ++routed;
        const double truth = fm.solve(g)->time(s);
        bounded += data.upper[i] >= 0.98 * truth && data.lower[i] <= 1.02 * truth;
    }
    EXPECT_GE(routed, 25);
    EXPECT_GE(bounded, routed - 2);
}

TEST(PairGenerator, FreeEndsOfAnArmWhoseClearanceNeverReachesDMinAreStillUniformStates)
{
    // The UR5's links pass within d_min (in metres, 0.031) of each other everywhere: free ends must not wait
    // 100,000 draws each and then fall back to roadmap node centres.
    const std::string ur5 = std::string(OMPL_HNT_SHARED_DATA) + "/vamp_mbm/ur5";
    if (!std::filesystem::exists(ur5 + "/ur5_spherized.urdf"))
        GTEST_SKIP() << "no " << ur5;
    UrdfRobotOptions ro;
    ro.urdf = ur5 + "/ur5_spherized.urdf";
    ro.srdf = std::string(OMPL_HNT_ROBOTS_DIR) + "/ur5_spherized.srdf";
    ro.disableDefaultCollisions = true;
    const auto scene = loadArmScene(std::make_shared<const UrdfRobot>(ro),
                                    ur5 + "/problems_extracted/problems/box_ur5/scene0001.yaml");
    SphereRoadmapOptions small;
    small.maxNodes = 200;
    const auto rm = SphereRoadmap::build(std::make_shared<SpeedField>(scene), small);
    PairOptions o;
    o.pairs = 40;
    o.sources = 8;
    o.freeShare = 1.0;
    const PairDataset data = PairGenerator(rm).generate(o);
    int atNodes = 0;
    for (Eigen::Index i = 0; i < data.start.cols(); ++i)
    {
        const Eigen::VectorXd s = data.start.col(i).cast<double>();
        EXPECT_GT(scene->clearance(s), 0.0);
        for (std::size_t n = 0; n < rm->size(); ++n)
            atNodes += (rm->centers().col(static_cast<Eigen::Index>(n)) - s).norm() < 1e-5;
    }
    EXPECT_EQ(atNodes, 0);
}

TEST(PairGenerator, DistanceUniformPairs)
{
    const auto rm = rooms();
    const PairDataset data = PairGenerator(rm).distanceUniform(300, 3, 0.3);
    data.check();
    int nearObstacles = 0;
    for (Eigen::Index i = 0; i < 300; ++i)
    {
        EXPECT_LE((data.start.col(i) - data.goal.col(i)).norm(), 0.3 * 30 + 1e-4);
        EXPECT_TRUE(rm->field().scene().isValid(data.goal.col(i).cast<double>()));
        nearObstacles += data.speedStart[i] < 1.0f;
    }
    EXPECT_GT(nearObstacles, 150);
}

TEST(PairGenerator, PairsAcrossComponentsHaveNoUpperBound)
{
    test::TempDir dir;
    const auto split = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]],
        "obstacles": [{"type": "box", "center": [5,5], "size": [0.5,10]}]})");
    const PairGenerator gen(SphereRoadmap::build(std::make_shared<SpeedField>(split)));
    const PairBounds b = gen.bounds(Eigen::Vector2d(2, 5), Eigen::Vector2d(8, 5));
    EXPECT_TRUE(std::isinf(b.upper));
    EXPECT_DOUBLE_EQ(b.lower, 6.0);
    EXPECT_TRUE(std::isfinite(gen.bounds(Eigen::Vector2d(2, 5), Eigen::Vector2d(2, 8)).upper));
}
