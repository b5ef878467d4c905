#include <gtest/gtest.h>

#include <random>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/CollisionWorld.h"

using namespace ompl_hnt;

namespace
{
    double boxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi)
    {
        return (p.cwiseMax(lo).cwiseMin(hi) - p).norm();
    }
}  // namespace

TEST(CollisionWorld, PlanarDistancesMatchHandComputedOnes)
{
    const CollisionWorld world(2, {Obstacle::box({5, 5, 0}, {2, 4, 0}), Obstacle::sphere({0, 0, 0}, 1.0)});
    Eigen::Vector3d nearest;
    EXPECT_NEAR(world.distance({9, 5, 0}, &nearest), 3.0, 1e-9);
    EXPECT_NEAR((nearest - Eigen::Vector3d(6, 5, 0)).norm(), 0.0, 1e-6);
    EXPECT_NEAR(world.distance({7, 8, 0}), std::sqrt(2.0), 1e-9);  // corner (6, 7)
    EXPECT_NEAR(world.distance({3, 0, 0}), 2.0, 1e-9);             // disc of radius 1
    EXPECT_NEAR(world.distance({3, 0, 123}), 2.0, 1e-9);           // z is ignored in 2D
    EXPECT_EQ(world.distance({5, 5, 0}), 0.0);                     // inside
}

TEST(CollisionWorld, EmptyWorldIsInfinitelyFar)
{
    const CollisionWorld world(3, {});
    EXPECT_TRUE(std::isinf(world.distance({1, 2, 3})));
}

TEST(CollisionWorld, RejectsBadShapes)
{
    EXPECT_THROW(CollisionWorld(2, {Obstacle::box({0, 0, 0}, {1, 0, 0})}), ArgumentError);
    EXPECT_THROW(CollisionWorld(3, {Obstacle::sphere({0, 0, 0}, -1)}), ArgumentError);
    EXPECT_THROW(CollisionWorld(3, {Obstacle::cylinder({0, 0, 0}, 1, 0)}), ArgumentError);
    EXPECT_THROW(CollisionWorld(2, {Obstacle::triangleMesh(std::make_shared<TriangleMesh>())}),
                 ArgumentError);
    EXPECT_THROW(CollisionWorld(4, {}), ArgumentError);
}

TEST(CollisionWorld, MapClearancesAgreeWithBruteForceOverCells)
{
    test::TempDir dir;
    std::mt19937 rng(3);
    std::vector<std::string> rows(24, std::string(24, '.'));
    for (auto& r : rows)
        for (auto& c : r)
            c = rng() % 5 == 0 ? '@' : '.';
    const auto scene = loadScene(dir.file("random.map", test::mapText(rows)));
    std::uniform_real_distribution<double> u(0.0, 24.0);
    for (int k = 0; k < 400; ++k)
    {
        const Eigen::Vector2d p(u(rng), u(rng));
        double best = std::numeric_limits<double>::infinity();
        for (int r = 0; r < 24; ++r)
            for (int c = 0; c < 24; ++c)
                if (rows[r][c] == '@')
                    best =
                        std::min(best, boxDistance(p, Eigen::Vector2d(c, r), Eigen::Vector2d(c + 1, r + 1)));
        EXPECT_NEAR(scene->clearance(p), best, 1e-6) << p.transpose();
    }
}
