#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "TestUtil.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/SceneLoader.h"

// The SIMD collision core of sphere robots (Robot::firstNotFree, Robot::freeStepsAt on a UrdfRobot) against
// its scalar closed form, configuration by configuration, on VAMP's UR5 and Panda in MotionBenchMaker scenes
// and among a sphere (every obstacle kind the core tests).
namespace ompl_hnt
{
    namespace
    {
        const std::string kShared = OMPL_HNT_SHARED_DATA;

        struct Arm
        {
            std::string urdf, srdf, obstacles;
        };

        std::vector<Arm> arms()
        {
            const std::string mbm = kShared + "/motion_bench_maker/configs/scenes";
            return {{kShared + "/vamp_mbm/ur5/ur5_spherized.urdf", OMPL_HNT_ROBOTS_DIR "/ur5_spherized.srdf",
                     kShared + "/vamp_mbm/ur5/problems_extracted/problems/box_ur5/scene0001.yaml"},
                    {kShared + "/vamp_mbm/panda/panda_spherized.urdf", kShared + "/vamp_mbm/panda/panda.srdf",
                     mbm + "/bookshelf/scene_tall.yaml"},
                    {kShared + "/vamp_mbm/panda/panda_spherized.urdf", kShared + "/vamp_mbm/panda/panda.srdf",
                     mbm + "/table/scene_table.yaml"}};
        }

        std::shared_ptr<const Scene> sceneOf(const Arm& arm)
        {
            UrdfRobotOptions o;
            o.urdf = arm.urdf;
            o.srdf = arm.srdf;
            o.disableDefaultCollisions = true;
            return loadArmScene(std::make_shared<const UrdfRobot>(o), arm.obstacles);
        }

        /** \e count uniform configurations of \e bounds, row after row. */
        std::vector<double> uniformRows(const Bounds& bounds, std::size_t count, std::mt19937_64& random)
        {
            std::vector<double> rows;
            for (std::size_t i = 0; i < count; ++i)
                for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(bounds.dimension()); ++k)
                    rows.push_back(
                        std::uniform_real_distribution<double>(bounds.lo()[k], bounds.hi()[k])(random));
            return rows;
        }

        Eigen::Map<const Eigen::VectorXd> row(const std::vector<double>& rows, std::size_t i, std::size_t d)
        {
            return {rows.data() + i * d, static_cast<Eigen::Index>(d)};
        }

        /** The margin the core may add: configurations nearer contact than this may be called not free. */
        constexpr double kMargin = 1e-3;

        bool haveArms()
        {
            for (const Arm& arm : arms())
                if (!std::filesystem::exists(arm.urdf) || !std::filesystem::exists(arm.obstacles))
                    return false;
            return true;
        }

