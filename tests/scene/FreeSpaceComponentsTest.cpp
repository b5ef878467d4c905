#include <gtest/gtest.h>

#include <cmath>

#include "TestUtil.h"
#include "ompl_hnt/geometry/Components.h"
#include "ompl_hnt/scene/FreeSpaceComponents.h"
#include "ompl_hnt/scene/SceneLoader.h"

using namespace ompl_hnt;

TEST(FreeSpaceComponents, LabelsEachPieceOfALatticeInOrder)
{
    // 4 x 2 lattice, axis 0 fastest: a free column, a wall, two free columns joined.
    const std::vector<std::uint8_t> free{1, 0, 1, 1, 1, 0, 0, 1};
    EXPECT_EQ(labelConnectedComponents({4, 2}, free), (std::vector<int>{0, -1, 1, 1, 0, -1, -1, 1}));
    EXPECT_EQ(countConnectedComponents({4, 2}, free), 2);
    EXPECT_EQ(countConnectedComponents({2, 1}, {0, 0}), 0);
}

TEST(FreeSpaceComponents, AMapsRoomsWithoutADoorAreTwoPiecesFromItsCells)
{
    const auto scene = loadScene(std::string(OMPL_HNT_TEST_DATA) + "/split.map");
    const FreeSpaceComponents pieces(*scene);
    ASSERT_TRUE(pieces.available());
    EXPECT_EQ(pieces.count(), 2);
    EXPECT_EQ(pieces.resolution(), 0);
    const Eigen::Vector2d left(1.5, 1.5), right(scene->bounds().hi()[0] - 1.5, 1.5);
    ASSERT_TRUE(scene->isValid(left) && scene->isValid(right));
    EXPECT_GE(pieces.componentOf(left), 0);
    EXPECT_GE(pieces.componentOf(right), 0);
    EXPECT_NE(pieces.componentOf(left), pieces.componentOf(right));
}

TEST(FreeSpaceComponents, AJsonSceneIsSplitByItsWallOnAGridAndStatesByTheWallStillHaveAPiece)
{
    test::TempDir dir;
    const auto scene = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0, 10], [0, 10]],
        "obstacles": [{"type": "box", "center": [5, 5], "size": [1, 10]}]})");
    const FreeSpaceComponents pieces(*scene, 10);  // nodes at 0.5, 1.5, ...: 4.5 and 5.5 on the wall
    EXPECT_EQ(pieces.count(), 2);
    EXPECT_DOUBLE_EQ(pieces.freeFraction(), 0.8);
    // Free, but its nearest node (4.5, 3.5) touches the wall: a free neighbour gives the piece.
    const Eigen::Vector2d byTheWall(4.2, 3.2), farLeft(1, 3), right(8, 3);
    ASSERT_TRUE(scene->isValid(byTheWall));
    ASSERT_FALSE(scene->isValid(Eigen::Vector2d(4.5, 3.5)));
    EXPECT_EQ(pieces.componentOf(byTheWall), pieces.componentOf(farLeft));
    EXPECT_NE(pieces.componentOf(farLeft), pieces.componentOf(right));
    EXPECT_EQ(pieces.componentOf(Eigen::Vector2d(NAN, 5)), -1);
}
