// An arm in joint space: load a URDF robot and a MoveIt planning scene, train a small time field on it, plan
// the MoveIt request with HNTFields in SimpleSetup, and write the path as a joint trajectory (CSV: time at
// 1 rad/s on the fastest joint, then one column per joint).
// Usage: arm_trajectory [URDF SRDF SCENE.yaml REQUEST.yaml [OUT.csv [MODEL.hnt]]]
//   (default: the planar three-link arm of data/robots; SRDF may be "-" for none; MODEL from
//   `ompl-hnt train SCENE --robot URDF --srdf SRDF`, else a small field is trained here).
// For a UR5 box problem: arm_trajectory ur5_spherized.urdf data/robots/ur5_spherized.srdf scene0001.yaml
//   request0001.yaml ur5.csv
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <fstream>
#include <iomanip>
#include <iostream>

#include "Demo.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/PlanningSceneFile.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/util/AtomicFile.h"

namespace
{
    using namespace ompl_hnt;
    using demo::argument;

    void writeTrajectory(const std::string& path, const UrdfRobot& robot,
                         const ompl::geometric::PathGeometric& p)
    {
        writeStreamAtomically(
            path,
            [&](std::ostream& out)
            {
                out << "time";
                for (const auto& joint : robot.jointNames())
                    out << ',' << joint;
                out << '\n' << std::setprecision(9);
                double t = 0;
                Eigen::VectorXd last;
                for (std::size_t i = 0; i < p.getStateCount(); ++i)
                {
                    const Eigen::VectorXd q = stateToVector(p.getState(i), robot.dimension());
                    if (i > 0)
                        t += (q - last).cwiseAbs().maxCoeff();  // 1 rad/s on the fastest joint
                    last = q;
                    out << t;
                    for (Eigen::Index k = 0; k < q.size(); ++k)
                        out << ',' << q[k];
                    out << '\n';
                }
            });
    }
}  // namespace

int main(int argc, char** argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const std::string robots = OMPL_HNT_ROBOTS_DIR;
    UrdfRobotOptions options;
    options.urdf = argument(argc, argv, 1, robots + "/planar3.urdf");
    options.srdf = argument(argc, argv, 2, "");
    options.disableDefaultCollisions = true;
    const auto robot = std::make_shared<const UrdfRobot>(options);
    const auto scene = loadArmScene(robot, argument(argc, argv, 3, robots + "/planar3_scene.yaml"));
    const Query query =
        loadMotionPlanRequest(argument(argc, argv, 4, robots + "/planar3_request.yaml"), *robot);
    const std::string csv = argument(argc, argv, 5, "arm_trajectory.csv");

    auto si = makeSpaceInformation(scene);
    ompl::geometric::SimpleSetup ss(si);
    auto planner =
        argc > 6 ? std::make_shared<HNTFields>(si) : demo::smallTrainedPlanner(si, scene, 300, 5000);
    if (argc > 6)
        planner->params().setParam("model_path", argv[6]);
    ss.setPlanner(planner);
    ompl::base::ScopedState<> start(si), goal(si);
    vectorToState(query.start, start.get());
    vectorToState(query.goal, goal.get());
    ss.setStartAndGoalStates(start, goal);

    const ompl::base::PlannerStatus status = ss.solve(10.0);
    if (status != ompl::base::PlannerStatus::EXACT_SOLUTION || !ss.getSolutionPath().check())
    {
        std::cerr << "HNTFields: " << status.asString() << "\n";
        return 1;
    }
    ompl::geometric::PathGeometric path = ss.getSolutionPath();
    path.interpolate(std::max<unsigned>(path.getStateCount(), static_cast<unsigned>(path.length() / 0.02)));
    writeTrajectory(csv, *robot, path);
    std::cout << robot->description() << ": " << status.asString() << " in "
              << ss.getLastPlanComputationTime() << " s, joint-space length " << ss.getSolutionPath().length()
              << " rad; " << path.getStateCount() << " waypoints written to " << csv << "\n";
    return 0;
}
