#include <gtest/gtest.h>

#include "ompl_hnt/inference/PathShortcut.h"

using namespace ompl_hnt;

namespace
{
    using Path = std::vector<Eigen::VectorXd>;

    Eigen::VectorXd at(double x, double y)
    {
        return Eigen::Vector2d(x, y);
    }

    /** A wall x = 1 for y < 2: a motion is valid unless it crosses the wall below its top. */
    bool besideTheWall(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
    {
        if ((a[0] - 1) * (b[0] - 1) >= 0)
            return true;
        const double t = (1 - a[0]) / (b[0] - a[0]);
        return a[1] + t * (b[1] - a[1]) >= 2;
    }

    /** A detour round the top of the wall, in ten states along each side. */
    Path roundTheWall()
    {
        Path path;
        for (int k = 0; k <= 10; ++k)
            path.push_back(at(0, 0.25 * k));
        for (int k = 1; k <= 10; ++k)
            path.push_back(at(0.2 * k, 2.5 - 0.25 * k));
        return path;
    }

    double length(const Path& path)
    {
        double total = 0;
        for (std::size_t k = 1; k < path.size(); ++k)
            total += (path[k] - path[k - 1]).norm();
        return total;
    }
}  // namespace

TEST(PathShortcut, GoesStraightToTheFarthestStateInSightAndKeepsTheEnds)
{
    const Path path = roundTheWall();
    const Path shortcut = shortcutPath(path, besideTheWall, nullptr);
    EXPECT_LT(shortcut.size(), 5u);
    EXPECT_TRUE(shortcut.front().isApprox(path.front()));
    EXPECT_TRUE(shortcut.back().isApprox(path.back()));
    EXPECT_LT(length(shortcut), length(path));
    for (std::size_t k = 1; k < shortcut.size(); ++k)
        EXPECT_TRUE(besideTheWall(shortcut[k - 1], shortcut[k]));
}

TEST(PathShortcut, AWindowBoundsHowFarAheadItLooks)
{
    const Path path = roundTheWall();
    const Path far = shortcutPath(path, besideTheWall, nullptr);
    const Path near = shortcutPath(path, besideTheWall, nullptr, 3);
    EXPECT_GE(near.size(), (path.size() - 1) / 3 + 1);  // at most 3 states a motion
    EXPECT_GT(near.size(), far.size());
    EXPECT_EQ(shortcutPath(path, besideTheWall, nullptr, 1).size(), path.size());
}

TEST(PathShortcut, NeverTakesAMotionCostlierThanThePathItReplaces)
{
    // Ten times as dear inside the disc of radius 0.5 round (1, 0): the way round it stays.
    auto cost = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b)
    {
        constexpr int kParts = 256;
        double total = 0;
        for (int k = 0; k < kParts; ++k)
        {
            const Eigen::VectorXd m = a + (b - a) * ((k + 0.5) / kParts);
            total += ((m - at(1, 0)).norm() < 0.5 ? 10.0 : 1.0) * (b - a).norm() / kParts;
        }
        return total;
    };
    auto free = [](const Eigen::VectorXd&, const Eigen::VectorXd&) { return true; };
    const Path round{at(0, 0), at(0, 1), at(2, 1), at(2, 0)};
    EXPECT_EQ(shortcutPath(round, free, cost).size(), 4u);
    EXPECT_EQ(shortcutPath(round, free, nullptr).size(), 2u);  // length alone goes straight through
    const Path below{at(0, -2), at(0, -1), at(2, -1), at(2, -2)};
    EXPECT_EQ(shortcutPath(below, free, cost).size(), 2u);  // far from the disc the straight way is cheaper
}

TEST(PathShortcut, PathsOfTwoStatesOrFewerComeBackAsTheyAre)
{
    auto never = [](const Eigen::VectorXd&, const Eigen::VectorXd&) { return false; };
    EXPECT_EQ(shortcutPath({at(0, 0)}, never, nullptr).size(), 1u);
    EXPECT_EQ(shortcutPath({at(0, 0), at(1, 1)}, never, nullptr).size(), 2u);
    EXPECT_EQ(shortcutPath({at(0, 0), at(1, 1), at(2, 0)}, never, nullptr).size(), 3u);
}
