// URDF arms: parsing, kinematics, clearance and its gradient, the free-radius guarantee, self-collision,
// and the errors bad input gets.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/PlanningSceneFile.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "robot/ArmFixtures.h"

namespace ompl_hnt
{
    using namespace test;

    TEST(UrdfRobot, ParsesJointsLimitsAndLinks)
    {
        const auto robot = planar();
        EXPECT_EQ(robot->name(), "planar3");
        EXPECT_EQ(robot->dimension(), 3u);
        EXPECT_EQ(robot->jointNames(), (std::vector<std::string>{"joint1", "joint2", "joint3"}));
        EXPECT_NEAR(robot->jointBounds().lo()[1], -2.6, 1e-12);
        EXPECT_NEAR(robot->jointBounds().hi()[0], M_PI, 1e-6);
        EXPECT_EQ(robot->linkNames().front(), "base_link");
        // link1-link3, base-link2 and base-link3 can meet; parent/child pairs are skipped.
        EXPECT_EQ(robot->selfCollisionPairs().size(), 3u);
    }

    TEST(UrdfRobot, ForwardKinematics)
    {
        const auto robot = planar();
        const Eigen::Vector3d q0(0, 0, 0), q1(M_PI / 2, 0, 0), q2(0, M_PI / 2, -M_PI / 2);
        EXPECT_TRUE(robot->linkPose("tool", q0).translation().isApprox(Eigen::Vector3d(3, 0, 0), 1e-12));
        EXPECT_TRUE(robot->linkPose("tool", q1).translation().isApprox(Eigen::Vector3d(0, 3, 0), 1e-12));
        EXPECT_TRUE(robot->linkPose("tool", q2).translation().isApprox(Eigen::Vector3d(2, 1, 0), 1e-12));
        EXPECT_THROW(robot->linkPose("nope", q0), ArgumentError);
        EXPECT_THROW(robot->linkPose("tool", Eigen::Vector2d(0, 0)), ArgumentError);
    }

    TEST(UrdfRobot, PosedLinksGiveEveryLinksPoseParentAndSpheres)
    {
        const auto robot = planar();
        const Eigen::Vector3d q(0.3, -0.5, 1.1);
        const auto links = robot->posedLinks(q);
        ASSERT_EQ(links.size(), robot->linkNames().size());
        EXPECT_EQ(links.front().parent, -1);
        for (std::size_t i = 0; i < links.size(); ++i)
        {
            EXPECT_EQ(links[i].name, robot->linkNames()[i]);
            EXPECT_LT(links[i].parent, static_cast<int>(i));  // parents first
            EXPECT_TRUE(links[i].pose.isApprox(robot->linkPose(links[i].name, q), 1e-12));
            EXPECT_TRUE(links[i].spheres.empty());  // boxes and cylinders: not a sphere model
        }
        if (!std::filesystem::exists(kUr5 + "/ur5_spherized.urdf"))
            GTEST_SKIP() << "no " << kUr5;
        const UrdfRobot ur5(options(kUr5 + "/ur5_spherized.urdf"));
        const Eigen::VectorXd home = Eigen::VectorXd::Zero(6);
        std::size_t spheres = 0;
        for (const auto& link : ur5.posedLinks(home))
            for (const auto& [centre, radius] : link.spheres)
            {
                ++spheres;
                EXPECT_GT(radius, 0.0);
                EXPECT_LE((centre - link.pose.translation()).norm(), 2.0) << link.name;
            }
        EXPECT_GT(spheres, 20u);
    }

    TEST(UrdfRobot, ClearanceIsTheLinkObstacleDistance)
    {
        // Straight arm, link 3 ends at x = 3; a ball of radius 0.25 at x = 3.5 leaves 0.25.
        const auto scene = planarScene({Obstacle::sphere({3.5, 0, 0}, 0.25)}, false);
        EXPECT_NEAR(scene->clearance(Eigen::Vector3d(0, 0, 0)), 0.25, 1e-6);
        // Turned by 90 degrees the fixed base (radius 0.1) is nearest: 3.5 - 0.1 - 0.25.
        EXPECT_NEAR(scene->clearance(Eigen::Vector3d(M_PI / 2, 0, 0)), 3.15, 1e-6);
        const auto hit = planarScene({Obstacle::sphere({2.5, 0, 0}, 0.25)});
        EXPECT_LE(hit->clearance(Eigen::Vector3d(0, 0, 0)), 0.0);
        EXPECT_FALSE(hit->isValid(Eigen::Vector3d(0, 0, 0)));
    }

