#include <gtest/gtest.h>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/CollisionWorld.h"
#include "ompl_hnt/robot/Robot.h"

using namespace ompl_hnt;

TEST(PointRobot, ClearanceGradientPointsAwayFromTheNearestObstacle)
{
    const auto world =
        std::make_shared<CollisionWorld>(3, std::vector<Obstacle>{Obstacle::sphere({0, 0, 0}, 1.0)});
    const PointRobot robot(3, 0.25);
    Eigen::VectorXd g;
    const double c = robot.clearance(*world, Eigen::Vector3d(0, 3, 4), &g);
    EXPECT_NEAR(c, 5.0 - 1.0 - 0.25, 1e-9);
    EXPECT_NEAR((g - Eigen::Vector3d(0, 0.6, 0.8)).norm(), 0.0, 1e-6);
    EXPECT_THROW(PointRobot(2, -1.0), ArgumentError);
}
