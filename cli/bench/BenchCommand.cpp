#include <algorithm>
#include <iostream>
#include <iterator>

#include "BenchOptions.h"
#include "BenchQueries.h"
#include "BenchReport.h"
#include "BenchRun.h"
#include "Commands.h"
#include "JsonOutput.h"
#include "NumberChecks.h"
#include "OutputFiles.h"
#include "UntrainedModel.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/SceneSpace.h"

namespace ompl_hnt::cli
{
    namespace
    {
        void runBench(BenchOptions o)
        {
            for (const std::string& entry : o.sources.extraModels)
                if (const std::size_t eq = entry.find('=');
                    eq == 0 || eq == std::string::npos || eq + 1 == entry.size())
                    throw ArgumentError("--extra-model '" + entry + "': expected LABEL=PATH");
            const auto scene = loadCliScene(o.scene, o.robot, o.motionCheck);
            std::vector<std::string> names;  // --planners "A,,B" leaves an empty item: none is a planner
            std::copy_if(o.planners.begin(), o.planners.end(), std::back_inserter(names),
                         [](const std::string& n) { return !n.empty(); });
            if (names.empty())
                throw ArgumentError("--planners is empty");
            std::unique_ptr<UntrainedModel> untrained;
            if (namesUntrained(names) && !o.sources.model.empty())
            {
                untrained = std::make_unique<UntrainedModel>(scene, o.sources.model);
                o.sources.untrainedModel = untrained->path();
            }
            if (!o.pathsPng.empty() && scene->dimension() > 3)
                throw ArgumentError("--paths-png draws 2D and 3D scenes only, not a " +
                                    std::to_string(scene->dimension()) + "-joint arm");
            for (const std::string& name : o.batched)
                if (name != "none" && std::find(names.begin(), names.end(), name) == names.end())
                    throw ArgumentError("--batched '" + name + "' is not one of --planners");
            const ob::SpaceInformationPtr si = makeSpaceInformation(scene);
            std::vector<ob::PlannerPtr> planners;
            for (const auto& name : names)
                planners.push_back(makePlanner(name, si, scene, o.sources));
            const QuerySet set = benchQueries(o, scene);
            const auto& queries = set.queries;
            const PathRecheck recheck(scene, o.scene, o.robot);
            const BenchRuns runs = runPlanners(o, scene, si, names, planners, queries, recheck);

            const auto fmmAt = std::find(names.begin(), names.end(), "FMM");
            const std::vector<RunOutcome>* fmm =
                fmmAt == names.end() ? nullptr : &runs.outcomes[fmmAt - names.begin()];
            const std::vector<std::size_t> hard = hardQueries(queries, fmm);
            if (!o.pathsPng.empty())
            {
                const std::size_t q = hard.empty() ? 0 : hard.front();
                std::vector<Path> ofQuery;
                for (const auto& perPlanner : runs.paths)
                    ofQuery.push_back(perPlanner[q]);
                drawQueryPaths(o.pathsPng, scene, names, ofQuery, queries[q], q);
            }
            nlohmann::json results;
            for (std::size_t p = 0; p < planners.size(); ++p)
            {
                nlohmann::json j = summariseRuns(runs.outcomes[p], fmm);
                j["hard"] = fmm ? summariseRuns(runs.outcomes[p], hard, fmm) : nlohmann::json();
                const auto hnt = std::dynamic_pointer_cast<HNTFields>(planners[p]);
                if (hnt && (o.batched.empty() || std::count(o.batched.begin(), o.batched.end(), names[p])))
                    addBatchedRun(j, *hnt, queries, o.timeLimit);
                results[names[p]] = j;
            }
            const nlohmann::json out{
                {"scene", scene->name()},
                {"model", o.sources.model},
                {"queries", queries.size()},
                {"hard_queries", hard.size()},
                {"redrawn_across_components", set.redrawnAcrossComponents},
                {"roadmap_split_queries", set.roadmapSplit},
                {"min_detour", o.minDetour},
                {"redrawn_direct_queries", set.tooDirect},
                {"requests", set.requests},
                {"valid_requests", set.validRequests},
                {"invalid_requests", set.invalidRequests},
                {"time_limit_s", o.timeLimit},
                {"objective", o.sources.objective},
                {"motion_check", scene->motionCheck().name()},
                {"recheck", {{"collision", recheck.checker()}, {"motion_check", recheck.motionCheck()}}},
                {"seed", o.seed},
                {"log", o.log},
                {"planners", results}};
            if (o.json)
                std::cout << jsonText(out) << "\n";
            else
                printTable(out, names);
        }
    }  // namespace

