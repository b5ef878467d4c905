// A mobile manipulator in a house: Spot with its arm (VAMP's sphere model) on a planar base, declared as
// MoveIt declares mobile bases (an SRDF virtual_joint of type planar: data/robots/spotarm_mobile.srdf), in
// the TurtleBot3 house (an SDF world). The demo finds a pick pose (the gripper over the dining table in one
// room) and a place pose (over a cafe table two rooms away), trains a small time field on the 10-D whole-body
// space (x, y, theta and the arm's seven joints), plans the pick-and-place with HNTFields in SimpleSetup,
// checks the path and prints both poses as a MoveIt motion-plan request.
//
// Usage: mobile_manipulator [URDF SRDF WORLD.sdf [MODEL.hnt]]
//   (default: ../shared/data's spotarm, data/robots/spotarm_mobile.srdf and the TurtleBot3 house; MODEL from
//   `ompl-hnt train WORLD.sdf --robot URDF --srdf SRDF`, else a small field is trained here.)
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <random>

#include "Demo.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/SceneLoader.h"

namespace
{
    using namespace ompl_hnt;
    using demo::argument;

    /** A table of the house: the centre of its top, its half sides, its height. */
    struct Table
    {
        std::string name;
        Eigen::Vector2d centre, half;
        double top;
    };

    /** A whole-body pose with the gripper over \e table: the base in front of one of its sides, facing it,
        and the arm drawn at random until the wrist is 0.1-0.5 m above the top, inside its edges, and the
        robot is free. Throws when 400,000 draws find none. */
    Eigen::VectorXd poseOver(const Scene& scene, const UrdfRobot& robot, const Table& table,
                             std::uint64_t seed)
    {
        std::mt19937_64 random(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const Bounds& bounds = scene.bounds();
        for (int draw = 0; draw < 400000; ++draw)
        {
            const double side = std::floor(4 * unit(random)) * M_PI / 2;  // which side it approaches from
            const Eigen::Vector2d facing(std::cos(side), std::sin(side));
            const double reach = std::abs(facing.dot(table.half)) + 0.3 + 0.7 * unit(random);
            const Eigen::Vector2d lateral =
                0.3 * (2 * unit(random) - 1) * Eigen::Vector2d(-facing.y(), facing.x());
            Eigen::VectorXd q(robot.dimension());
            q.head<2>() = table.centre - reach * facing + lateral;
            q[2] = std::remainder(side + 0.3 * (2 * unit(random) - 1), 2 * M_PI);  // into [-pi, pi]
            for (Eigen::Index k = 3; k < q.size(); ++k)
                q[k] = bounds.lo()[k] + unit(random) * (bounds.hi()[k] - bounds.lo()[k]);
            const Eigen::Vector3d wrist = robot.linkPose("arm_link_wr1", q).translation();
            const Eigen::Vector2d over = (wrist.head<2>() - table.centre).cwiseAbs();
            if (bounds.contains(q) && (over.array() < table.half.array() - 0.05).all() &&
                wrist.z() > table.top + 0.1 && wrist.z() < table.top + 0.5 && scene.isValid(q))
                return q;
        }
        throw std::runtime_error("no free pose over the " + table.name);
    }

    void printRequest(const UrdfRobot& robot, const Eigen::VectorXd& start, const Eigen::VectorXd& goal)
    {
        std::cout
            << "# pick to place, as a MoveIt motion-plan request\nstart_state:\n  joint_state:\n    name: [";
        for (std::size_t j = 0; j < robot.jointNames().size(); ++j)
            std::cout << (j ? ", " : "") << robot.jointNames()[j];
        std::cout << "]\n    position: [";
        for (Eigen::Index k = 0; k < start.size(); ++k)
            std::cout << (k ? ", " : "") << start[k];
        std::cout << "]\ngoal_constraints:\n  - joint_constraints:\n";
        for (std::size_t j = 0; j < robot.jointNames().size(); ++j)
            std::cout << "      - joint_name: " << robot.jointNames()[j]
                      << "\n        position: " << goal[static_cast<Eigen::Index>(j)] << "\n";
    }
}  // namespace

int main(int argc, char** argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string data = OMPL_HNT_SHARED_DATA;
    UrdfRobotOptions options;
    options.urdf = argument(argc, argv, 1, data + "/vamp_mbm/spotarm/spotarm_spherized.urdf");
    const std::string srdf = argument(argc, argv, 2, OMPL_HNT_ROBOTS_DIR "/spotarm_mobile.srdf");
    const std::string world = argument(argc, argv, 3, data + "/turtlebot3_house/turtlebot3_house/model.sdf");
    if (!std::filesystem::exists(options.urdf) || !std::filesystem::exists(world))
    {
        std::cerr << "mobile_manipulator: no " << options.urdf << " or " << world << "\n";
        return 77;  // ctest: skipped
    }
    options.srdf = srdf;
    options.disableDefaultCollisions = true;
    const auto robot = std::make_shared<const UrdfRobot>(options);
    const auto scene = loadArmScene(robot, world);

    // The house's dining table (top 1 m high) and a cafe table (0.755 m) two rooms away.
    const Table pick{"dining table", {-2.657, 2.424}, {0.7, 0.35}, 1.0};
    const Table place{"cafe table", {6.359, -2.278}, {0.42, 0.42}, 0.755};
    const Eigen::VectorXd start = poseOver(*scene, *robot, pick, 1),
                          goal = poseOver(*scene, *robot, place, 2);

    auto si = makeSpaceInformation(scene);
    ompl::geometric::SimpleSetup ss(si);
    auto planner =
        argc > 4 ? std::make_shared<HNTFields>(si) : demo::smallTrainedPlanner(si, scene, 600, 3000);
    if (argc > 4)
        planner->params().setParam("model_path", argv[4]);
    ss.setPlanner(planner);
    ompl::base::ScopedState<> from(si), to(si);
    vectorToState(start, from.get());
    vectorToState(goal, to.get());
    ss.setStartAndGoalStates(from, to);

    const ompl::base::PlannerStatus status = ss.solve(10.0);
    if (status != ompl::base::PlannerStatus::EXACT_SOLUTION || !ss.getSolutionPath().check())
    {
        std::cerr << "HNTFields: " << status.asString() << "\n";
        return 1;
    }
    const auto& path = ss.getSolutionPath();
    double base = 0;  // how far the base drives
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
        base += (stateToVector(path.getState(i), 2) - stateToVector(path.getState(i - 1), 2)).norm();
    printRequest(*robot, start, goal);
    std::cout << robot->description() << ": " << status.asString() << " in "
              << ss.getLastPlanComputationTime() << " s, " << path.getStateCount()
              << " waypoints, the base drives " << base << " m from the " << pick.name << " to the "
              << place.name << "\n";
    return 0;
}
