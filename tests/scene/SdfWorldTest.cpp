#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <filesystem>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/scene/SceneStatistics.h"
#include "ompl_hnt/scene/SdfWorld.h"

using namespace ompl_hnt;
using ompl_hnt::test::expectFileError;
using ompl_hnt::test::TempDir;

namespace
{
    const std::string kHouse =
        std::string(OMPL_HNT_SHARED_DATA) + "/turtlebot3_house/turtlebot3_house/model.sdf";

    /** An SDF 1.8 world of one model holding \e collisions in link 'l' (pose \e linkPose) and a nested model.
     */
    std::string world(const std::string& collisions, const std::string& linkPose = "0 0 0 0 0 0")
    {
        return R"(<?xml version="1.0"?>
<sdf version="1.8">
  <world name="w">
    <model name="room">
      <static>true</static>
      <pose>10 0 0 0 0 1.5707963267948966</pose>
      <link name="l">
        <pose>)" +
               linkPose + R"(</pose>
        )" + collisions +
               R"(
      </link>
    </model>
  </world>
</sdf>
)";
    }

    std::string box(const std::string& name, const std::string& pose, const std::string& size)
    {
        return "<collision name='" + name + "'><pose>" + pose + "</pose><geometry><box><size>" + size +
               "</size></box></geometry></collision>";
    }
}  // namespace

TEST(SdfWorld, ComposesModelLinkAndCollisionPosesUpToTheWorld)
{
    TempDir dir;
    // The model stands at x = 10 turned a quarter about z; the link 1 m along the model's x (world +y), the
    // box 2 m along the link's x (world +y) and 0.5 m up.
    const std::string path = dir.file(
        "w.sdf",
        world(box("b", "2 0 0.5 0 0 0", "1 2 1") +
                  "<collision name='p'><geometry><plane><normal>0 0 1</normal></plane></geometry></collision>"
                  "<collision name='s'><pose>0 0 3 0 0 0</pose><geometry><sphere><radius>0.25</radius>"
                  "</sphere></geometry></collision>"
                  "<collision name='c'><pose>0 1 0 1.5707963267948966 0 0</pose><geometry><cylinder>"
                  "<radius>0.1</radius><length>2</length></cylinder></geometry></collision>",
              "1 0 0 0 0 0"));
    const SdfObstacles sdf = loadSdfObstacles(path);
    ASSERT_EQ(sdf.obstacles.size(), 3u);
    EXPECT_EQ(sdf.planes, 1u);
    const Obstacle& b = sdf.obstacles[0];
    EXPECT_EQ(b.type, Obstacle::Type::Box);
    EXPECT_TRUE(b.center.isApprox(Eigen::Vector3d(10, 3, 0.5), 1e-9)) << b.center.transpose();
    // The box's x side (1 m) now runs along world y.
    EXPECT_TRUE((b.rotation * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY(), 1e-9));
    EXPECT_TRUE(sdf.obstacles[1].center.isApprox(Eigen::Vector3d(10, 1, 3), 1e-9));
    EXPECT_DOUBLE_EQ(sdf.obstacles[1].radius, 0.25);
    const Obstacle& c = sdf.obstacles[2];
    EXPECT_TRUE(c.center.isApprox(Eigen::Vector3d(9, 1, 0), 1e-9)) << c.center.transpose();
    EXPECT_DOUBLE_EQ(c.height, 2.0);
    // Rolled a quarter about the link's x (world y): the axis lies along world x.
    EXPECT_NEAR(std::abs((c.rotation * Eigen::Vector3d::UnitZ()).x()), 1.0, 1e-9);

    const auto scene = loadScene(path);  // .sdf through loadScene, bounds around the obstacles
    EXPECT_EQ(scene->dimension(), 3u);
    EXPECT_NEAR(scene->bounds().lo()[2], -0.1, 1e-9);  // the cylinder reaches below the floor
    EXPECT_NEAR(scene->bounds().hi()[2], 3.25, 1e-9);
    EXPECT_NEAR(scene->bounds().hi()[1], 3.5, 1e-9);  // the box: 1 m wide along world y about y = 3
}

TEST(SdfWorld, ResolvesModelUrisOfMeshesAndScalesThem)
{
    TempDir dir;
    std::filesystem::create_directories(dir.root() / "props" / "meshes");
    dir.file("props/meshes/plate.stl", test::unitPlateStl());
    const std::string path = dir.file(
        "w.sdf",
        world("<collision name='m'><pose>0 0 1 0 0 0</pose><geometry><mesh><uri>model://props/meshes/"
              "plate.stl</uri><scale>2 2 2</scale></mesh></geometry></collision>"));
    const SdfObstacles sdf = loadSdfObstacles(path);
    ASSERT_EQ(sdf.obstacles.size(), 1u);
    ASSERT_TRUE(sdf.obstacles[0].mesh);
    // The plate's corner (1, 1, 0), scaled by 2, lifted 1 m, then turned with the model and moved to x = 10.
    EXPECT_TRUE(sdf.obstacles[0].mesh->vertices[2].isApprox(Eigen::Vector3d(8, 2, 1), 1e-9))
        << sdf.obstacles[0].mesh->vertices[2].transpose();
    // A scale of 0 is named with the world and the collision that scaled the mesh, not the mesh alone.
    const std::string flat = dir.file(
        "flat.sdf",
        world("<collision name='m'><geometry><mesh><uri>model://props/meshes/plate.stl</uri><scale>2 0 "
              "2</scale>"
              "</mesh></geometry></collision>"));
    expectFileError([&] { loadSdfObstacles(flat); }, {"flat.sdf", "collision 'm'", "scale must be finite"});
}

