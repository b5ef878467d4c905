#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/scene/SceneStatistics.h"

using namespace ompl_hnt;
using ompl_hnt::test::expectFileError;
using ompl_hnt::test::TempDir;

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
