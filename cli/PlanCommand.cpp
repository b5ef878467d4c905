#include <ompl/geometric/SimpleSetup.h>

#include <cstdio>
#include <iostream>

#include "Commands.h"
#include "CommonOptions.h"
#include "HNTFieldsFromOptions.h"
#include "JsonOutput.h"
#include "Measures.h"
#include "OutputFiles.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/render/ArmPictures.h"
#include "ompl_hnt/render/FieldPictures.h"
#include "ompl_hnt/scene/SceneLoader.h"

namespace ompl_hnt::cli
{
    namespace
    {
        namespace ob = ompl::base;

        struct PlanOptions
        {
            std::string scene, model, roadmap, start, goal, request, png, armPng, inference = "guided";
            RobotArguments robot;
            std::string motionCheck = "exact";
            double timeLimit = 10.0;
            std::vector<std::string> settings;
            bool json = false;
        };

        /** The path over the speed field and the roadmap (2D and 3D scenes). */
        void drawPlanOverField(const std::string& png, const std::shared_ptr<const Scene>& scene,
                               const HNTFields& planner, const std::vector<Eigen::VectorXd>& path,
                               const Eigen::VectorXd& goal, const std::string& outcome)
        {
            if (scene->dimension() > 3)
                throw ArgumentError("--png draws 2D and 3D scenes only, not a " +
                                    std::to_string(scene->dimension()) +
                                    "-joint arm (--arm-png draws the arm)");
            const auto& model = planner.timeField()->model();
            auto picture = drawSpeedField(SpeedField(scene, model.dMin, model.dMax),
                                          scene->dimension() == 3 ? goal[2] : 0.0);
            if (planner.roadmap())
            {
                drawRoadmap(*picture, *planner.roadmap());
                picture->legend("roadmap spheres", {0.8, 0.8, 0.8}, 1);
            }
            drawPath(*picture, path, {1.0, 0.35, 0.1}, true);
            picture->legend("HNTFields path", {1.0, 0.35, 0.1}, 0);
            picture->title("HNTFields (" + outcome + ") on " + scene->name());
            picture->save(png);
        }

        void runPlan(const PlanOptions& o)
        {
            const auto scene = loadCliScene(o.scene, o.robot, o.motionCheck);
            if (o.request.empty() && (o.start.empty() || o.goal.empty()))
                throw ArgumentError("give --start and --goal, or --request");
            const Query query = o.request.empty()
                                    ? Query{parsePoint(o.start, "--start"), parsePoint(o.goal, "--goal")}
                                    : loadRequest(*scene, o.request);
            const Eigen::VectorXd &start = query.start, &goal = query.goal;
            scene->checkFreeState(start, "start");
            scene->checkFreeState(goal, "goal");
            const ob::SpaceInformationPtr si = makeSpaceInformation(scene);
            const auto planner = makeHNTFields(si, o.model, o.roadmap, o.inference, o.settings);

            ompl::geometric::SimpleSetup ss(si);
            ob::ScopedState<> s(si), g(si);
            vectorToState(start, s.get());
            vectorToState(goal, g.get());
            ss.setStartAndGoalStates(s, g);
            ss.setPlanner(planner);
            const ob::PlannerStatus status = ss.solve(o.timeLimit);
            std::vector<Eigen::VectorXd> path;
            if (ss.haveSolutionPath())
                for (std::size_t i = 0; i < ss.getSolutionPath().getStateCount(); ++i)
                    path.push_back(stateToVector(ss.getSolutionPath().getState(i), scene->dimension()));
            const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
            if (!o.png.empty())
                drawPlanOverField(o.png, scene, *planner, path, goal,
                                  o.inference + ": " + statusText(*planner, status));
            if (!o.armPng.empty())
            {
                const auto* arm = dynamic_cast<const UrdfRobot*>(&scene->robot());
                if (!arm)
                    throw ArgumentError("--arm-png draws an arm (--robot), not a point robot");
                drawArmPath(*scene, *arm, path.empty() ? std::vector<Eigen::VectorXd>{start} : path)
                    ->save(o.armPng);
            }
            ob::PlannerData data(si);
            planner->getPlannerData(data);
            nlohmann::json out{{"solved", bool(status)},
                               {"exact", exact},
                               {"status", statusText(*planner, status)},
                               {"time_s", ss.getLastPlanComputationTime()},
                               {"length", pathLength(path)},
                               {"inference", o.inference},
                               {"motion_check", scene->motionCheck().name()},
                               {"mpc_steps", std::stoul(data.properties["mpc steps INTEGER"])},
                               {"fallbacks", std::stoul(data.properties["fallbacks INTEGER"])},
                               {"rescues", std::stoul(data.properties["rescues INTEGER"])},
                               {"path", nlohmann::json::array()}};
            for (const auto& q : path)
                out["path"].push_back(toJson(q));
            if (o.json)
            {
                std::cout << jsonText(out) << "\n";
                return;
            }
            std::printf("%s in %.4f s: %zu states, length %.3f (%s MPC steps, %s fallbacks, %s rescues)\n",
                        statusText(*planner, status).c_str(), ss.getLastPlanComputationTime(), path.size(),
                        pathLength(path), data.properties["mpc steps INTEGER"].c_str(),
                        data.properties["fallbacks INTEGER"].c_str(),
                        data.properties["rescues INTEGER"].c_str());
            for (const std::string& picture : {o.png, o.armPng})
                if (!picture.empty())
                    std::printf("picture: %s\n", picture.c_str());
        }
    }  // namespace

    void addPlanCommand(CLI::App& app)
    {
        auto o = std::make_shared<PlanOptions>();
        CLI::App* cmd = app.add_subcommand("plan", "Plan one query with the HNTFields planner");
        addSceneArgument(*cmd, o->scene);
        addRobotOptions(*cmd, o->robot);
        addMotionCheckOption(*cmd, o->motionCheck, "the planner's motions");
        cmd->add_option("--model", o->model, "Model file (.hnt) trained on this scene")->required();
        cmd->add_option("--roadmap", o->roadmap,
                        "Its roadmap (default: the model's path + r, as train writes)");
        auto* start = cmd->add_option("--start", o->start, "Start, x,y[,z] (joint positions with --robot)");
        auto* goal = cmd->add_option("--goal", o->goal, "Goal, x,y[,z] (joint positions with --robot)");
        cmd->add_option(
               "--request", o->request,
               "MoveIt motion-plan request YAML (MotionBenchMaker requestNNNN.yaml) giving start and goal")
            ->excludes(start)
            ->excludes(goal)
            ->needs(cmd->get_option("--robot"));
        cmd->add_option(
               "--inference", o->inference,
               "guided (roadmap + MPC), field (MPC on T, the roadmap where it stalls), mpc or gradient")
            ->capture_default_str();
        cmd->add_option("--time-limit", o->timeLimit, "Seconds")->capture_default_str()->check(seconds());
        cmd->add_option("--png", o->png, "Draw the path over the speed field and roadmap (2D and 3D scenes)");
        cmd->add_option("--arm-png", o->armPng,
                        "With --robot: draw the robot at poses along the path among the obstacles (front and "
                        "top views)")
            ->needs(cmd->get_option("--robot"));
        cmd->add_option("--set", o->settings,
                        "HNTFields parameter, PARAM=VALUE (repeatable), e.g. samples=32");
        cmd->add_flag("--json", o->json, "Print JSON (keys: solved, exact, time_s, length, path, ...)");
        cmd->callback(
            [o, cmd]
            {
                refuseOutputsThatAreInputs(*cmd);
                runPlan(*o);
            });
    }
}  // namespace ompl_hnt::cli
