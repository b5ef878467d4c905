#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "ompl_hnt/geometry/Obstacle.h"
#include "ompl_hnt/scene/Query.h"

namespace ompl_hnt
{
    class UrdfRobot;

    /** \brief The obstacles of a MoveIt planning-scene YAML file, as MotionBenchMaker writes them:
        world.collision_objects, each with primitives (box [x y z], cylinder [height radius], sphere
        [radius]) and primitive_poses (position, orientation as x y z w), optionally under an object pose,
        in the robot's root frame. Throws FileError naming the file, line and object for malformed YAML,
        an unknown shape type, wrong dimensions or a pose missing. */
    std::vector<Obstacle> loadPlanningScene(const std::string& path);

    /** \brief A MoveIt motion-plan request YAML file (MotionBenchMaker's requestNNNN.yaml): the start from
        start_state.joint_state, the goal from goal_constraints[0].joint_constraints, both in the order of
        robot.jointNames(). Throws FileError naming a missing joint or field. */
    Query loadMotionPlanRequest(const std::string& path, const UrdfRobot& robot);
}  // namespace ompl_hnt