    void addBenchCommand(CLI::App& app)
    {
        auto o = std::make_shared<BenchOptions>();
        CLI::App* cmd = app.add_subcommand(
            "bench",
            "Benchmark HNTFields against OMPL planners and FMM on random queries (ompl::tools::Benchmark)");
        addSceneArgument(*cmd, o->scene);
        addRobotOptions(*cmd, o->robot);
        addMotionCheckOption(*cmd, o->motionCheck, "every planner's motions");
        cmd->add_option("--model", o->sources.model, "Model file (.hnt) trained on this scene")->required();
        cmd->add_option("--roadmap", o->sources.roadmap, "Its roadmap (default: the model's path + r)");
        cmd->add_option(
            "--extra-model", o->sources.extraModels,
            "LABEL=PATH: another model, for planners named e.g. HNTFields-mpc@LABEL (repeatable). The label "
            "'untrained' needs none: HNTFields@untrained and the like plan on --model's roadmap with a field "
            "of "
            "its architecture trained for 100 steps (made for the run), the control for what training adds");
        cmd->add_option(
               "--queries", o->queries,
               "Random start-goal queries; with --request, random ones after the requests up to this "
               "many in all")
            ->capture_default_str()
            ->check(CLI::Range(1, 100000));
        cmd->add_option("--min-detour", o->minDetour,
                        "Random queries only whose way round is at least this many times their straight line "
                        "(the roadmap's route, shortcut by free segments; e.g. 1.5: queries across rooms); "
                        "1: any")
            ->capture_default_str()
            ->check(CLI::Range(1.0, 100.0));
        auto* request = cmd->add_option("--request", o->requests,
                                        "MoveIt motion-plan request YAML as a query instead of random ones "
                                        "(repeatable; with --robot)")
                            ->needs(cmd->get_option("--robot"));
        cmd->add_flag(
               "--skip-invalid-requests", o->skipInvalidRequests,
               "Leave out a --request whose start or goal is not free in SCENE (JSON invalid_requests) "
               "instead of refusing it")
            ->needs(request);
        cmd->add_option("--planners", o->planners, std::string("Comma-separated: ") + kPlannerNames)
            ->delimiter(',')
            ->capture_default_str();
        cmd->add_option("--time-limit", o->timeLimit, "Seconds per query and planner")
            ->capture_default_str()
            ->check(seconds());
        cmd->add_option("--seed", o->seed, "Seed of the queries")->capture_default_str();
        cmd->add_option("--objective", o->sources.objective,
                        "What the optimising planners minimise and cost_* reports: length, or time (the "
                        "travel time under the speed field, the field's own cost; -learned planners need it; "
                        "paths are then not simplified, as OMPL's shortcutting shortens length, not time)")
            ->capture_default_str()
            ->check(CLI::IsMember({"length", "time"}));
        cmd->add_option("--heuristic-scale", o->heuristicScale,
                        "Factor on the field in the -learned planners' heuristic, max(|a - b|, F T(a, b))")
            ->capture_default_str()
            ->check(positive());
        cmd->add_option("--log", o->log, "Write OMPL's benchmark log (for ompl_benchmark_statistics)");
        cmd->add_option(
            "--paths-png", o->pathsPng,
            "Draw every planner's path for the first hard query (else query 0) over the speed field");
        cmd->add_option(
               "--batched", o->batched,
               "HNTFields planners that also plan every query in one planBatch call "
               "(batched_time_per_query_s; comma-separated; default: every HNTFields planner; none: no "
               "batched runs)")
            ->delimiter(',');
        cmd->add_option("--set", o->sources.settings,
                        "HNTFields parameter, PARAM=VALUE (repeatable), e.g. samples=32");
        cmd->add_flag(
            "--json", o->json,
            "Print JSON (planners.NAME.success_rate, time_median_s (OMPL's Benchmark time, its per-run "
            "threads included), own_time_median_s (HNTFields' own solve()), time_mean_s, time_sd_s, "
            "length_mean, length_ratio_fmm_mean, cost_mean, cost_ratio_fmm_mean, "
            "first_solution_median_s, collisions (successful paths that a finer FCL check finds "
            "in collision), hard, batched_time_per_query_s, sampled_by_fallback (HNTFields paths its "
            "RRT-Connect fallback found); queries, requests, invalid_requests, "
            "redrawn_across_components (random pairs whose ends no path joins), roadmap_split_queries "
            "(random queries the roadmap does not join in one component), min_detour, "
            "redrawn_direct_queries, "
            "motion_check, recheck)");
        cmd->callback(
            [o, cmd]
            {
                refuseOutputsThatAreInputs(*cmd);
                o->topUp = cmd->get_option("--queries")->count() > 0;
                runBench(*o);
            });
    }
}  // namespace ompl_hnt::cli