    TEST(UrdfRobot, ClearanceGradientMatchesFiniteDifferences)
    {
        const auto scene =
            planarScene({Obstacle::sphere({1.5, 1.8, 0}, 0.3), Obstacle::box({2.5, -1, 0}, {0.4, 0.4, 1})});
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> angle(-2.0, 2.0);
        int checked = 0;
        for (int trial = 0; trial < 40 && checked < 10; ++trial)
        {
            const Eigen::Vector3d q(angle(rng), angle(rng), angle(rng));
            Eigen::VectorXd g;
            const double c = scene->clearance(q, &g);
            if (!(c > 0.05))
                continue;
            for (int k = 0; k < 3; ++k)
            {
                Eigen::Vector3d a = q, b = q;
                a[k] += 1e-6;
                b[k] -= 1e-6;
                const double fd = (scene->clearance(a) - scene->clearance(b)) / 2e-6;
                // FCL's nearest points (GJK) are good to about 1e-4.
                EXPECT_NEAR(g[k], fd, 1e-3 + 1e-3 * std::abs(fd)) << "joint " << k << " at " << q.transpose();
            }
            ++checked;
        }
        EXPECT_GE(checked, 5);
    }

    TEST(UrdfRobot, FreeRadiusIsCollisionFreeAndBoundsLinkMotion)
    {
        const auto scene =
            planarScene({Obstacle::sphere({1.5, 1.8, 0}, 0.3), Obstacle::box({2.5, -1, 0}, {0.4, 0.4, 1})});
        const auto& robot = static_cast<const UrdfRobot&>(scene->robot());
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> angle(-2.5, 2.5), unit(-1, 1);
        int tested = 0;
        for (int trial = 0; trial < 300; ++trial)
        {
            const Eigen::Vector3d q(angle(rng), angle(rng), angle(rng));
            const double c = scene->clearance(q);
            Eigen::Vector3d u(unit(rng), unit(rng), unit(rng));
            u.normalize();
            const double step = 0.3 * unit(rng) + 0.3;
            const Eigen::Vector3d moved = robot.linkPose("tool", q + step * u).translation();
            EXPECT_LE((moved - robot.linkPose("tool", q).translation()).norm(),
                      robot.lipschitz() * step + 1e-9);
            if (!(c > 0))
                continue;
            const double r = robot.freeRadius(c);
            EXPECT_GT(scene->clearance(q + 0.999 * r * u), 0.0) << q.transpose();
            // The per-joint step is at least as long, and along it no link moves more than the clearance.
            const double t = robot.freeStep(c, u);
            EXPECT_GE(t, r * (1 - 1e-12));
            for (const double share : {0.25, 0.5, 0.75, 0.999})
            {
                EXPECT_GT(scene->clearance(q + share * t * u), 0.0) << q.transpose();
                for (const std::string& link : robot.linkNames())
                    EXPECT_LE((robot.linkPose(link, q + share * t * u).translation() -
                               robot.linkPose(link, q).translation())
                                  .norm(),
                              c + 1e-9);
            }
            ++tested;
        }
        EXPECT_GT(tested, 50);
        EXPECT_NEAR(robot.lipschitz(),
                    std::sqrt(std::pow(3.005, 2) + std::pow(2.005, 2) + std::pow(1.005, 2)), 0.01);
        EXPECT_NEAR(robot.jointReach()[2], 1.005, 0.01);
        // Moving the last joint alone, only its link moves: a step three times as long as freeRadius().
        EXPECT_NEAR(robot.freeStep(0.1, Eigen::Vector3d::UnitZ()) / robot.freeRadius(0.1),
                    robot.lipschitz() / robot.jointReach()[2], 1e-9);
    }