        /** \e check(arm, scene, rows) of each arm's scene and \e count uniform configurations of it. */
        template <typename Check>
        void onEachArm(std::uint64_t seed, std::size_t count, const Check& check)
        {
            for (const Arm& arm : arms())
            {
                const auto scene = sceneOf(arm);
                std::mt19937_64 random(seed);
                check(arm, *scene, uniformRows(scene->bounds(), count, random));
            }
        }
    }  // namespace

    TEST(SphereRake, NeverCallsACollidingConfigurationFreeAndAgreesAwayFromContact)
    {
        if (!haveArms())
            GTEST_SKIP() << "no VAMP arms or MotionBenchMaker scenes in " << kShared;
        onEachArm(3, 3000,
                  [](const Arm& arm, const Scene& scene, const std::vector<double>& rows)
                  {
                      const Robot& robot = scene.robot();
                      const std::size_t d = robot.dimension();
                      int free = 0, colliding = 0;
                      for (std::size_t i = 0; i < 3000; ++i)
                      {
                          const double clearance = robot.clearance(scene.world(), row(rows, i, d));
                          const bool rakeFree = robot.firstNotFree(scene.world(), &rows[i * d], 1) == 1;
                          if (rakeFree)
                          {
                              EXPECT_GT(clearance, 0.0) << arm.obstacles << " row " << i;
                          }
                          if (std::abs(clearance) > kMargin)
                          {
                              EXPECT_EQ(rakeFree, clearance > 0)
                                  << arm.obstacles << " row " << i << ": " << clearance;
                          }
                          (clearance > 0 ? free : colliding)++;
                      }
                      EXPECT_GT(free, 100) << arm.obstacles;
                      EXPECT_GT(colliding, 100) << arm.obstacles;
                  });
    }

    TEST(SphereRake, FindsTheFirstOrAnyConfigurationNotFreeInABatch)
    {
        if (!haveArms())
            GTEST_SKIP() << "no VAMP arms or MotionBenchMaker scenes in " << kShared;
        const Arm arm = arms()[0];
        const auto scene = sceneOf(arm);
        const Robot& robot = scene->robot();
        const std::size_t d = robot.dimension();
        std::mt19937_64 random(5);
        for (const std::size_t count : {1, 7, 16, 33, 100})
            for (int trial = 0; trial < 20; ++trial)
            {
                // Rows clear of the margin, so that the scalar answer is the core's.
                std::vector<double> rows;
                while (rows.size() < count * d)
                {
                    const std::vector<double> q = uniformRows(scene->bounds(), 1, random);
                    if (std::abs(robot.clearance(scene->world(), row(q, 0, d))) > kMargin)
                        rows.insert(rows.end(), q.begin(), q.end());
                }
                std::size_t first = count;
                for (std::size_t i = 0; i < count && first == count; ++i)
                    if (!robot.isFree(scene->world(), row(rows, i, d)))
                        first = i;
                EXPECT_EQ(robot.firstNotFree(scene->world(), rows.data(), count, true), first);
                const std::size_t any = robot.firstNotFree(scene->world(), rows.data(), count, false);
                if (first == count)
                    EXPECT_EQ(any, count);
                else
                {
                    ASSERT_LT(any, count);
                    EXPECT_FALSE(robot.isFree(scene->world(), row(rows, any, d)));
                }
            }
    }

    TEST(SphereRake, FreeStepsAreTheScalarOnesLessTheMargin)
    {
        if (!haveArms())
            GTEST_SKIP() << "no VAMP arms or MotionBenchMaker scenes in " << kShared;
        onEachArm(
            11, 500,
            [](const Arm& arm, const Scene& scene, const std::vector<double>& rows)
            {
                const Robot& robot = scene.robot();
                const std::size_t d = robot.dimension();
                const Eigen::VectorXd direction =
                    Eigen::VectorXd::Random(static_cast<Eigen::Index>(d)).normalized();
                std::vector<double> steps(500);
                robot.freeStepsAt(scene.world(), rows.data(), 500, direction, steps.data());
                const double rate = robot.freeStep(1.0, direction);  // the step of a unit distance
                for (std::size_t i = 0; i < 500; ++i)
                {
                    const double scalar = robot.freeStepAt(scene.world(), row(rows, i, d), direction);
                    EXPECT_LE(steps[i], scalar + 1e-9) << arm.obstacles << " row " << i;  // <= 0 in collision
                    if (scalar > 0)  // the margin over the pair's own rate, at most a few percent here
                    {
                        EXPECT_GE(steps[i], 0.97 * scalar - kMargin * rate) << arm.obstacles << " row " << i;
                    }
                }
            });
    }

    TEST(SphereRake, ObstacleDistancesAreTheScalarOnesLessTheMargin)
    {
        if (!haveArms())
            GTEST_SKIP() << "no VAMP arms or MotionBenchMaker scenes in " << kShared;
        onEachArm(17, 500,
                  [](const Arm& arm, const Scene& scene, const std::vector<double>& rows)
                  {
                      const Robot& robot = scene.robot();
                      const std::size_t d = robot.dimension();
                      std::vector<double> distances(500);
                      robot.obstacleClearances(scene.world(), rows.data(), 500, 1.0, distances.data());
                      for (std::size_t i = 0; i < 500; ++i)
                      {
                          const double scalar = robot.obstacleClearance(scene.world(), row(rows, i, d));
                          if (scalar > 0)
                          {
                              EXPECT_LE(distances[i], scalar) << arm.obstacles << " row " << i;
                              EXPECT_GE(distances[i], scalar - kMargin) << arm.obstacles << " row " << i;
                          }
                          else
                              EXPECT_LE(distances[i], 0.0) << arm.obstacles << " row " << i;
                      }
                  });
    }

    TEST(SphereRake, TestsSpheresAsExactlyAsBoxesAndCylinders)
    {
        if (!haveArms())
            GTEST_SKIP() << "no VAMP arms or MotionBenchMaker scenes in " << kShared;
        const Arm arm = arms()[0];
        UrdfRobotOptions o;
        o.urdf = arm.urdf;
        o.srdf = arm.srdf;
        o.disableDefaultCollisions = true;
        auto robot = std::make_shared<const UrdfRobot>(o);
        const auto scene =
            std::make_shared<Scene>("spheres", robot->jointBounds(),
                                    std::make_shared<CollisionWorld>(
                                        3, std::vector<Obstacle>{Obstacle::sphere({0.4, 0.2, 0.4}, 0.2),
                                                                 Obstacle::sphere({-0.3, -0.4, 0.3}, 0.15)}),
                                    robot);
        std::mt19937_64 random(13);
        const std::vector<double> rows = uniformRows(scene->bounds(), 2000, random);
        int agree = 0, colliding = 0;
        for (std::size_t i = 0; i < 2000; ++i)
        {
            const Eigen::Map<const Eigen::VectorXd> q = row(rows, i, robot->dimension());
            const double clearance = robot->clearance(scene->world(), q);
            const bool rakeFree = robot->firstNotFree(scene->world(), &rows[i * robot->dimension()], 1) == 1;
            if (rakeFree)
            {
                EXPECT_GT(clearance, 0.0) << "row " << i;
            }
            agree += std::abs(clearance) <= kMargin || rakeFree == (clearance > 0);
            colliding += clearance <= 0;
        }
        EXPECT_EQ(agree, 2000);
        EXPECT_GT(colliding, 100);
    }
}  // namespace ompl_hnt
