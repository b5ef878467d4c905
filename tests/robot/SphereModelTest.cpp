#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <limits>
#include <random>

#include <Eigen/Geometry>

#include "TestUtil.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/SceneLoader.h"

// The closed-form path of sphere robots against FCL, the reference, on VAMP's spherized UR5 and Panda in
// MotionBenchMaker scenes (boxes and cylinders).
namespace ompl_hnt
{
    namespace
    {
        const std::string kShared = OMPL_HNT_SHARED_DATA;
        const std::string kMbm = kShared + "/motion_bench_maker/configs/scenes";

        struct Robots
        {
            std::shared_ptr<const UrdfRobot> fast, fcl;
        };

        Robots robots(const std::string& urdf, const std::string& srdf)
        {
            UrdfRobotOptions o;
            o.urdf = urdf;
            o.srdf = srdf;
            o.disableDefaultCollisions = true;
            Robots r;
            r.fast = std::make_shared<const UrdfRobot>(o);
            o.sphereModel = false;
            r.fcl = std::make_shared<const UrdfRobot>(o);
            return r;
        }

        /** A uniform configuration in \e bounds. */
        Eigen::VectorXd uniform(const Bounds& bounds, std::mt19937_64& random)
        {
            Eigen::VectorXd q(bounds.dimension());
            for (Eigen::Index k = 0; k < q.size(); ++k)
                q[k] = std::uniform_real_distribution<double>(bounds.lo()[k], bounds.hi()[k])(random);
            return q;
        }

        /** Compares both paths on \e count uniform configurations of \e robots among \e obstacles. */
        void expectTheSameClearance(const Robots& robots, const std::string& obstacles, int count)
        {
            const auto fast = loadArmScene(robots.fast, obstacles);
            const auto reference = loadArmScene(robots.fcl, obstacles);
            std::mt19937_64 random(7);
            const Bounds& bounds = robots.fast->jointBounds();
            int free = 0, withinTolerance = 0;
            double worst = 0;
            for (int i = 0; i < count; ++i)
            {
                const Eigen::VectorXd q = uniform(bounds, random);
                const double a = fast->clearance(q), b = reference->clearance(q);
                EXPECT_EQ(fast->isValid(q), a > 0) << "the overlap test and the distance disagree at " << i;
                if (!(b > 0))
                {
                    EXPECT_LE(a, 0.0) << "a collision FCL sees, at configuration " << i;
                    continue;
                }
                ++free;
                worst = std::max(worst, std::abs(a - b));
                withinTolerance += std::abs(a - b) <= 1e-9;
                // Conservative where they differ: never larger than FCL's (up to GJK's own tolerance).
                EXPECT_LE(a, b + 1e-6) << "configuration " << i;
            }
            EXPECT_GT(free, count / 20) << obstacles;
            EXPECT_GE(withinTolerance, free * 9 / 10) << obstacles << ": largest difference " << worst;
        }
    }  // namespace

    TEST(SphereModel, GivesFclsClearanceOnTenThousandConfigurationsOfTheUr5AndPanda)
    {
        const std::string ur5 = kShared + "/vamp_mbm/ur5/ur5_spherized.urdf";
        const std::string panda = kShared + "/vamp_mbm/panda/panda_spherized.urdf";
        if (!std::filesystem::exists(ur5) || !std::filesystem::exists(panda))
            GTEST_SKIP() << "no VAMP robots in " << kShared;
        const Robots arms[] = {robots(ur5, OMPL_HNT_ROBOTS_DIR "/ur5_spherized.srdf"),
                               robots(panda, kShared + "/vamp_mbm/panda/panda.srdf")};
        for (const Robots& arm : arms)
        {
            EXPECT_TRUE(arm.fast->isSphereModel());
            EXPECT_NE(arm.fast->description().find("sphere model"), std::string::npos);
            for (const std::string& scene :
                 {kShared + "/vamp_mbm/ur5/problems_extracted/problems/box_ur5/scene0001.yaml",
                  kMbm + "/bookshelf/scene_tall.yaml", kMbm + "/table/scene_table.yaml"})
                expectTheSameClearance(arm, scene, 10000);
        }
    }

