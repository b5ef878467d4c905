#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/SceneLoader.h"

using namespace ompl_hnt;
using ompl_hnt::test::TempDir;

namespace
{
    // The scene written and read back.
    std::shared_ptr<const Scene> roundTrip(const Scene& scene, const TempDir& dir)
    {
        const std::string path = dir.path("written.json");
        saveSceneFile(scene, path);
        return loadSceneFile(path);
    }
}  // namespace

TEST(SceneFileWriter, AGeneratedSceneReadsBackWithItsFingerprint)
{
    TempDir dir;
    for (const char* spec :
         {"gen:rooms2d?rows=3&cols=3&seed=1", "gen:building3d?floors=2&rows=2&cols=2&seed=1"})
    {
        const auto scene = loadScene(spec);
        const auto back = roundTrip(*scene, dir);
        EXPECT_EQ(back->fingerprint(), scene->fingerprint()) << spec;
        EXPECT_EQ(back->obstacleCount(), scene->obstacleCount()) << spec;
        EXPECT_EQ(back->dimension(), scene->dimension()) << spec;
    }
}

TEST(SceneFileWriter, AMapReadsBackAsItsRectanglesAndTheRobotKeepsItsRadius)
{
    TempDir dir;
    const auto scene = loadMovingAIMap(dir.file("m.map", test::mapText({"....", ".@@.", "...."})), 0.25);
    const auto back = roundTrip(*scene, dir);
    EXPECT_EQ(back->fingerprint(), scene->fingerprint());
    EXPECT_EQ(back->occupancyGrid(), nullptr);  // the cells become boxes
    EXPECT_NEAR(back->clearance(Eigen::Vector2d(0.5, 0.5)), scene->clearance(Eigen::Vector2d(0.5, 0.5)),
                1e-12);
}

TEST(SceneFileWriter, AnEditOfTheTextChangesTheFingerprint)
{
    TempDir dir;
    const auto scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=1");
    std::string text = sceneFileText(*scene);
    const std::string::size_type last = text.rfind("\n ]");
    text.insert(last, ",\n  {\"type\":\"box\",\"center\":[5,5],\"size\":[1,1]}");
    const auto edited = loadSceneFile(dir.file("edited.json", text));
    EXPECT_EQ(edited->obstacleCount(), scene->obstacleCount() + 1);
    EXPECT_NE(edited->fingerprint(), scene->fingerprint());
}

TEST(SceneFileWriter, WhatAJsonSceneCannotSayIsRefusedByName)
{
    TempDir dir;
    UrdfRobotOptions options;
    options.urdf = std::string(OMPL_HNT_ROBOTS_DIR) + "/planar3.urdf";
    const auto arm = loadArmScene(std::make_shared<const UrdfRobot>(options),
                                  std::string(OMPL_HNT_ROBOTS_DIR) + "/planar3_scene.yaml");
    dir.file("plate.stl", test::unitPlateStl());
    const auto mesh = test::jsonScene(dir, R"({"dimension": 3, "bounds": [[-1,2],[-1,2],[-1,2]],
        "obstacles": [{"type": "mesh", "path": "plate.stl"}]})");
    const auto refusal = [](const Scene& scene)
    {
        try
        {
            sceneFileText(scene);
        }
        catch (const ArgumentError& e)
        {
            return std::string(e.what());
        }
        return std::string("(written)");
    };
    EXPECT_NE(refusal(*arm).find("only a point robot"), std::string::npos) << refusal(*arm);
    EXPECT_NE(refusal(*mesh).find("obstacle 0 is a mesh"), std::string::npos) << refusal(*mesh);
    EXPECT_THROW(saveSceneFile(*mesh, dir.path("never.json")), ArgumentError);
    EXPECT_FALSE(std::filesystem::exists(dir.path("never.json")));
}

TEST(SceneFileWriter, AScenesOwnFileIsNeverWrittenOver)
{
    TempDir dir;
    const std::string path = dir.file("own.json", R"({"dimension": 2, "bounds": [[0,4],[0,4]]})");
    const auto scene = loadSceneFile(path);
    EXPECT_THROW(saveSceneFile(*scene, path), ArgumentError);
    EXPECT_EQ(test::fileBytes(path), R"({"dimension": 2, "bounds": [[0,4],[0,4]]})");
}
