#include <gtest/gtest.h>

#include "ompl_hnt/util/Statistics.h"

using namespace ompl_hnt;

TEST(Statistics, QuantilesInterpolateBetweenOrderStatistics)
{
    EXPECT_EQ(median({3, 1, 2}), 2.0);
    EXPECT_EQ(median({4, 1, 3, 2}), 2.5);
    EXPECT_EQ(median({}), 0.0);
    EXPECT_EQ(quantile({10, 0}, 0.0), 0.0);
    EXPECT_EQ(quantile({10, 0}, 1.0), 10.0);
    EXPECT_DOUBLE_EQ(quantile({0, 10, 20}, 0.9), 18.0);
}

TEST(Statistics, MeanOfNoValuesIsZero)
{
    EXPECT_DOUBLE_EQ(mean({1.0, 2.0, 6.0}), 3.0);
    EXPECT_EQ(mean({}), 0.0);
}
