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

TEST(Scene, TheFreeBallIsTheClearanceCutByTheBounds)
{
    test::TempDir dir;
    // One blocked cell at (1..2, 1..2) of a 4 x 4 map; a point robot, so the free radius is the clearance.
    const auto scene = loadScene(dir.file("ball.map", test::mapText({"....", ".@..", "....", "...."})));
    EXPECT_NEAR(scene->freeBall(Eigen::Vector2d(3.0, 1.5)), 1.0, 1e-9);  // the cell is 1 away, the edge 1
    EXPECT_NEAR(scene->freeBall(Eigen::Vector2d(3.5, 1.5)), 0.5, 1e-9);  // the bounds are nearer
    EXPECT_LE(scene->freeBall(Eigen::Vector2d(1.5, 1.5)), 0.0);          // in collision
    EXPECT_LT(scene->freeBall(Eigen::Vector2d(-0.5, 1.5)), 0.0);         // outside the bounds
}
