#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/scene/SceneLoader.h"

#include <cmath>

using namespace ompl_hnt;

TEST(SceneLoader, RejectsUnknownSpecs)
{
    EXPECT_THROW(loadScene("scene.txt"), ArgumentError);
    EXPECT_THROW(loadScene("gen:forest?trees=3"), ArgumentError);
}

TEST(SceneLoader, ARobotRadiusGoesToMapsAndSdfOnly)
{
    const test::TempDir dir;
    const std::string map = dir.file("m.map", "type octile\nheight 2\nwidth 3\nmap\n...\n.@.\n");
    EXPECT_EQ(loadScene(map, 0.25)->robot().description(), loadMovingAIMap(map, 0.25)->robot().description());
    EXPECT_NE(loadScene(map, 0.25)->fingerprint(), loadScene(map)->fingerprint());
    EXPECT_THROW(loadScene("gen:rooms2d", 0.1), ArgumentError);
    EXPECT_THROW(loadScene(dir.file("s.json", "{}"), 0.1), ArgumentError);
    EXPECT_THROW(loadScene(map, -1.0), ArgumentError);
    EXPECT_THROW(loadScene(map, std::nan("")), ArgumentError);
}
