#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/SpeedField.h"

using namespace ompl_hnt;

namespace
{
    std::shared_ptr<const Scene> wallScene(test::TempDir& dir)
    {
        // A wall along x = 5 over the whole height of a 20 x 10 box.
        return test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,20],[0,10]],
            "obstacles": [{"type": "box", "center": [5,5], "size": [1,10]}]})");
    }
}  // namespace

TEST(SpeedField, ClipsClearanceBetweenDminAndDmax)
{
    test::TempDir dir;
    const SpeedField field(wallScene(dir));
    EXPECT_DOUBLE_EQ(field.dMax(), 0.05 * 20);
    EXPECT_DOUBLE_EQ(field.dMin(), 0.1 * field.dMax());
    EXPECT_DOUBLE_EQ(field.speed(Eigen::Vector2d(5.5 + 0.5, 5)), 0.5);  // clearance 0.5 of d_max 1
    EXPECT_DOUBLE_EQ(field.speed(Eigen::Vector2d(5.5 + 3.0, 5)), 1.0);
    EXPECT_DOUBLE_EQ(field.speed(Eigen::Vector2d(5.5 + 0.01, 5)), 0.1);
    EXPECT_DOUBLE_EQ(field.speed(Eigen::Vector2d(5, 5)), 0.1);  // in collision: the floor
}

TEST(SpeedField, GradientMatchesFiniteDifferences)
{
    test::TempDir dir;
    const SpeedField field(wallScene(dir));
    for (const Eigen::Vector2d& q :
         {Eigen::Vector2d(6.2, 3), Eigen::Vector2d(4.1, 7), Eigen::Vector2d(6.4, 9.3)})
    {
        Eigen::VectorXd g;
        field.speed(q, &g);
        for (int a = 0; a < 2; ++a)
        {
            const double h = 1e-5;
            Eigen::Vector2d e = Eigen::Vector2d::Zero();
            e[a] = h;
            const double fd = (field.speed(q + e) - field.speed(q - e)) / (2 * h);
            EXPECT_NEAR(g[a], fd, 1e-5) << q.transpose();
        }
    }
    Eigen::VectorXd g;
    field.speed(Eigen::Vector2d(15, 5), &g);
    EXPECT_EQ(g.norm(), 0.0);  // saturated
}

TEST(SpeedField, BatchedEqualsSingleQueries)
{
    test::TempDir dir;
    const SpeedField field(wallScene(dir));
    Eigen::MatrixXd points = (Eigen::MatrixXd::Random(2, 3000).array() + 1.0) * 5.0;
    points.row(0) *= 2.0;
    Eigen::VectorXd speeds;
    Eigen::MatrixXd gradients;
    field.evaluate(points, speeds, &gradients);
    for (Eigen::Index i = 0; i < points.cols(); i += 97)
    {
        Eigen::VectorXd g;
        EXPECT_DOUBLE_EQ(speeds[i], field.speed(points.col(i), &g));
        EXPECT_EQ(gradients.col(i), g);
    }
    EXPECT_THROW(field.evaluate(Eigen::MatrixXd::Zero(3, 4), speeds), ArgumentError);
}

TEST(SpeedField, RejectsBadParameters)
{
    test::TempDir dir;
    const auto scene = wallScene(dir);
    EXPECT_THROW(SpeedField(scene, 0.0, 1.0), ArgumentError);
    EXPECT_THROW(SpeedField(scene, 2.0, 1.0), ArgumentError);
    EXPECT_THROW(SpeedField(scene, 0.1, std::nan("")), ArgumentError);
}