    TEST(UrdfRobot, SelfCollisionAndSrdfPairs)
    {
        // Folded back, link 3 crosses link 1.
        const Eigen::Vector3d folded(0, 2.6, 2.6);
        EXPECT_LE(planarScene({})->clearance(folded), 0.0);
        EXPECT_GT(planarScene({}, false)->clearance(folded), 0.0);
        const test::TempDir dir;
        const std::string srdf = dir.file("planar3.srdf", R"(<?xml version="1.0"?>
<robot name="planar3">
  <disable_collisions link1="link3" link2="link1" reason="Test"/>
</robot>)");
        const auto robot = planar(true, srdf);
        EXPECT_EQ(robot->selfCollisionPairs().size(), 2u);
        const auto scene = std::make_shared<Scene>(
            "t", robot->jointBounds(), std::make_shared<CollisionWorld>(3, std::vector<Obstacle>{}), robot);
        EXPECT_GT(scene->clearance(folded), 0.0);
        // Self-collision distances count half (both links move): straight, link 1 and link 3 are 1 apart.
        EXPECT_NEAR(planarScene({})->clearance(Eigen::Vector3d(0, 0, 0)), 0.45, 1e-6);
    }

    TEST(UrdfRobot, BadInputNamesTheProblem)
    {
        const test::TempDir dir;
        EXPECT_NE(errorOf<FileError>([&] { UrdfRobot r(options(dir.file("missing", "") + "x")); })
                      .find("not found"),
                  std::string::npos);
        EXPECT_NE(
            errorOf<FileError>([&] { UrdfRobot r(options(dir.file("bad.urdf", "<robot name='x'><link"))); })
                .find("not a valid URDF"),
            std::string::npos);
        UrdfRobotOptions unknown = options(kPlanar);
        unknown.activeJoints = {"joint1", "elbow"};
        EXPECT_NE(errorOf<ArgumentError>([&] { UrdfRobot r(unknown); }).find("unknown joint 'elbow'"),
                  std::string::npos);
        UrdfRobotOptions fixed = options(kPlanar);
        fixed.activeJoints = {"tool_joint"};
        EXPECT_NE(errorOf<ArgumentError>([&] { UrdfRobot r(fixed); }).find("'tool_joint' is fixed"),
                  std::string::npos);
        UrdfRobotOptions chain = options(kPlanar);
        chain.baseLink = "link2";
        chain.tipLink = "link1";
        EXPECT_NE(
            errorOf<ArgumentError>([&] { UrdfRobot r(chain); }).find("no chain from 'link2' to 'link1'"),
            std::string::npos);
        chain.tipLink = "gripper";
        EXPECT_NE(errorOf<ArgumentError>([&] { UrdfRobot r(chain); }).find("unknown link 'gripper'"),
                  std::string::npos);
        const std::string inverted =
            brokenUrdf(dir, R"(lower="-2.6" upper="2.6")", R"(lower="2.6" upper="-2.6")");
        EXPECT_NE(errorOf<ArgumentError>([&] { UrdfRobot r(options(inverted)); })
                      .find("joint 'joint2': limits inverted"),
                  std::string::npos);
        const std::string mesh =
            brokenUrdf(dir, R"(<geometry><box size="1 0.1 0.1"/></geometry>)",
                       R"(<geometry><mesh filename="package://arm/meshes/gone.stl"/></geometry>)");
        EXPECT_NE(errorOf<FileError>([&] { UrdfRobot r(options(mesh)); })
                      .find("link 'link1': mesh 'package://arm/meshes/gone.stl' not found"),
                  std::string::npos);
        const std::string flat = brokenUrdf(
            dir, R"(<geometry><box size="1 0.1 0.1"/></geometry>)",
            R"(<geometry><mesh filename="package://arm/meshes/gone.stl" scale="1 0 1"/></geometry>)");
        EXPECT_NE(errorOf<FileError>([&] { UrdfRobot r(options(flat)); })
                      .find("broken.urdf: link 'link1': mesh 'package://arm/meshes/gone.stl': scale must be"),
                  std::string::npos);
        const std::string floating = brokenUrdf(dir, R"(<joint name="joint3" type="revolute">)",
                                                R"(<joint name="joint3" type="floating">)");
        EXPECT_NE(errorOf<ArgumentError>([&] { UrdfRobot r(options(floating)); })
                      .find("joint 'joint3': unsupported type"),
                  std::string::npos);
        // urdfdom leaves links outside the tree out, with their geometry: a link that is its own parent, a
        // loop of links cut off from the root. Refused, naming them.
        const std::string ghost = R"(<link name="ghost"><collision><geometry><box size="1 1 1"/></geometry>
            </collision></link>)";
        const std::string selfParent =
            brokenUrdf(dir, "</robot>",
                       ghost + R"(<joint name="haunt" type="fixed"><parent link="ghost"/><child link="ghost"/>
                       </joint></robot>)");
        EXPECT_NE(errorOf<FileError>([&] { UrdfRobot r(options(selfParent)); })
                      .find("link 'ghost' is not attached to the root link"),
                  std::string::npos);
        const std::string loop =
            brokenUrdf(dir, "</robot>",
                       ghost + R"(<link name="wraith"/><joint name="a" type="fixed"><parent link="ghost"/>
            <child link="wraith"/></joint><joint name="b" type="fixed"><parent link="wraith"/>
            <child link="ghost"/></joint></robot>)");
        EXPECT_NE(errorOf<FileError>([&] { UrdfRobot r(options(loop)); })
                      .find("links 'ghost', 'wraith' are not attached to the root link"),
                  std::string::npos);
        // urdfdom drops a collision element it cannot read, and the robot would shrink: refused.
        const std::string nanBox =
            brokenUrdf(dir, R"(<box size="1 0.1 0.1"/>)", R"(<box size="nan 0.1 0.1"/>)");
        EXPECT_NE(errorOf<FileError>([&] { UrdfRobot r(options(nanBox)); }).find("collision element"),
                  std::string::npos);
        const std::string nanOrigin = brokenUrdf(dir, R"(<origin xyz="0.5 0 0" rpy="0 0 0"/>)",
                                                 R"(<origin xyz="nan 0 0" rpy="0 0 0"/>)");
        EXPECT_NE(errorOf<FileError>([&] { UrdfRobot r(options(nanOrigin)); }).find("collision element"),
                  std::string::npos);
        // TinyXML reads past its buffer on a UTF-8 sequence cut off at the end (found by fuzz/SrdfFuzzer).
        UrdfRobotOptions cutSrdf = options(kPlanar);
        cutSrdf.srdf = dir.file("cut.srdf", "<robot><disable_collisions link1='a' link2='b'/></robot>\xec");
        EXPECT_NE(errorOf<FileError>([&] { UrdfRobot r(cutSrdf); }).find("not UTF-8 text (byte"),
                  std::string::npos);
        EXPECT_NE(errorOf<FileError>(
                      [&] { UrdfRobot r(options(dir.file("cut.urdf", readFile(kPlanar) + "\xe2\x82"))); })
                      .find("not UTF-8 text"),
                  std::string::npos);
        UrdfRobotOptions badSrdf = options(kPlanar);
        badSrdf.srdf = dir.file("bad.srdf", "<robot><disable_collisions link1='a'/></robot>");
        EXPECT_NE(errorOf<FileError>([&] { UrdfRobot r(badSrdf); }).find("without link1 and link2"),
                  std::string::npos);
    }

    /** A chain of \e links links whose first \e movable joints are revolute, the rest fixed. */
    std::string chainUrdf(int links, int movable, bool geometry = false)
    {
        std::string urdf = "<?xml version=\"1.0\"?>\n<robot name=\"long\">\n";
        const std::string box =
            geometry ? R"(<collision><geometry><box size="0.1 0.02 0.02"/></geometry></collision>)" : "";
        for (int i = 0; i < links; ++i)
            urdf += "<link name=\"l" + std::to_string(i) + "\">" + box + "</link>\n";
        for (int i = 1; i < links; ++i)
            urdf += "<joint name=\"j" + std::to_string(i) + "\" type=\"" +
                    (i <= movable ? "revolute" : "fixed") + "\"><parent link=\"l" + std::to_string(i - 1) +
                    "\"/><child link=\"l" + std::to_string(i) +
                    "\"/><origin xyz=\"0.1 0 0\"/><axis xyz=\"0 0 1\"/><limit lower=\"-1\" upper=\"1\" "
                    "effort=\"1\" velocity=\"1\"/></joint>\n";
        return urdf + "</robot>\n";
    }

    TEST(UrdfRobot, AChainOfThousandsOfLinksLoadsWithoutRecursion)
    {
        const test::TempDir dir;
        constexpr int kLinks = static_cast<int>(UrdfRobot::kMaxLinks);
        const UrdfRobot robot(options(dir.file("long.urdf", chainUrdf(kLinks, 1))));
        EXPECT_EQ(robot.dimension(), 1u);
        EXPECT_EQ(robot.linkNames().size(), static_cast<std::size_t>(kLinks));
        EXPECT_EQ(robot.linkNames().back(), "l" + std::to_string(kLinks - 1));
    }

    TEST(UrdfRobot, WhatGrowsWithItsSquareIsBoundedAndTheBoundNamed)
    {
        // Past these bounds a load takes seconds and gigabytes (a 1,000-link chain of movable joints, boxes
        // on every link: 8.5 s and 1 GB); it is refused at once, naming the bound.
        const test::TempDir dir;
        EXPECT_NE(
            errorOf<ArgumentError>([&] { UrdfRobot r(options(dir.file("a.urdf", chainUrdf(2001, 1)))); })
                .find("more than 2000 links (UrdfRobot::kMaxLinks"),
            std::string::npos);
        EXPECT_NE(
            errorOf<FileError>([&] { UrdfRobot r(options(dir.file("b.urdf", chainUrdf(1000, 999, true)))); })
                .find("999 movable joints to plan with, more than 64"),
            std::string::npos);
        // Links that never move against each other make no pairs: a long chain of one joint loads.
        EXPECT_NO_THROW(UrdfRobot r(options(dir.file("c.urdf", chainUrdf(500, 1, true)))));
        UrdfRobotOptions moving = options(dir.file("d.urdf", chainUrdf(500, 60, true)));
        moving.disableDefaultCollisions = false;
        EXPECT_NE(
            errorOf<FileError>([&] { UrdfRobot r(moving); }).find("link pairs for self-collision, more than"),
            std::string::npos);
    }

    TEST(UrdfRobot, ChainAndFixedPositions)
    {
        UrdfRobotOptions o = options(kPlanar);
        o.baseLink = "link1";
        o.tipLink = "tool";
        o.fixedPositions = {{"joint1", M_PI / 2}};
        const UrdfRobot robot(o);
        EXPECT_EQ(robot.jointNames(), (std::vector<std::string>{"joint2", "joint3"}));
        EXPECT_TRUE(robot.linkPose("tool", Eigen::Vector2d(0, 0))
                        .translation()
                        .isApprox(Eigen::Vector3d(0, 3, 0), 1e-12));
    }

    TEST(UrdfRobot, Ur5BoxProblemsHaveFreeStartsAndGoals)
    {
        if (!std::filesystem::exists(kUr5 + "/ur5_spherized.urdf"))
            GTEST_SKIP() << "no " << kUr5;
        UrdfRobotOptions o = options(kUr5 + "/ur5_spherized.urdf", kRobots + "/ur5_spherized.srdf");
        o.disableDefaultCollisions = true;
        const auto robot = std::make_shared<const UrdfRobot>(o);
        EXPECT_EQ(robot->dimension(), 6u);
        const std::string problems = kUr5 + "/problems_extracted/problems/box_ur5/";
        for (const char* id : {"0001", "0002", "0003", "0050", "0100"})
        {
            const auto scene = loadArmScene(robot, problems + "scene" + id + ".yaml");
            EXPECT_EQ(scene->obstacleCount(), 7u);
            const Query q = loadMotionPlanRequest(problems + "request" + id + ".yaml", *robot);
            EXPECT_TRUE(scene->isValid(q.start)) << id;
            EXPECT_TRUE(scene->isValid(q.goal)) << id;
        }
        // The mesh model (STL through assimp) agrees on problem 1 and reaches into the box at the goal.
        const auto meshes =
            std::make_shared<const UrdfRobot>(options(kUr5 + "/ur5.urdf", kUr5 + "/ur5.srdf"));
        const auto scene = loadArmScene(meshes, problems + "scene0001.yaml");
        const Query q = loadMotionPlanRequest(problems + "request0001.yaml", *meshes);
        EXPECT_TRUE(scene->isValid(q.start));
        EXPECT_TRUE(scene->isValid(q.goal));
    }
}  // namespace ompl_hnt
