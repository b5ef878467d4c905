#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/render/ArmPictures.h"
#include "ompl_hnt/scene/SceneLoader.h"

using namespace ompl_hnt;

namespace
{
    std::string bytesOf(const std::string& path)
    {
        std::ifstream in(path, std::ios::binary);
        std::stringstream s;
        s << in.rdbuf();
        return s.str();
    }

    std::shared_ptr<const UrdfRobot> planarArm()
    {
        UrdfRobotOptions o;
        o.urdf = std::string(OMPL_HNT_ROBOTS_DIR) + "/planar3.urdf";
        return std::make_shared<const UrdfRobot>(o);
    }
}  // namespace

TEST(ArmPictures, DrawsThePosesOfThePathAndOnlyThem)
{
    test::TempDir dir;
    const auto robot = planarArm();
    const auto scene = loadArmScene(robot, std::string(OMPL_HNT_ROBOTS_DIR) + "/planar3_scene.yaml");
    const std::vector<Eigen::VectorXd> path{Eigen::Vector3d(2.6, 0.4, 0.4), Eigen::Vector3d(0.6, 0.4, 0.4)};
    auto picture = drawArmPath(*scene, *robot, path, 4, 600);
    picture->save(dir.path("a.png"));
    const auto [width, height] = test::pngSize(dir.path("a.png"));
    EXPECT_GT(width, 600);  // the legend's margin beside the drawing
    EXPECT_GT(height, 100);
    drawArmPath(*scene, *robot, path, 4, 600)->save(dir.path("again.png"));
    EXPECT_EQ(bytesOf(dir.path("a.png")), bytesOf(dir.path("again.png")));
    const std::vector<Eigen::VectorXd> other{Eigen::Vector3d(2.6, 0.4, 0.4), Eigen::Vector3d(0.6, -0.4, 0.4)};
    drawArmPath(*scene, *robot, other, 4, 600)->save(dir.path("other.png"));
    EXPECT_NE(bytesOf(dir.path("a.png")), bytesOf(dir.path("other.png")));

    EXPECT_THROW(drawArmPath(*scene, *robot, {}), ArgumentError);
    EXPECT_THROW(drawArmPath(*scene, *robot, {Eigen::Vector2d(0, 0)}), ArgumentError);
}

TEST(ArmPictures, AMobileManipulatorIsDrawnFromAboveOverTheWholeFloor)
{
    test::TempDir dir;
    UrdfRobotOptions o;
    o.urdf = std::string(OMPL_HNT_ROBOTS_DIR) + "/planar3.urdf";
    o.srdf = dir.file("base.srdf",
                      "<robot name=\"planar3\"><virtual_joint name=\"base\" type=\"planar\" "
                      "parent_frame=\"world\" child_link=\"base_link\"/></robot>");
    const auto robot = std::make_shared<const UrdfRobot>(o);
    // A floor 20 x 5 (the walls' box): the picture is its shape, whatever the robot's reach.
    const std::string walls = dir.file("walls.json", R"({"dimension": 3, "bounds": [[-20,20],[-20,20],[0,3]],
        "obstacles": [{"type": "box", "center": [0,-2.5,1], "size": [20,0.2,2]},
                      {"type": "box", "center": [0,2.5,1], "size": [20,0.2,2]}]})");
    const auto scene = loadArmScene(robot, walls);
    Eigen::VectorXd from(6), to(6);
    from << -8, 0, 0, 0.5, 0.2, 0.1;
    to << 8, 0, 1, -0.5, 0.2, 0.1;
    auto picture = drawArmPath(*scene, *robot, {from, to}, 4, 800);
    EXPECT_EQ(picture->width(), 800);
    EXPECT_NEAR(double(picture->height()) / picture->width(), 5.2 / 20.0, 0.02);
}
