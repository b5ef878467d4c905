#include <gtest/gtest.h>

#include <random>
#include <set>

#include "ompl_hnt/roadmap/SphereIndex.h"

using namespace ompl_hnt;

namespace
{
    /** Random balls and points in \e d dimensions: the index answers as checking every ball does. */
    void expectSameAsEveryBall(std::size_t d, int cells)
    {
        const Bounds bounds(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(d)),
                            Eigen::VectorXd::Constant(static_cast<Eigen::Index>(d), 10.0));
        SphereIndex index(bounds, cells);
        std::mt19937_64 rng(static_cast<std::uint64_t>(d));
        std::uniform_real_distribution<double> coordinate(0.0, 10.0), radius(0.05, 2.5);
        auto point = [&]
        {
            Eigen::VectorXd q(static_cast<Eigen::Index>(d));
            for (Eigen::Index i = 0; i < q.size(); ++i)
                q[i] = coordinate(rng);
            return q;
        };
        std::vector<Eigen::VectorXd> centers;
        std::vector<double> radii;
        for (std::uint32_t id = 0; id < 200; ++id)
        {
            centers.push_back(point());
            radii.push_back(radius(rng));
            index.insert(id, centers.back(), radii.back());
        }
        for (int k = 0; k < 2000; ++k)
        {
            const Eigen::VectorXd q = point();
            std::set<std::uint32_t> expected, found;
            for (std::uint32_t id = 0; id < centers.size(); ++id)
                if ((q - centers[id]).squaredNorm() < radii[id] * radii[id])
                    expected.insert(id);
            index.forEachContaining(q, [&](std::uint32_t id) { found.insert(id); });
            ASSERT_EQ(found, expected) << d << "-D, query " << k;
            EXPECT_EQ(index.contains(q), !expected.empty());
            EXPECT_EQ(index.countContaining(q), static_cast<int>(expected.size()));
        }
    }
}  // namespace

TEST(SphereIndex, FindsExactlyTheBallsThatHoldAPointIn2D3DAnd6D)
{
    expectSameAsEveryBall(2, 64);
    expectSameAsEveryBall(3, 16);
    expectSameAsEveryBall(6, 8);  // the grid covers the first three axes; the rest is checked per ball
}

TEST(SphereIndex, APointOutsideTheBoundsIsInNoBall)
{
    SphereIndex index(Bounds(Eigen::Vector2d(0, 0), Eigen::Vector2d(10, 10)), 32);
    index.insert(0, Eigen::Vector2d(0.5, 0.5), 3.0);
    EXPECT_TRUE(index.contains(Eigen::Vector2d(0.2, 0.2)));
    EXPECT_FALSE(index.contains(Eigen::Vector2d(-0.2, 0.2)));
    EXPECT_FALSE(index.contains(Eigen::Vector2d(0.2, 11.0)));
}
