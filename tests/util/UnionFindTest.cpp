#include <gtest/gtest.h>

#include "ompl_hnt/util/UnionFind.h"

using namespace ompl_hnt;

TEST(UnionFind, JoinsAreTransitiveAndLeaveOtherSetsApart)
{
    UnionFind sets(6);
    sets.join(0, 1);
    sets.join(2, 1);
    sets.join(4, 5);
    EXPECT_EQ(sets.find(0), sets.find(2));
    EXPECT_EQ(sets.find(4), sets.find(5));
    EXPECT_NE(sets.find(0), sets.find(4));
    EXPECT_NE(sets.find(3), sets.find(0));
    EXPECT_EQ(sets.find(3), 3u);
}
