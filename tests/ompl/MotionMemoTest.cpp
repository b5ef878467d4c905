#include "ompl/MotionMemo.h"

#include <gtest/gtest.h>

using namespace ompl_hnt;

TEST(MotionMemo, RemembersEachVerdictOneWayUntilClearedOrPushedOut)
{
    MotionMemo memo;
    memo.clear(2);
    const Eigen::VectorXd a = Eigen::Vector2d(0, 0), b = Eigen::Vector2d(1, 0), c = Eigen::Vector2d(0, 1);
    EXPECT_FALSE(memo.find(a, b));
    memo.add(a, b, true);
    memo.add(a, c, false);
    ASSERT_TRUE(memo.find(a, b));
    EXPECT_TRUE(*memo.find(a, b));
    ASSERT_TRUE(memo.find(a, c));
    EXPECT_FALSE(*memo.find(a, c));
    EXPECT_FALSE(memo.find(b, a)) << "a validator need not judge a motion both ways alike";
    EXPECT_FALSE(memo.find(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0))) << "another dimension";
    // The oldest verdict gives way once the memo is full.
    for (std::size_t i = 0; i + 1 < MotionMemo::kCapacity; ++i)
        memo.add(a, Eigen::Vector2d(2.0 + static_cast<double>(i), 0), true);
    EXPECT_FALSE(memo.find(a, b));
    EXPECT_TRUE(memo.find(a, c));
    memo.clear(2);
    EXPECT_FALSE(memo.find(a, c));
}