    TEST(SphereModel, GivesFclsClearanceAmongMeshes)
    {
        const std::string ur5 = kShared + "/vamp_mbm/ur5/ur5_spherized.urdf";
        if (!std::filesystem::exists(ur5))
            GTEST_SKIP() << "no " << ur5;
        const test::TempDir dir;
        dir.file("plate.stl", test::unitPlateStl());
        const std::string scene = dir.file("plate.json", R"({"dimension": 3, "bounds": [[-1,1],[-1,1],[-1,1]],
            "obstacles": [{"type": "mesh", "path": "plate.stl", "scale": 0.6, "position": [0.1,-0.3,0.45]},
                          {"type": "box", "center": [-0.4,0.3,0.3], "size": [0.2,0.2,0.2]}]})");
        const Robots arm = robots(ur5, OMPL_HNT_ROBOTS_DIR "/ur5_spherized.srdf");
        ASSERT_NE(loadArmScene(arm.fast, scene)->world().primitives(), nullptr);
        expectTheSameClearance(arm, scene, 2000);
    }

    // Two of the Panda's wrist spheres (panda_link5 and panda_link7) lie on the axis of joints 6 and 7, 7.6
    // mm apart in every configuration: kept, that one pair capped every clearance at 3.8 mm, and the roadmap
    // found no ball above its minimum radius.
    TEST(SphereModel, SpherePairsWhoseGapNeverChangesDoNotCapTheClearance)
    {
        const std::string panda = kShared + "/vamp_mbm/panda/panda_spherized.urdf";
        if (!std::filesystem::exists(panda))
            GTEST_SKIP() << "no " << panda;
        const Robots arm = robots(panda, kShared + "/vamp_mbm/panda/panda.srdf");
        const auto alone = loadArmScene(arm.fast, "");
        std::mt19937_64 random(5);
        const Bounds& bounds = arm.fast->jointBounds();
        int free = 0, above = 0;
        for (int i = 0; i < 400; ++i)
        {
            const Eigen::VectorXd q = uniform(bounds, random);
            const double c = alone->clearance(q);
            free += c > 0;
            above += c > 0.01;
        }
        EXPECT_GT(free, 200);
        EXPECT_GT(above, free / 2);
    }

    TEST(SphereModel, GradientMatchesFcls)
    {
        const std::string ur5 = kShared + "/vamp_mbm/ur5/ur5_spherized.urdf";
        if (!std::filesystem::exists(ur5))
            GTEST_SKIP() << "no " << ur5;
        const Robots arm = robots(ur5, OMPL_HNT_ROBOTS_DIR "/ur5_spherized.srdf");
        const std::string box = kShared + "/vamp_mbm/ur5/problems_extracted/problems/box_ur5/scene0001.yaml";
        const auto fast = loadArmScene(arm.fast, box), reference = loadArmScene(arm.fcl, box);
        std::mt19937_64 random(3);
        const Bounds& bounds = arm.fast->jointBounds();
        int compared = 0;
        for (int i = 0; i < 2000 && compared < 200; ++i)
        {
            const Eigen::VectorXd q = uniform(bounds, random);
            Eigen::VectorXd ga, gb;
            if (!(reference->clearance(q, &gb) > 0))
                continue;
            fast->clearance(q, &ga);
            ++compared;
            EXPECT_LE((ga - gb).norm(), 1e-6 * std::max(1.0, gb.norm())) << "configuration " << i;
        }
        EXPECT_EQ(compared, 200);
    }

    namespace
    {
        /** Distance from \e p to triangle abc: to its plane where p projects inside it, else to its nearest
            edge. */
        double triangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c)
        {
            const auto toSegment = [&p](const Eigen::Vector3d& u, const Eigen::Vector3d& v)
            {
                const double t =
                    std::clamp((p - u).dot(v - u) / std::max((v - u).squaredNorm(), 1e-300), 0.0, 1.0);
                return (u + t * (v - u) - p).norm();
            };
            const Eigen::Vector3d n = (b - a).cross(c - a);
            if (n.squaredNorm() > 0)
            {
                const Eigen::Vector3d projected = p - n * ((p - a).dot(n) / n.squaredNorm());
                const bool inside = (b - a).cross(projected - a).dot(n) >= 0 &&
                                    (c - b).cross(projected - b).dot(n) >= 0 &&
                                    (a - c).cross(projected - c).dot(n) >= 0;
                if (inside)
                    return (projected - p).norm();
            }
            return std::min({toSegment(a, b), toSegment(b, c), toSegment(c, a)});
        }

        /** Distance from \e p to obstacle \e o (0 inside a solid; a mesh, triangle by triangle). */
        double obstacleDistance(const Eigen::Vector3d& p, const Obstacle& o)
        {
            const Eigen::Vector3d local = o.rotation.transpose() * (p - o.center);
            switch (o.type)
            {
                case Obstacle::Type::Box:
                    return (local.cwiseAbs() - 0.5 * o.size).cwiseMax(0.0).norm();
                case Obstacle::Type::Sphere:
                    return std::max(local.norm() - o.radius, 0.0);
                case Obstacle::Type::Cylinder:
                    return Eigen::Vector2d(std::max(local.head<2>().norm() - o.radius, 0.0),
                                           std::max(std::abs(local.z()) - 0.5 * o.height, 0.0))
                        .norm();
                case Obstacle::Type::Mesh:
                    break;
            }
            double best = std::numeric_limits<double>::infinity();
            for (const auto& t : o.mesh->triangles)
                best = std::min(best, triangleDistance(p, o.mesh->vertices[t[0]], o.mesh->vertices[t[1]],
                                                       o.mesh->vertices[t[2]]));
            return best;
        }

        /** The distance from the robot's spheres at \e q to the world's obstacles, one by one. */
        double bruteForceDistance(const UrdfRobot& robot, const CollisionWorld& world,
                                  const Eigen::VectorXd& q)
        {
            double best = std::numeric_limits<double>::infinity();
            for (const auto& link : robot.posedLinks(q))
                for (const auto& [centre, radius] : link.spheres)
                    for (const Obstacle& o : world.obstacles())
                        best = std::min(best, obstacleDistance(centre, o) - radius);
            return std::max(best, 0.0);
        }

        /** Whether a sphere of the robot at \e q comes within \e gap of a mesh's bounding box. */
        bool nearAMesh(const UrdfRobot& robot, const CollisionWorld& world, const Eigen::VectorXd& q,
                       double gap)
        {
            for (const Obstacle& o : world.obstacles())
            {
                if (!o.mesh)
                    continue;
                Eigen::AlignedBox3d box;
                for (const Eigen::Vector3d& v : o.mesh->vertices)
                    box.extend(v);
                for (const auto& link : robot.posedLinks(q))
                    for (const auto& [centre, radius] : link.spheres)
                        if (box.exteriorDistance(centre) < radius + gap)
                            return true;
            }
            return false;
        }
    }  // namespace

    // Near the house's meshes FCL's sphere-to-mesh distance left its result unset (distances of 1e-320 where
    // the nearest triangle was 0.1 m away) and gave the sphere's nearest point in the sphere's own frame (the
    // gradient wrong); the sphere model now searches the triangles itself.
    TEST(SphereModel, NearMeshesTheObstacleDistanceIsTheTrianglesAndItsGradientIsExact)
    {
        const std::string spot = kShared + "/vamp_mbm/spotarm/spotarm_spherized.urdf";
        const std::string house = kShared + "/turtlebot3_house/turtlebot3_house/model.sdf";
        if (!std::filesystem::exists(spot) || !std::filesystem::exists(house))
            GTEST_SKIP() << "no Spot or house in " << kShared;
        const Robots robot = robots(spot, OMPL_HNT_ROBOTS_DIR "/spotarm_mobile.srdf");
        const auto scene = loadArmScene(robot.fast, house);
        ASSERT_TRUE(robot.fast->isSphereModel());
        const double cap = 0.05;
        std::mt19937_64 random(1);
        const Bounds& bounds = scene->bounds();
        int near = 0;
        for (int i = 0; i < 3000; ++i)
        {
            const Eigen::VectorXd q = uniform(bounds, random);
            if (!scene->isValid(q))
                continue;
            Eigen::VectorXd gradient;
            const double d = scene->obstacleClearance(q, &gradient, cap);
            if (d >= cap || !nearAMesh(*robot.fast, scene->world(), q, cap))
                continue;
            ++near;
            EXPECT_NEAR(d, std::min(bruteForceDistance(*robot.fast, scene->world(), q), cap), 1e-9)
                << "configuration " << i;
            for (Eigen::Index k = 0; k < q.size(); ++k)
            {
                Eigen::VectorXd up = q, down = q;
                up[k] += 1e-6;
                down[k] -= 1e-6;
                const double slope = (scene->obstacleClearance(up, nullptr, cap) -
                                      scene->obstacleClearance(down, nullptr, cap)) /
                                     2e-6;
                EXPECT_NEAR(gradient[k], slope, 1e-5) << "configuration " << i << ", joint " << k;
            }
        }
        EXPECT_GE(near, 10);
    }

    TEST(SphereModel, ASphereModelWithABoxLeftInItFallsBackToFclAndSaysSoOnce)
    {
        const test::TempDir dir;
        auto link = [](const std::string& name, const std::string& shape) {
            return "<link name=\"" + name + "\"><collision><geometry>" + shape +
                   "</geometry></collision></link>\n";
        };
        const std::string urdf = dir.file(
            "mixed.urdf",
            "<?xml version=\"1.0\"?>\n<robot name=\"mixed\">\n" + link("base", "<sphere radius=\"0.1\"/>") +
                link("arm", "<sphere radius=\"0.05\"/>") + link("tool", "<box size=\"0.1 0.1 0.1\"/>") +
                "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"arm\"/>"
                "<origin xyz=\"0 0 0.5\"/><axis xyz=\"0 0 1\"/>"
                "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n"
                "<joint name=\"j2\" type=\"fixed\"><parent link=\"arm\"/><child link=\"tool\"/>"
                "<origin xyz=\"0.5 0 0\"/></joint>\n</robot>\n");
        UrdfRobotOptions o;
        o.urdf = urdf;
        testing::internal::CaptureStderr();
        const UrdfRobot robot(o);
        const std::string said = testing::internal::GetCapturedStderr();
        EXPECT_FALSE(robot.isSphereModel());
        EXPECT_NE(said.find("link 'tool'"), std::string::npos) << said;
        EXPECT_NE(said.find("FCL"), std::string::npos) << said;
        EXPECT_EQ(said.find("warning"), said.rfind("warning")) << "said once: " << said;
        // A robot that is not a sphere model at all is not warned about.
        UrdfRobotOptions planar;
        planar.urdf = OMPL_HNT_ROBOTS_DIR "/planar3.urdf";
        testing::internal::CaptureStderr();
        const UrdfRobot boxes(planar);
        EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    }

    TEST(SphereModel, ARobotWithAnotherShapeStaysWithFcl)
    {
        UrdfRobotOptions o;
        o.urdf = OMPL_HNT_ROBOTS_DIR "/planar3.urdf";  // boxes
        const UrdfRobot planar(o);
        EXPECT_FALSE(planar.isSphereModel());
        EXPECT_NE(planar.description().find("FCL distances"), std::string::npos);
    }
}  // namespace ompl_hnt
