// A mobile base from the SRDF (virtual_joint type="planar"): its joints, kinematics, standing height,
// gradient, the scene's bounds, and the SRDFs it refuses.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "robot/ArmFixtures.h"

namespace ompl_hnt
{
    using namespace test;

    namespace
    {
        std::string srdfWith(const TempDir& dir, const std::string& virtualJoints)
        {
            return dir.file("base.srdf", "<?xml version=\"1.0\"?>\n<robot name=\"planar3\">\n" +
                                             virtualJoints + "</robot>\n");
        }

        const char* kPlanarJoint =
            "<virtual_joint name=\"base\" type=\"planar\" parent_frame=\"world\" "
            "child_link=\"base_link\"/>\n";
    }  // namespace

    TEST(PlanarBase, ComesFirstInTheConfigurationWithMoveItsNames)
    {
        const TempDir dir;
        const UrdfRobot robot(options(kPlanar, srdfWith(dir, kPlanarJoint)));
        EXPECT_TRUE(robot.hasPlanarBase());
        EXPECT_FALSE(planar()->hasPlanarBase());
        ASSERT_EQ(robot.dimension(), 6u);
        EXPECT_EQ(robot.jointNames(),
                  (std::vector<std::string>{"base/x", "base/y", "base/theta", "joint1", "joint2", "joint3"}));
        EXPECT_EQ(robot.jointBounds().lo()[0], -UrdfRobot::kPlanarBaseReach);
        EXPECT_EQ(robot.jointBounds().hi()[1], UrdfRobot::kPlanarBaseReach);
        EXPECT_NEAR(robot.jointBounds().lo()[2], -M_PI, 1e-12);
        EXPECT_NEAR(robot.jointBounds().lo()[4], -2.6, 1e-12);
    }

    TEST(PlanarBase, MovesTheRobotAndStandsItOnTheFloor)
    {
        const TempDir dir;
        const UrdfRobot robot(options(kPlanar, srdfWith(dir, kPlanarJoint)));
        Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
        q << 1.0, -2.0, M_PI / 2, 0.3, 0, 0;
        const Eigen::Isometry3d base = robot.linkPose("base_link", q);
        // The base link's cylinder (radius 0.1, length 0.1) reaches 0.05 below its frame.
        EXPECT_TRUE(base.translation().isApprox(Eigen::Vector3d(1.0, -2.0, 0.05), 1e-12));
        const Eigen::Isometry3d link1 = robot.linkPose("link1", q);
        const Eigen::Isometry3d fixedBase = planar()->linkPose("link1", q.tail(3));
        EXPECT_TRUE(link1.linear().isApprox(
            Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).matrix() * fixedBase.linear(), 1e-12));
    }

    TEST(PlanarBase, ClearanceGradientMatchesFiniteDifferencesAlongTheBase)
    {
        const TempDir dir;
        auto robot = std::make_shared<const UrdfRobot>(options(kPlanar, srdfWith(dir, kPlanarJoint)));
        const auto scene = std::make_shared<Scene>(
            "test", robot->jointBounds(),
            std::make_shared<CollisionWorld>(
                3, std::vector<Obstacle>{Obstacle::box({2.2, 0.4, 0}, {0.4, 0.4, 1})}),
            robot);
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        int checked = 0;
        for (int trial = 0; trial < 100 && checked < 5; ++trial)
        {
            Eigen::VectorXd q(6), g;
            for (int k = 0; k < 6; ++k)
                q[k] = 2 * unit(rng);
            if (!(scene->clearance(q, &g) > 0.05))
                continue;
            for (int k = 0; k < 6; ++k)
            {
                Eigen::VectorXd a = q, b = q;
                a[k] += 1e-6;
                b[k] -= 1e-6;
                const double fd = (scene->clearance(a) - scene->clearance(b)) / 2e-6;
                EXPECT_NEAR(g[k], fd, 1e-3 + 1e-3 * std::abs(fd))
                    << "coordinate " << k << " at " << q.transpose();
            }
            ++checked;
        }
        EXPECT_EQ(checked, 5);
        // x and y move every link point by exactly their step: their reach is 1.
        EXPECT_EQ(robot->jointReach()[0], 1.0);
        EXPECT_EQ(robot->jointReach()[1], 1.0);
        EXPECT_GE(robot->jointReach()[2], robot->jointReach()[3]);
    }

    TEST(PlanarBase, AnArmSceneBoundsTheBaseByItsObstacles)
    {
        const TempDir dir;
        auto robot = std::make_shared<const UrdfRobot>(options(kPlanar, srdfWith(dir, kPlanarJoint)));
        const std::string obstacles =
            dir.file("walls.json", R"({"dimension": 3, "bounds": [[-9,9],[-9,9],[0,3]],
            "obstacles": [{"type": "box", "center": [-3,0,1], "size": [0.2,4,2]},
                          {"type": "box", "center": [4,1,1], "size": [0.2,6,2]}]})");
        const auto scene = loadArmScene(robot, obstacles);
        EXPECT_NEAR(scene->bounds().lo()[0], -3.1, 1e-9);
        EXPECT_NEAR(scene->bounds().hi()[0], 4.1, 1e-9);
        EXPECT_NEAR(scene->bounds().lo()[1], -2.0, 1e-9);
        EXPECT_NEAR(scene->bounds().hi()[1], 4.0, 1e-9);
        EXPECT_EQ(scene->bounds().lo()[3], robot->jointBounds().lo()[3]);
    }

    TEST(PlanarBase, RefusesWhatItCannotPlanFor)
    {
        const TempDir dir;
        auto error = [&](const std::string& joints)
        { return errorOf<Error>([&] { UrdfRobot robot(options(kPlanar, srdfWith(dir, joints))); }); };
        EXPECT_NE(error("<virtual_joint name=\"b\" type=\"planar\" parent_frame=\"w\" child_link=\"link2\"/>")
                      .find("child link 'link2' is not the URDF's root link 'base_link'"),
                  std::string::npos);
        EXPECT_NE(
            error("<virtual_joint name=\"b\" type=\"wheeled\" parent_frame=\"w\" child_link=\"base_link\"/>")
                .find("base.srdf:3: virtual_joint 'b': type 'wheeled' is none of fixed, planar, floating"),
            std::string::npos);
        EXPECT_NE(error("<virtual_joint name=\"b\" type=\"planar\" child_link=\"base_link\"/>")
                      .find("parent_frame"),
                  std::string::npos);
        EXPECT_NE(error(std::string(kPlanarJoint) + kPlanarJoint).find("a second planar base"),
                  std::string::npos);
        // A fixed or floating virtual joint (MoveIt's arms have one) changes nothing.
        for (const std::string type : {"fixed", "floating"})
        {
            const UrdfRobot still(
                options(kPlanar, srdfWith(dir, "<virtual_joint name=\"b\" type=\"" + type +
                                                   "\" parent_frame=\"w\" child_link=\"base_link\"/>")));
            EXPECT_FALSE(still.hasPlanarBase()) << type;
            EXPECT_EQ(still.dimension(), 3u) << type;
        }
    }
}  // namespace ompl_hnt
