#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/MeshLoader.h"

using namespace ompl_hnt;
using ompl_hnt::test::expectFileError;
using ompl_hnt::test::TempDir;

TEST(SceneFile, ParsesEveryShape)
{
    TempDir dir;
    const auto scene = test::jsonScene(dir, R"({"dimension": 3, "bounds": [[0,10],[0,10],[0,10]],
        "robot": {"type": "point", "radius": 0.5},
        "obstacles": [{"type": "box", "center": [2,2,2], "size": [2,2,2]},
                      {"type": "sphere", "center": [8,8,8], "radius": 1},
                      {"type": "cylinder", "center": [8,2,5], "radius": 1, "height": 4}]})");
    EXPECT_EQ(scene->dimension(), 3u);
    EXPECT_EQ(scene->obstacleCount(), 3u);
    // 2 from the box face at x = 3, minus the robot radius.
    EXPECT_NEAR(scene->clearance(Eigen::Vector3d(5, 2, 2)), 1.5, 1e-6);
    EXPECT_NEAR(scene->clearance(Eigen::Vector3d(8, 8, 5)), 2.0 - 0.5, 1e-6);
    EXPECT_NEAR(scene->clearance(Eigen::Vector3d(8, 5, 5)), 2.0 - 0.5, 1e-6);
}

TEST(SceneFile, BadDocumentsNameTheField)
{
    TempDir dir;
    auto load = [&](const std::string& json) { return [&dir, json] { test::jsonScene(dir, json); }; };
    expectFileError(load("{\"dimension\": 2,"), {"scene.json", "malformed JSON"});
    expectFileError(load(R"({"dimension": 4, "bounds": []})"), {"dimension", "2 or 3"});
    expectFileError(load(R"({"dimension": 2})"), {"bounds", "missing"});
    expectFileError(load(R"({"dimension": 2, "bounds": [[0,1]]})"), {"bounds", "2 [lo, hi] pairs"});
    expectFileError(load(R"({"dimension": 2, "bounds": [[0,1],[3,2]]})"), {"bounds[1]", "inverted"});
    // Finite but beyond what distances and grids survive: refused at load, not later in the roadmap.
    expectFileError(load(R"({"dimension": 2, "bounds": [[0,1e308],[0,10]]})"), {"bounds[0]", "beyond +-1e6"});
    expectFileError(load(R"({"dimension": 2, "bounds": [[0,1],[0,1]], "obstacles": [{"type": "cone"}]})"),
                    {"obstacles[0].type", "unknown obstacle type"});
    expectFileError(
        load(
            R"({"dimension": 2, "bounds": [[0,1],[0,1]], "obstacles": [{"type": "box", "center": [0,0,0], "size": [1,1]}]})"),
        {"obstacles[0].center", "2 numbers"});
    expectFileError(
        load(
            R"({"dimension": 2, "bounds": [[0,1],[0,1]], "obstacles": [{"type": "box", "center": [0,0], "size": [1,-1]}]})"),
        {"obstacles[0].size", "> 0"});
    expectFileError(
        load(
            R"({"dimension": 2, "bounds": [[0,1],[0,1]], "obstacles": [{"type": "sphere", "center": [0,0], "radius": 1, "colour": 3}]})"),
        {"obstacles[0].colour", "unknown field"});
    expectFileError(load(R"({"dimension": 2, "bounds": [[0,1],[0,1]], "robot": {"type": "arm"}})"),
                    {"robot.type"});
    expectFileError(
        load(
            R"({"dimension": 2, "bounds": [[0,1],[0,1]], "obstacles": [{"type": "mesh", "path": "x.stl"}]})"),
        {"obstacles[0].type", "dimension 3"});
    expectFileError(
        load(
            R"({"dimension": 3, "bounds": [[0,1],[0,1],[0,1]], "obstacles": [{"type": "mesh", "path": "nowhere.stl"}]})"),
        {"nowhere.stl", "not found"});
}

TEST(SceneFile, LoadsStlMeshRelativeToTheSceneFile)
{
    TempDir dir;
    // A unit square in the plane z = 0 made of two triangles, moved up to z = 5 and scaled by 4.
    dir.file("plate.stl", test::unitPlateStl());
    const auto scene = test::jsonScene(dir, R"({"dimension": 3, "bounds": [[0,10],[0,10],[0,10]],
        "obstacles": [{"type": "mesh", "path": "plate.stl", "scale": 4, "position": [0,0,5]}]})");
    EXPECT_NEAR(scene->clearance(Eigen::Vector3d(2, 2, 8)), 3.0, 1e-6);
    EXPECT_NEAR(scene->clearance(Eigen::Vector3d(2, 2, 4)), 1.0, 1e-6);
    EXPECT_NEAR(scene->clearance(Eigen::Vector3d(7, 2, 5)), 3.0, 1e-6);
    expectFileError(
        [&] {
            loadMesh(dir.file("junk.stl", "this is not a mesh"), Eigen::Vector3d::Ones(),
                     Eigen::Vector3d::Zero());
        },
        {"junk.stl"});
    expectFileError(
        [&]
        {
            test::jsonScene(dir, R"({"dimension": 3, "bounds": [[0,10],[0,10],[0,10]],
                "obstacles": [{"type": "mesh", "path": "plate.stl", "scale": 0, "position": [0,0,5]}]})");
        },
        {"scene.json", "obstacles[0].scale"});
}

TEST(SceneFile, ObstaclesBeyondTheLargestCoordinateAreRefusedAMeshNamingItsScale)
{
    // Vertices of 1e200 would overflow FCL's covariance of the triangles (its Jacobi warning on stderr).
    TempDir dir;
    dir.file("plate.stl", test::unitPlateStl());
    expectFileError(
        [&]
        {
            test::jsonScene(dir, R"({"dimension": 3, "bounds": [[0,10],[0,10],[0,10]],
                "obstacles": [{"type": "mesh", "path": "plate.stl", "scale": 1e200}]})");
        },
        {"scene.json", "obstacles[0].path", "plate.stl", "scale (1e+200,1e+200,1e+200)", "beyond +-1e6"});
    EXPECT_NO_THROW(loadMesh(dir.path("plate.stl"), Eigen::Vector3d::Constant(1e5), Eigen::Vector3d::Zero()));
    expectFileError(
        [&]
        {
            test::jsonScene(dir, R"({"dimension": 3, "bounds": [[0,10],[0,10],[0,10]], "obstacles": [
                {"type": "box", "center": [1,1,1], "size": [1,1,1]}, {"type": "box", "center": [3,1,1], "size": [1,1,1]},
                {"type": "box", "center": [1e155,0,0], "size": [1,1,1]}]})");
        },
        {"scene.json", "obstacles[2]", "reaches beyond +-1e6"});
}

TEST(SceneFile, RefusesDeepNestingAndNumbersOutOfRange)
{
    TempDir dir;
    std::string deep = "{\"bounds\": [[0, 10], [0, 10]], \"obstacles\": [{\"type\": ";
    deep += std::string(100000, '[') + std::string(100000, ']') + "}]}";
    expectFileError([&] { loadScene(dir.file("deep.json", deep)); }, {"deep.json", "nested deeper"});
    expectFileError(
        [&] { loadScene(dir.file("big.json", "{\"bounds\": [[0, 1e400], [0, 10]], \"obstacles\": []}")); },
        {"big.json", "malformed JSON"});
}