TEST(SdfWorld, ARobotTallerThanTheWorldIsRefused)
{
    const TempDir dir;
    const std::string path = dir.file("low.sdf", world(box("slab", "0 0 0.5 0 0 0", "2 2 1")));
    EXPECT_NEAR(loadSdfScene(path, 0.3)->bounds().hi().z(), 0.7, 1e-9);
    try
    {
        loadSdfScene(path, 0.6);
        ADD_FAILURE() << "a ball of radius 0.6 fits in 1 m";
    }
    catch (const ArgumentError& e)
    {
        EXPECT_NE(std::string(e.what()).find("a robot of radius 0.6 does not fit"), std::string::npos)
            << e.what();
    }
}

TEST(SdfWorld, BadFilesNameTheElementOrTheLine)
{
    TempDir dir;
    expectFileError([&] { loadSdfObstacles(dir.file("bad.sdf", "<sdf version='1.8'><world name='w'>")); },
                    {"bad.sdf", "malformed SDF"});
    expectFileError([&] { loadSdfObstacles(dir.path("missing.sdf")); }, {"missing.sdf"});
    expectFileError(
        [&]
        {
            loadSdfObstacles(dir.file(
                "capsule.sdf", world("<collision name='pill'><geometry><capsule><radius>1</radius><length>1"
                                     "</length></capsule></geometry></collision>")));
        },
        {"capsule.sdf", "model 'room' link 'l' collision 'pill'", "unsupported geometry"});
    expectFileError(
        [&]
        {
            loadSdfObstacles(
                dir.file("nomesh.sdf", world("<collision name='m'><geometry><mesh><uri>model://nope/"
                                             "x.stl</uri></mesh></geometry></collision>")));
        },
        {"nomesh.sdf", "collision 'm'", "model://nope/x.stl", "not found"});
    expectFileError([&] { loadSdfObstacles(dir.file("empty.sdf", world(""))); },
                    {"empty.sdf", "no collision"});
    expectFileError(
        [&]
        {
            loadSdfObstacles(dir.file(
                "far.sdf", world(box("a", "0 0 0 0 0 0", "1 1 1") + box("b", "1e200 0 0 0 0 0", "1 1 1"))));
        },
        {"far.sdf", "collision 'b'", "reaches beyond +-1e6"});
}

TEST(SdfWorld, TheTurtleBot3HouseLoadsWithItsWallsDoorsAndFurniture)
{
    if (!std::filesystem::exists(kHouse))
        GTEST_SKIP() << "no " << kHouse;
    const SdfObstacles sdf = loadSdfObstacles(kHouse);
    EXPECT_EQ(sdf.obstacles.size(), 108u);  // every <collision> of the model and its nested furniture
    std::size_t meshes = 0;
    for (const Obstacle& o : sdf.obstacles)
        if (o.mesh)
        {
            ++meshes;
            double lowest = 1e9;
            for (const auto& v : o.mesh->vertices)
                lowest = std::min(lowest, v.z());
            EXPECT_NEAR(lowest, 0.0, 0.01);  // Collada's Z_UP kept: the furniture stands on the floor
        }
    EXPECT_EQ(meshes, 4u);  // mailbox, two trash cans, marble table
    const auto house = loadScene(kHouse);
    const Eigen::Vector3d size = house->bounds().hi() - house->bounds().lo();
    EXPECT_NEAR(size.x(), 15.15, 0.05);
    EXPECT_NEAR(size.y(), 10.7, 0.05);
    EXPECT_NEAR(size.z(), 2.5, 1e-6);
    EXPECT_EQ(computeSceneStatistics(*house).components, 1);  // rooms joined by door openings
    // A ball of radius 0.2 flies between the floor and the wall tops, and still passes every door.
    const auto ball = loadScene(kHouse, 0.2);
    EXPECT_NEAR(ball->bounds().lo().z(), 0.2, 1e-9);
    EXPECT_NEAR(ball->bounds().hi().z(), 2.3, 1e-9);
    EXPECT_EQ(computeSceneStatistics(*ball).components, 1);
    // The world that places it includes the house by model:// and Gazebo Fuel's ground plane and sun, which
    // are left out offline.
    const auto world = std::filesystem::path(kHouse).parent_path().parent_path() / "turtlebot3_house.world";
    EXPECT_EQ(loadSdfObstacles(world.string()).obstacles.size(), 108u);
}
