#include <gtest/gtest.h>

#include "TestUtil.h"

using namespace ompl_hnt;
using ompl_hnt::test::TempDir;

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
