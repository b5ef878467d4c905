#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/SceneLoader.h"

// An arm's obstacle distance, its own links left out: what the speed field reads. VAMP's spherized UR5 keeps
// its wrist_1 link and its force-torque sensor 3.4-3.9 cm apart in every configuration, and its forearm and
// wrist_2 link under 6 cm: half of those gaps, in the clearance, held the speed at d_min in every free
// configuration, so the field learned a uniform speed.
namespace ompl_hnt
{
    namespace
    {
        const std::string kShared = OMPL_HNT_SHARED_DATA;
        const std::string kUr5 = kShared + "/vamp_mbm/ur5/ur5_spherized.urdf";
        const std::string kBox = kShared + "/vamp_mbm/ur5/problems_extracted/problems/box_ur5/scene0001.yaml";

        std::shared_ptr<const Scene> ur5Scene(const std::string& obstacles, bool sphereModel = true)
        {
            UrdfRobotOptions o;
            o.urdf = kUr5;
            o.srdf = OMPL_HNT_ROBOTS_DIR "/ur5_spherized.srdf";
            o.disableDefaultCollisions = true;
            o.sphereModel = sphereModel;
            return loadArmScene(std::make_shared<const UrdfRobot>(o), obstacles);
        }

        Eigen::VectorXd uniform(const Bounds& bounds, std::mt19937_64& random)
        {
            Eigen::VectorXd q(bounds.dimension());
            for (Eigen::Index k = 0; k < q.size(); ++k)
                q[k] = std::uniform_real_distribution<double>(bounds.lo()[k], bounds.hi()[k])(random);
            return q;
        }
    }  // namespace

    TEST(ObstacleClearance, LeavesTheArmsOwnLinksOutAndAgreesWithFcl)
    {
        if (!std::filesystem::exists(kUr5) || !std::filesystem::exists(kBox))
            GTEST_SKIP() << "no VAMP UR5 in " << kShared;
        const auto fast = ur5Scene(kBox), reference = ur5Scene(kBox, false);
        EXPECT_TRUE(fast->robot().checksSelfCollision());
        std::mt19937_64 random(11);
        int free = 0, selfNearer = 0;
        for (int i = 0; i < 2000; ++i)
        {
            const Eigen::VectorXd q = uniform(fast->bounds(), random);
            const double c = fast->clearance(q);
            if (!(c > 0))
                continue;
            ++free;
            const double o = fast->obstacleClearance(q);
            EXPECT_GE(o, c) << "configuration " << i;
            selfNearer += o > c;
            EXPECT_NEAR(o, reference->obstacleClearance(q), 1e-6) << "configuration " << i;
            // Below the cap exact, above it at least the cap.
            const double capped = fast->obstacleClearance(q, nullptr, 0.2);
            if (o < 0.2)
                EXPECT_EQ(capped, o);
            else
                EXPECT_GE(capped, 0.2);
        }
        EXPECT_GT(free, 500);
        EXPECT_GT(selfNearer, free / 2);  // the links are what limits this arm's clearance
    }

    TEST(ObstacleClearance, TheSpeedOfAnArmVariesWithItsDistanceToTheObstacles)
    {
        if (!std::filesystem::exists(kUr5) || !std::filesystem::exists(kBox))
            GTEST_SKIP() << "no VAMP UR5 in " << kShared;
        const auto scene = ur5Scene(kBox);
        const SpeedField speed(scene);
        std::mt19937_64 random(12);
        int free = 0, aboveMinimum = 0, gradients = 0;
        for (int i = 0; i < 1000; ++i)
        {
            const Eigen::VectorXd q = uniform(scene->bounds(), random);
            if (!scene->isValid(q))
                continue;
            ++free;
            Eigen::VectorXd g;
            const double s = speed.speed(q, &g);
            EXPECT_NEAR(s, speed.speedFromClearance(scene->obstacleClearance(q)), 1e-12);
            aboveMinimum += s > speed.dMin() / speed.dMax() + 1e-9;
            if (s <= speed.dMin() / speed.dMax() + 1e-6 || s >= 1 - 1e-6)
                continue;
            // Inside (d_min, d_max) the gradient is the obstacle distance's, by central differences.
            Eigen::VectorXd fd(q.size());
            for (Eigen::Index k = 0; k < q.size(); ++k)
            {
                Eigen::VectorXd e = Eigen::VectorXd::Zero(q.size());
                e[k] = 1e-6;
                fd[k] = (speed.speed(q + e) - speed.speed(q - e)) / 2e-6;
            }
            gradients += (g - fd).norm() <= 1e-4 * std::max(1.0, fd.norm());
        }
        EXPECT_GT(aboveMinimum, free / 2);
        EXPECT_GT(gradients, 20);
        // Without obstacles an arm moves at full speed wherever it is free of itself.
        const auto alone = ur5Scene("");
        const Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
        ASSERT_TRUE(alone->isValid(q));
        EXPECT_LT(alone->clearance(q), SpeedField(alone).dMax());
        EXPECT_EQ(SpeedField(alone).speed(q), 1.0);
    }
}  // namespace ompl_hnt
