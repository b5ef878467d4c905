#include <gtest/gtest.h>

#include <cmath>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/render/Charts.h"

using namespace ompl_hnt;

TEST(Charts, BarChartsAndBoxPlotsArePngsAndMismatchedDataIsRefused)
{
    test::TempDir dir;
    saveBarChart(dir.path("bars.png"), "success", {"scene a", "scene b"}, {"planner 1", "planner 2"},
                 {{100, 80}, {std::nan(""), 95}}, "success [%]", 100);
    const auto bars = test::pngSize(dir.path("bars.png"));
    EXPECT_GT(bars.first, 100);
    EXPECT_GT(bars.second, 100);
    saveBoxPlot(dir.path("box.png"), "time", {"planner 1", "planner 2"}, {{0.001, 0.002, 0.01}, {0.1, 0.3}},
                "time [s]");
    EXPECT_GT(test::pngSize(dir.path("box.png")).first, 100);

    EXPECT_THROW(saveBarChart(dir.path("x.png"), "t", {"a", "b"}, {"s"}, {{1}}, "y", 1), ArgumentError);
    EXPECT_THROW(saveBoxPlot(dir.path("x.png"), "t", {"a"}, {{1}, {2}}, "y"), ArgumentError);
    EXPECT_THROW(saveBoxPlot(dir.path("x.png"), "t", {"a"}, {{-1, 0}}, "y"), ArgumentError);
    EXPECT_THROW(saveBarChart(dir.path("no/such/dir/x.png"), "t", {"a"}, {"s"}, {{1}}, "y", 1), FileError);
}
