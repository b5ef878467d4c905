// What one arm query costs HNTFields itself: its solve() on one MoveIt request, repeated, without OMPL's
// Benchmark around it (whose per-run threads add about a millisecond), timed by the planner's own clock, with
// how often the sampling fallback ran and the mean MPC steps (of the first 100); the program to run under
// `perf record` for where a query's time goes. Usage: ompl_hnt_arm_query_costs URDF SRDF SCENE.yaml
// REQUEST.yaml MODEL.hnt [--motion-check CHECK (exact)]
//        [--solves N (300)] [--set PARAM=VALUE]...   (prints the solve times' deciles and the path, as JSON)
#include <ompl/base/PlannerData.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/PlanningSceneFile.h"
#include "ompl_hnt/scene/SceneLoader.h"

using namespace ompl_hnt;

namespace
{
    /// The first solves, whose sampling fallbacks and MPC steps are counted.
    constexpr int kCountedSolves = 100;
    struct Options
    {
        std::string urdf, srdf, scene, request, model, check = "exact";
        int solves = 300;
        std::vector<std::pair<std::string, std::string>> settings;
    };

    Options parse(int argc, char** argv)
    {
        if (argc < 6)
            throw ArgumentError(
                "usage: ompl_hnt_arm_query_costs URDF SRDF SCENE.yaml REQUEST.yaml MODEL.hnt [--motion-check "
                "CHECK] "
                "[--solves N] [--set PARAM=VALUE]...");
        Options o;
        o.urdf = argv[1];
        o.srdf = argv[2];
        o.scene = argv[3];
        o.request = argv[4];
        o.model = argv[5];
        for (int i = 6; i + 1 < argc; i += 2)
        {
            const std::string option = argv[i], value = argv[i + 1];
            if (option == "--motion-check")
                o.check = value;
            else if (option == "--solves")
                o.solves = std::max(1, std::stoi(value));
            else if (option == "--set" && value.find('=') != std::string::npos)
                o.settings.emplace_back(value.substr(0, value.find('=')), value.substr(value.find('=') + 1));
            else
                throw ArgumentError("unknown option '" + option + "' or value '" + value + "'");
        }
        return o;
    }
}  // namespace

int main(int argc, char** argv)
{
    try
    {
        const Options o = parse(argc, argv);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        UrdfRobotOptions ro;
        ro.urdf = o.urdf;
        ro.srdf = o.srdf;
        ro.disableDefaultCollisions = true;
        const auto robot = std::make_shared<const UrdfRobot>(ro);
        const auto scene =
            loadArmScene(robot, o.scene)->withMotionCheck(MotionCheck::parse(o.check, "--motion-check"));
        const Query query = loadMotionPlanRequest(o.request, *robot);
        const auto si = makeSpaceInformation(scene);
        auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
        ompl::base::ScopedState<> start(si), goal(si);
        vectorToState(query.start, start.get());
        vectorToState(query.goal, goal.get());
        pdef->setStartAndGoalStates(start, goal);
        auto planner = std::make_shared<HNTFields>(si);
        planner->params().setParam("model_path", o.model);
        for (const auto& [name, value] : o.settings)
            if (!planner->params().setParam(name, value))
                throw ArgumentError("HNTFields has no parameter '" + name + "' taking '" + value + "'");
        planner->setProblemDefinition(pdef);
        planner->setup();
        planner->rethrowSetupError();
        std::vector<double> times;
        int exact = 0, sampled = 0;
        long steps = 0;
        for (int i = 0; i < o.solves; ++i)
        {
            planner->clear();
            pdef->clearSolutionPaths();
            const auto t0 = std::chrono::steady_clock::now();
            exact += planner->solve(ompl::base::timedPlannerTerminationCondition(10.0)) ==
                     ompl::base::PlannerStatus::EXACT_SOLUTION;
            times.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
            if (i >= kCountedSolves)
                continue;  // the planner data exports the roadmap: costly beside a solve under perf
            ompl::base::PlannerData data(si);
            planner->getPlannerData(data);
            sampled += data.properties["sampled INTEGER"] == "1";
            steps += std::stol(data.properties["mpc steps INTEGER"]);
        }
        std::sort(times.begin(), times.end());
        nlohmann::json out{
            {"solves", o.solves},
            {"exact_solutions", exact},
            {"counted_solves", std::min(o.solves, kCountedSolves)},
            {"sampling_fallbacks", sampled},
            {"mpc_steps_mean", static_cast<double>(steps) / std::min(o.solves, kCountedSolves)},
            {"motion_check", o.check}};
        for (int k = 0; k <= 10; ++k)
            out["solve_s_deciles"].push_back(times[std::min(times.size() - 1, times.size() * k / 10)]);
        if (pdef->hasSolution())
        {
            const auto* path = pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
            out["path_length"] = path->length();
            out["path_states"] = path->getStateCount();
        }
        std::printf("%s\n", out.dump(2).c_str());
    }
    catch (const Error& e)
    {
        std::fprintf(stderr, "error: %s\n", e.what());
        return 2;
    }
    return 0;
}
