// The certified step along a motion (Robot::freeStepAt): never shorter than the clearance's freeStep(),
// never into a collision, and the same by FCL and by the sphere model's closed forms.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "robot/ArmFixtures.h"

namespace ompl_hnt
{
    using namespace test;

    namespace
    {
        const std::string kBox = kUr5 + "/problems_extracted/problems/box_ur5/scene0001.yaml";

        std::shared_ptr<const UrdfRobot> ur5(bool sphereModel)
        {
            UrdfRobotOptions o =
                options(kUr5 + "/ur5_spherized.urdf", OMPL_HNT_ROBOTS_DIR "/ur5_spherized.srdf");
            o.disableDefaultCollisions = true;
            o.sphereModel = sphereModel;
            return std::make_shared<const UrdfRobot>(o);
        }

        Eigen::VectorXd uniform(const Bounds& bounds, std::mt19937_64& random)
        {
            Eigen::VectorXd q(bounds.dimension());
            for (Eigen::Index k = 0; k < q.size(); ++k)
                q[k] = std::uniform_real_distribution<double>(bounds.lo()[k], bounds.hi()[k])(random);
            return q;
        }

        Eigen::VectorXd unitDirection(std::size_t dimension, std::mt19937_64& random)
        {
            Eigen::VectorXd d(dimension);
            for (Eigen::Index k = 0; k < d.size(); ++k)
                d[k] = std::normal_distribution<double>()(random);
            return d.normalized();
        }

        /** Over \e count free configurations and random directions: the step is at least freeStep() of the
            clearance, and 200 states along it are free by \e reference. Returns the mean ratio of the two. */
        double expectSafeLongerSteps(const Scene& scene, const Scene& reference, int count)
        {
            std::mt19937_64 random(11);
            double ratio = 0;
            int checked = 0;
            for (int i = 0; i < 50 * count && checked < count; ++i)
            {
                const Eigen::VectorXd q = uniform(scene.bounds(), random);
                const double c = scene.clearance(q);
                if (!(c > 0))
                    continue;
                const Eigen::VectorXd d = unitDirection(q.size(), random);
                const double step = scene.robot().freeStepAt(scene.world(), q, d);
                const double plain = scene.robot().freeStep(c, d);
                EXPECT_GE(step, plain * (1 - 1e-9)) << "configuration " << i;
                for (int k = 1; k <= 200; ++k)
                {
                    const Eigen::VectorXd along = q + (step * k / 200.0) * d;
                    if (!scene.bounds().contains(along))
                        break;
                    if (!(reference.clearance(along) > -1e-9))
                    {
                        ADD_FAILURE() << "configuration " << i << ": state " << k << " of 200 collides";
                        return 0;
                    }
                }
                ratio += step / plain;
                ++checked;
            }
            EXPECT_EQ(checked, count);
            return ratio / std::max(checked, 1);
        }
    }  // namespace

    TEST(FreeStepAt, AnArmStepsFartherAndStaysFree)
    {
        if (!std::filesystem::exists(kUr5))
            GTEST_SKIP() << "no " << kUr5;
        const auto fast = loadArmScene(ur5(true), kBox), reference = loadArmScene(ur5(false), kBox);
        EXPECT_GT(expectSafeLongerSteps(*fast, *reference, 300), 1.0);
        // FCL's step and the closed forms' agree.
        std::mt19937_64 random(5);
        int compared = 0;
        for (int i = 0; i < 2000 && compared < 200; ++i)
        {
            const Eigen::VectorXd q = uniform(fast->bounds(), random);
            if (!(reference->clearance(q) > 0))
                continue;
            const Eigen::VectorXd d = unitDirection(q.size(), random);
            const double a = fast->robot().freeStepAt(fast->world(), q, d);
            const double b = reference->robot().freeStepAt(reference->world(), q, d);
            EXPECT_NEAR(a, b, 1e-6 * (1 + b)) << "configuration " << i;
            ++compared;
        }
        EXPECT_EQ(compared, 200);
    }

    TEST(FreeStepAt, SelfCollisionNeverShortensAMobileBasesStep)
    {
        const TempDir dir;
        auto robot = std::make_shared<const UrdfRobot>(
            options(kPlanar, dir.file("base.srdf",
                                      "<robot name=\"planar3\"><virtual_joint name=\"base\" type=\"planar\" "
                                      "parent_frame=\"world\" child_link=\"base_link\"/></robot>")));
        const auto scene =
            std::make_shared<Scene>("open floor", robot->jointBounds(),
                                    std::make_shared<CollisionWorld>(3, std::vector<Obstacle>{}), robot);
        expectSafeLongerSteps(*scene, *scene, 100);
        // Folded so that link 3 nearly touches the base: moving the base along x is not limited by that gap.
        std::mt19937_64 random(3);
        Eigen::VectorXd along = Eigen::VectorXd::Zero(6);
        along[0] = 1;
        for (int i = 0; i < 1000; ++i)
        {
            const Eigen::VectorXd q = uniform(scene->bounds(), random);
            const double c = scene->clearance(q);
            if (c > 0 && c < 0.05)
            {
                EXPECT_TRUE(std::isinf(robot->freeStepAt(scene->world(), q, along))) << q.transpose();
                return;
            }
        }
        ADD_FAILURE() << "no configuration with a small self-collision gap";
    }
}  // namespace ompl_hnt
