#include <gtest/gtest.h>

#include <random>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/CollisionWorld.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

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

TEST(CollisionWorld, AnObstacleReachingBeyondTheLargestCoordinateIsRefused)
{
    // Boxes near 1e155 crashed FCL's box tree (squared distances overflow); far short of that, the rule is
    // the scene's own largest coordinate.
    const std::vector<Obstacle> near{Obstacle::box({1, 1, 1}, {1, 1, 1}),
                                     Obstacle::box({3, 1, 1}, {1, 1, 1})};
    for (const Obstacle& far : {Obstacle::box({1e155, 0, 0}, {1, 1, 1}), Obstacle::sphere({0, 0, 0}, 2e6),
                                Obstacle::cylinder({0, 0, 0}, 1, 1e300 * 1e10)})
    {
        std::vector<Obstacle> obstacles = near;
        obstacles.push_back(far);
        EXPECT_THROW(CollisionWorld(3, obstacles), ArgumentError);
    }
    EXPECT_NO_THROW(CollisionWorld(3, near));
    EXPECT_DOUBLE_EQ(Obstacle::sphere({-5, 2, 0}, 1).reach(), 6.0);
    EXPECT_NEAR(Obstacle::box({1, 0, 0}, {2, 2, 2}).reach(), 1 + std::sqrt(3.0), 1e-12);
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

namespace
{
    /** FCL's distance from p to the nearest of \e objects (a tiny sphere stands for the point), the reference
        the closed forms must match. */
    double fclDistance(const std::vector<std::unique_ptr<fcl::CollisionObjectd>>& objects,
                       const Eigen::Vector3d& p)
    {
        auto point = std::make_shared<fcl::Sphered>(1e-9);
        fcl::CollisionObjectd query(point, fcl::Transform3d(Eigen::Translation3d(p)));
        double best = std::numeric_limits<double>::infinity();
        for (const auto& o : objects)
        {
            fcl::DistanceRequestd request;
            fcl::DistanceResultd result;
            fcl::distance(&query, o.get(), request, result);
            best = std::min(best, std::max(0.0, result.min_distance));
        }
        return best;
    }

    std::vector<Obstacle> randomPrimitives(int dimension, std::mt19937& rng, int count)
    {
        std::uniform_real_distribution<double> at(0.0, 10.0), size(0.2, 2.0), angle(-3.0, 3.0);
        std::vector<Obstacle> out;
        for (int k = 0; k < count; ++k)
        {
            const Eigen::Vector3d c(at(rng), at(rng), dimension == 3 ? at(rng) : 0.0);
            if (k % 3 == 0)
                out.push_back(Obstacle::box(c, {size(rng), size(rng), dimension == 3 ? size(rng) : 0.0}));
            else if (k % 3 == 1)
                out.push_back(Obstacle::sphere(c, size(rng)));
            else
                out.push_back(Obstacle::cylinder(c, size(rng), size(rng)));
            if (dimension == 3)
                out.back().rotation =
                    (Eigen::AngleAxisd(angle(rng), Eigen::Vector3d(at(rng), at(rng), at(rng)).normalized()))
                        .toRotationMatrix();
        }
        return out;
    }

    /** The obstacles as FCL objects: in 2D boxes and discs extruded along z, as prisms. */
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> fclObjects(int dimension,
                                                                   const std::vector<Obstacle>& obstacles)
    {
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> out;
        for (const Obstacle& o : obstacles)
        {
            std::shared_ptr<fcl::CollisionGeometryd> g;
            const double tall = 1e3;
            if (o.type == Obstacle::Type::Box)
                g = std::make_shared<fcl::Boxd>(o.size.x(), o.size.y(), dimension == 2 ? tall : o.size.z());
            else if (o.type == Obstacle::Type::Sphere && dimension == 3)
                g = std::make_shared<fcl::Sphered>(o.radius);
            else
                g = std::make_shared<fcl::Cylinderd>(o.radius, dimension == 2 ? tall : o.height);
            fcl::Transform3d pose = fcl::Transform3d::Identity();
            pose.translation() = o.center;
            if (dimension == 3)
                pose.linear() = o.rotation;
            out.push_back(std::make_unique<fcl::CollisionObjectd>(g, pose));
        }
        return out;
    }
}  // namespace

TEST(CollisionWorld, DistancesToManyPrimitivesMatchFclsInTwoAndThreeDimensions)
{
    for (const int dimension : {2, 3})
    {
        std::mt19937 rng(7 + dimension);
        const std::vector<Obstacle> obstacles = randomPrimitives(dimension, rng, 60);
        const CollisionWorld world(dimension, obstacles);
        const auto reference = fclObjects(dimension, obstacles);
        std::uniform_real_distribution<double> at(-2.0, 12.0);
        int inside = 0;
        for (int k = 0; k < 500; ++k)
        {
            const Eigen::Vector3d p(at(rng), at(rng), dimension == 3 ? at(rng) : 0.0);
            Eigen::Vector3d nearest;
            const double d = world.distance(p, &nearest);
            ASSERT_NEAR(d, fclDistance(reference, p), 1e-6) << dimension << "D at " << p.transpose();
            // The nearest point is on an obstacle, d away.
            EXPECT_NEAR((nearest - p).norm(), d, 1e-9);
            EXPECT_NEAR(fclDistance(reference, nearest), 0.0, 1e-6);
            inside += d == 0;
        }
        EXPECT_GT(inside, 5) << "the points should fall inside obstacles too";
        EXPECT_LT(inside, 400);
    }
}
