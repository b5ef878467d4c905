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
