#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ompl_hnt/render/Picture.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief An arm's path in its workcell, as a person reads it: the scene's obstacles and the robot at
        \e poses configurations evenly spaced along \e path (joint space), in two orthographic views side by
        side, front (x right, z up) and top (x right, y up), in the frame the obstacles are given in (MoveIt's
        planning frame). Poses go from dark (start) to yellow (goal); the tool link's trace is the path in
        the workspace. A sphere model is drawn as its spheres, other robots as segments from each link's
        origin to its parent's. The robot is drawn over the obstacles. A mobile manipulator
        (UrdfRobot::hasPlanarBase()) is drawn from above over the whole scene, with its base's path. Throws
       ArgumentError for an empty path or one of the wrong dimension. */
    std::unique_ptr<Picture> drawArmPath(const Scene& scene, const UrdfRobot& robot,
                                         const std::vector<Eigen::VectorXd>& path, std::size_t poses = 6,
                                         int maxPixels = 1400);
}  // namespace ompl_hnt
