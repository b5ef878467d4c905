#include <gtest/gtest.h>

#include <algorithm>
#include <queue>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/scene/FreeStateSampler.h"

using namespace ompl_hnt;

namespace
{
    // 8-connected Dijkstra over the same nodes and speeds: a path on the lattice, hence an upper bound of
    // the continuous travel time (to within discretisation), never shorter than it by more than 1/cos(22.5).
    std::vector<double> dijkstra8(const FastMarching& fm, std::size_t source)
    {
        const RegularGrid& g = fm.grid();
        std::vector<double> t(g.size(), std::numeric_limits<double>::infinity());
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        t[source] = 0;
        open.push({0, source});
        while (!open.empty())
        {
            const auto [ti, i] = open.top();
            open.pop();
            if (ti > t[i])
                continue;
            g.forEachNeighbour(i,
                               [&, i = i, ti = ti](std::size_t j)
                               {
                                   if (fm.speed()[j] <= 0)
                                       return;
                                   const double length = (g.position(j) - g.position(i)).norm();
                                   const double tj =
                                       ti + length * 0.5 * (1 / fm.speed()[i] + 1 / fm.speed()[j]);
                                   if (tj < t[j])
                                   {
                                       t[j] = tj;
                                       open.push({tj, j});
                                   }
                               });
        }
        return t;
    }
}  // namespace

TEST(FastMarching, EmptyDomainGivesEuclideanDistance)
{
    test::TempDir dir;
    const auto scene = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]]})");
    const FastMarching fm(SpeedField(scene), 200);
    const Eigen::Vector2d source(3.3, 4.1);
    const TimeGrid t = *fm.solve(source);
    double worst = 0;
    for (const Eigen::Vector2d& q :
         {Eigen::Vector2d(9, 9), Eigen::Vector2d(0.5, 9.5), Eigen::Vector2d(9.7, 0.2),
          Eigen::Vector2d(3.3, 8), Eigen::Vector2d(6, 4.1)})
    {
        const double exact = (q - source).norm();
        worst = std::max(worst, std::abs(t.time(q) - exact) / exact);
        const Eigen::VectorXd g = t.gradient(q);
        EXPECT_GT(g.normalized().dot((q - source).normalized()), 0.999) << q.transpose();
        EXPECT_NEAR(g.norm(), 1.0, 0.02);
    }
    EXPECT_LT(worst, 0.01);
}

TEST(FastMarching, ThreeDimensionalEmptyDomain)
{
    test::TempDir dir;
    const auto scene = test::jsonScene(dir, R"({"dimension": 3, "bounds": [[0,4],[0,4],[0,2]]})");
    const FastMarching fm(SpeedField(scene), 64);
    EXPECT_EQ(fm.grid().counts(), (std::vector<int>{64, 64, 32}));
    const TimeGrid t = *fm.solve(Eigen::Vector3d(0.5, 0.5, 0.5));
    const Eigen::Vector3d q(3.5, 3.0, 1.5);
    EXPECT_NEAR(t.time(q), (q - Eigen::Vector3d(0.5, 0.5, 0.5)).norm(), 0.015 * 4.03);
}

TEST(FastMarching, ObstaclesAgreeWithDijkstraBounds)
{
    const auto scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=3");
    const FastMarching fm(SpeedField(scene), 160);
    FreeStateSampler sampler(scene, 5, SpeedField(scene).dMin());
    const Eigen::VectorXd source = sampler.sample();
    const TimeGrid t = *fm.solve(source);
    const std::vector<double> upper = dijkstra8(fm, fm.grid().nearestNode(source));
    // First-order steps next to walls and door posts may overshoot the lattice path a little.
    std::vector<double> ratios;
    for (std::size_t i = 0; i < fm.grid().size(); i += 37)
    {
        if (!std::isfinite(upper[i]) || upper[i] < 5.0)
            continue;
        ratios.push_back(t.times()[i] / upper[i]);
        EXPECT_LE(ratios.back(), 1.02) << i;
        EXPECT_GE(ratios.back(), 1.0 / 1.0824 * 0.99) << i;
    }
    ASSERT_GT(ratios.size(), 100u);
    std::nth_element(ratios.begin(), ratios.begin() + ratios.size() / 2, ratios.end());
    EXPECT_LT(ratios[ratios.size() / 2], 1.0);  // typically below the lattice path: FMM cuts corners
    EXPECT_GT(ratios[ratios.size() / 2], 0.93);
}

TEST(FastMarching, WallsBlockAndUnreachableIsInfinite)
{
    test::TempDir dir;
    // A wall from y = 0 to y = 8 at x = 5: from (2,2) to (8,2) the way leads round the end of the wall.
    const auto scene = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]],
        "obstacles": [{"type": "box", "center": [5,4], "size": [0.5,8]}]})");
    const FastMarching fm(SpeedField(scene, 1e-3, 2e-3), 256);  // speed 1 nearly everywhere
    const TimeGrid t = *fm.solve(Eigen::Vector2d(2, 2));
    const double around = (Eigen::Vector2d(4.75, 8) - Eigen::Vector2d(2, 2)).norm() + 0.5 +
                          (Eigen::Vector2d(8, 2) - Eigen::Vector2d(5.25, 8)).norm();
    EXPECT_NEAR(t.time(Eigen::Vector2d(8, 2)), around, 0.02 * around);

    const auto closed = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]],
        "obstacles": [{"type": "box", "center": [5,5], "size": [0.5,10]}]})");
    const TimeGrid u = *FastMarching(SpeedField(closed), 128).solve(Eigen::Vector2d(2, 2));
    EXPECT_TRUE(std::isinf(u.time(Eigen::Vector2d(8, 2))));
}

TEST(FastMarching, StopsWhenAskedAndRejectsBadSources)
{
    const auto scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=1");
    const FastMarching fm(SpeedField(scene), 128);
    EXPECT_FALSE(fm.solve(Eigen::Vector2d(5, 5), [] { return true; }).has_value());
    EXPECT_THROW(fm.solve(Eigen::Vector2d(-1, 5)), ArgumentError);
    EXPECT_THROW(fm.solve(Eigen::Vector3d(1, 1, 1)), ArgumentError);
    EXPECT_THROW(FastMarching(fm.grid(), std::vector<double>(3, 1.0)), ArgumentError);
    EXPECT_THROW(RegularGrid(scene->bounds(), 1), ArgumentError);
}
