#include <gtest/gtest.h>

#include "inference/PathRelaxation.h"

using namespace ompl_hnt;

namespace
{
    /** Travel time where the speed drops near the line y = 0 (the path along it is slow). */
    double slowNearTheAxis(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
    {
        constexpr int kParts = 32;
        double total = 0;
        for (int k = 0; k < kParts; ++k)
        {
            const Eigen::VectorXd m = a + (b - a) * ((k + 0.5) / kParts);
            total += (b - a).norm() / kParts / (0.2 + std::min(1.0, std::abs(m[1])));
        }
        return total;
    }

    double cost(const std::vector<Eigen::VectorXd>& path)
    {
        double total = 0;
        for (std::size_t k = 1; k < path.size(); ++k)
            total += slowNearTheAxis(path[k - 1], path[k]);
        return total;
    }
}  // namespace

TEST(PathRelaxation, MovesStatesWhereTheCostDropsAndKeepsTheEnds)
{
    const std::vector<Eigen::VectorXd> path{Eigen::Vector2d(0, 0.05), Eigen::Vector2d(4, 0.05)};
    auto free = [](const Eigen::VectorXd&, const Eigen::VectorXd&) { return true; };
    RelaxationOptions options;
    options.spacing = 0.25;
    options.step = 0.1;
    const auto relaxed = relaxPath(path, free, slowNearTheAxis, options, [] { return false; });
    EXPECT_GT(relaxed.size(), 2u);
    EXPECT_TRUE(relaxed.front().isApprox(path.front()));
    EXPECT_TRUE(relaxed.back().isApprox(path.back()));
    EXPECT_LT(cost(relaxed), 0.8 * cost(path));
}

TEST(PathRelaxation, NeverTakesAnInvalidMotion)
{
    const std::vector<Eigen::VectorXd> path{Eigen::Vector2d(0, 0.05), Eigen::Vector2d(4, 0.05)};
    // Nothing may rise above y = 0.2: the band is all it has.
    auto low = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return a[1] <= 0.2 && b[1] <= 0.2; };
    RelaxationOptions options;
    options.spacing = 0.25;
    options.step = 0.1;
    const auto relaxed = relaxPath(path, low, slowNearTheAxis, options, [] { return false; });
    for (std::size_t k = 1; k < relaxed.size(); ++k)
        EXPECT_TRUE(low(relaxed[k - 1], relaxed[k]));
    EXPECT_LE(cost(relaxed), cost(path) * (1 + 1e-9));
}
