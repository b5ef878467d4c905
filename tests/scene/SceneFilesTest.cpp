#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/MeshLoader.h"
#include "ompl_hnt/scene/SceneStatistics.h"

using namespace ompl_hnt;
using ompl_hnt::test::TempDir;

namespace
{
    // Expects loading to throw FileError whose message contains every fragment.
    template <typename F>
    void expectFileError(F&& load, const std::vector<std::string>& fragments)
    {
        try
        {
            load();
            FAIL() << "no error";
        }
        catch (const FileError& e)
        {
            for (const auto& f : fragments)
                EXPECT_NE(std::string(e.what()).find(f), std::string::npos) << e.what() << " lacks " << f;
        }
    }
}  // namespace

TEST(MovingAIMap, ParsesCellsBoundsAndFreeFraction)
{
    TempDir dir;
    const auto path = dir.file("small.map", test::mapText({"T.@.", ".G@.", "S..."}));
    const auto scene = loadScene(path);
    EXPECT_EQ(scene->dimension(), 2u);
    EXPECT_EQ(scene->bounds().hi(), Eigen::Vector2d(4, 3));
    const SceneStatistics s = computeSceneStatistics(*scene);
    EXPECT_DOUBLE_EQ(s.freeFraction, 9.0 / 12.0);
    EXPECT_EQ(s.components, 1);
    // Cell (col 2, row 0) is blocked: its centre is in collision, the free cell beside it is 0.5 away.
    EXPECT_FALSE(scene->isValid(Eigen::Vector2d(2.5, 0.5)));
    EXPECT_NEAR(scene->clearance(Eigen::Vector2d(1.5, 0.5)), 0.5, 1e-9);
    EXPECT_FALSE(scene->isValid(Eigen::Vector2d(0.5, 0.5)));  // 'T' (a tree) blocks
    EXPECT_TRUE(scene->isValid(Eigen::Vector2d(0.5, 2.5)));   // 'S' is free
}

TEST(MovingAIMap, MergesBlockedCellsIntoFewBoxes)
{
    TempDir dir;
    const auto scene =
        loadScene(dir.file("walls.map", test::mapText({"@@@@@@", "@....@", "@....@", "@@@@@@"})));
    EXPECT_LE(scene->obstacleCount(), 4u);
    EXPECT_NEAR(scene->clearance(Eigen::Vector2d(3.0, 2.0)), 1.0, 1e-9);
}

TEST(MovingAIMap, CountsSeparatedRegions)
{
    TempDir dir;
    // The two halves touch only at a corner: no gap to pass.
    const auto scene = loadScene(dir.file("split.map", test::mapText({"..@@", "..@@", "@@..", "@@.."})));
    EXPECT_EQ(computeSceneStatistics(*scene).components, 2);
}

TEST(MovingAIMap, MalformedFilesNameFileAndLine)
{
    TempDir dir;
    expectFileError([&] { loadScene(dir.path("missing.map")); }, {"missing.map", "cannot open"});
    expectFileError([&] { loadScene(dir.file("a.map", "type octile\nheight x\nwidth 2\nmap\n..\n")); },
                    {"a.map:2", "height"});
    expectFileError([&] { loadScene(dir.file("b.map", "type octile\nheight 2\nwidth 3\nmap\n...\n..\n")); },
                    {"b.map:6", "2 cells, width is 3"});
    expectFileError([&] { loadScene(dir.file("c.map", "type octile\nheight 3\nwidth 2\nmap\n..\n..\n")); },
                    {"c.map:7", "unexpected end"});
    expectFileError([&] { loadScene(dir.file("d.map", "type octile\nheight 1\nwidth 2\nmap\n..\n..\n")); },
                    {"d.map:6", "more map rows"});
    expectFileError([&] { loadScene(dir.file("e.map", "hello\n")); }, {"e.map:1", "type octile"});
    expectFileError([&] { loadScene(dir.file("f.map", "")); }, {"f.map:1"});
}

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
    dir.file("plate.stl", R"(solid plate
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 0 0
  vertex 1 1 0
 endloop
endfacet
facet normal 0 0 1
 outer loop
  vertex 0 0 0
  vertex 1 1 0
  vertex 0 1 0
 endloop
endfacet
endsolid plate
)");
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

TEST(SceneLoader, RejectsUnknownSpecs)
{
    EXPECT_THROW(loadScene("scene.txt"), ArgumentError);
    EXPECT_THROW(loadScene("gen:forest?trees=3"), ArgumentError);
}

TEST(Scene, FingerprintTellsObstaclesBoundsAndRobotsApartButNotNames)
{
    TempDir dir;
    const auto a = loadScene(dir.file("a.map", test::mapText({"....", ".@..", "....", "...."})));
    const auto sameCells =
        loadScene(dir.file("renamed.map", test::mapText({"....", ".@..", "....", "...."})));
    const auto otherCell = loadScene(dir.file("b.map", test::mapText({"....", "..@.", "....", "...."})));
    const auto wider = loadScene(dir.file("c.map", test::mapText({".....", ".@...", ".....", "....."})));
    EXPECT_EQ(a->fingerprint(), sameCells->fingerprint());
    EXPECT_NE(a->fingerprint(), otherCell->fingerprint());
    EXPECT_NE(a->fingerprint(), wider->fingerprint());
    const Scene bigger("a", a->bounds(), std::shared_ptr<const CollisionWorld>(a, &a->world()),
                       std::make_shared<PointRobot>(2, 0.25));
    EXPECT_NE(a->fingerprint(), bigger.fingerprint());
    EXPECT_EQ(loadScene("gen:rooms2d?rows=2&cols=2&seed=3")->fingerprint(),
              loadScene("gen:rooms2d?rows=2&cols=2&seed=3")->fingerprint());
}

TEST(MovingAIMap, RefusesForeignTypesCellsAndHeadersThatClaimMoreThanTheFileHolds)
{
    TempDir dir;
    expectFileError([&] { loadScene(dir.file("foo.map", "type foo\nheight 1\nwidth 2\nmap\n..\n")); },
                    {"foo.map:1", "type octile"});
    expectFileError([&] { loadScene(dir.file("tab.map", "type octile\nheight 1\nwidth 3\nmap\n.\t.\n")); },
                    {"tab.map:5", "column 2", "not a map cell"});
    expectFileError(
        [&]
        { loadScene(dir.file("nul.map", std::string("type octile\nheight 1\nwidth 2\nmap\n.\0\n", 36))); },
        {"nul.map:5", "not a map cell"});
    // 100,000 x 100,000 cells claimed, one row given: an error at the end of the file, no 10 GB allocation.
    expectFileError(
        [&] { loadScene(dir.file("huge.map", "type octile\nheight 100000\nwidth 100000\nmap\n..\n")); },
        {"huge.map", "map row has 2 cells"});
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
