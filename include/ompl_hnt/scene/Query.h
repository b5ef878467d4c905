#pragma once

#include <Eigen/Core>

namespace ompl_hnt
{
    /** \brief A planning query: start and goal configurations (world coordinates for a point robot, joint
        positions in UrdfRobot::jointNames() order for an arm). */
    struct Query
    {
        Eigen::VectorXd start, goal;
    };
}  // namespace ompl_hnt
