#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <algorithm>
#include <cstdio>
#include <iostream>

#include "Cli.h"
#include "FirstSolutionClock.h"
#include "PathRecheck.h"
#include "PlannerFactory.h"
#include "QueryDetour.h"
#include "RunSummary.h"
#include "UntrainedModel.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/TravelTimeObjective.h"
#include "ompl_hnt/render/Charts.h"
#include "ompl_hnt/render/FieldPictures.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/util/AtomicFile.h"
#include "ompl_hnt/util/Progress.h"

namespace ompl_hnt::cli
{
    namespace
    {
        namespace ob = ompl::base;
        namespace og = ompl::geometric;

        struct BenchOptions
        {
            std::string scene, log, pathsPng;
            RobotArguments robot;
            std::string motionCheck = "exact";
            PlannerSources sources;
            std::vector<std::string> requests;  // motion-plan request files, before any random queries
            bool topUp = false;                 // --queries given beside --request: random ones up to it
            bool skipInvalidRequests = false;
            std::vector<std::string> batched;  // HNTFields planners also run in one planBatch (empty: all)
            std::string planners =
                "HNTFields,HNTFields-field,HNTFields-mpc,HNTFields-gradient,RRTConnect,LazyPRM,FMM";
            int queries = 100;
            double minDetour = 1.0;  // random queries' least detour (queryDetour()); 1: any
            double timeLimit = 10.0;
            std::uint64_t seed = 1;
            double heuristicScale = TravelTimeObjective::kDefaultFieldScale;
            bool json = false;
        };

        std::vector<std::string> splitList(const std::string& text)
        {
            std::vector<std::string> items;
            std::size_t begin = 0;
            while (begin <= text.size())
            {
                const std::size_t end = std::min(text.find(',', begin), text.size());
                if (end > begin)
                    items.push_back(text.substr(begin, end - begin));
                begin = end + 1;
            }
            return items;
        }

        using Path = std::vector<Eigen::VectorXd>;

        Path solutionPath(const ob::PlannerPtr& planner, std::size_t dimension)
        {
            Path path;
            const auto solution = planner->getProblemDefinition()->getSolutionPath();
            if (const auto* geometric = dynamic_cast<const og::PathGeometric*>(solution.get()))
                for (std::size_t i = 0; i < geometric->getStateCount(); ++i)
                    path.push_back(stateToVector(geometric->getState(i), dimension));
            return path;
        }

        // The paper's Figure 3: every planner's path for one query over the speed field, with a legend.
        void drawQueryPaths(const std::string& png, const std::shared_ptr<const Scene>& scene,
                            const std::vector<std::string>& names, const std::vector<Path>& paths,
                            const FieldInference::Query& query, std::size_t index)
        {
            auto picture = drawSpeedField(SpeedField(scene), scene->dimension() == 3 ? query.goal[2] : 0.0);
            for (std::size_t p = 0; p < names.size(); ++p)
            {
                drawPath(*picture, paths[p], categoricalColour(p), p == 0);
                picture->legend(names[p] + (paths[p].empty() ? ": no path" : ""), categoricalColour(p),
                                static_cast<int>(p));
            }
            picture->title(scene->name() + ": every planner's path for query " + std::to_string(index));
            picture->save(png);
        }

        /** Path length (what OMPL's optimising planners minimise by default) or travel time under the speed
            field, whose heuristics take the field for the -learned planners: what cost_* measures. */
        ob::OptimizationObjectivePtr makeObjective(const BenchOptions& o, const ob::SpaceInformationPtr& si,
                                                   const std::shared_ptr<const Scene>& scene)
        {
            if (o.sources.objective == "length")
                return std::make_shared<ob::PathLengthOptimizationObjective>(si);
            return std::make_shared<TravelTimeObjective>(si, std::make_shared<const SpeedField>(scene),
                                                         TimeField::load(o.sources.model), o.heuristicScale);
        }

        ModelLoadOptions roadmapOf(const BenchOptions& o)
        {
            ModelLoadOptions load;
            load.roadmapPath = o.sources.roadmap;
            return load;
        }

        /** Which queries a run plans: the --request files first (those valid in the scene, with
            --skip-invalid-requests), then random ones up to --queries. */
        struct QuerySet
        {
            std::vector<FieldInference::Query> queries;
            std::size_t requests = 0;         ///< from request files
            std::size_t validRequests = 0;    ///< request files whose start and goal are free here
            std::size_t invalidRequests = 0;  ///< request files left out: start or goal not free here
            std::size_t dropped = 0;          ///< random pairs drawn again: their ends lay in two components
            std::size_t tooDirect = 0;        ///< random pairs drawn again: a detour below --min-detour
        };

        /** \e count random queries whose ends lie in one component of free space (as the model's roadmap
            sees it: both join nodes of one component) and whose detour is at least \e minDetour; pairs across
            components, which no planner can solve, are drawn again and counted in set.dropped, pairs too
            direct in set.tooDirect. */
        void addRandomQueries(const Scene& scene, FreeStateSampler& sampler, const SphereRoadmap& roadmap,
                              std::size_t count, double minDetour, QuerySet& set)
        {
            auto component = [&](const Eigen::VectorXd& q)
            {
                const auto node = roadmap.join(q);
                return node ? roadmap.components()[*node] : -1;
            };
            for (std::size_t added = 0; added < count;)
            {
                FieldInference::Query q{sampler.sample(), sampler.sample()};
                const int c = component(q.start);
                if (c < 0 || c != component(q.goal))
                {
                    if (++set.dropped > 100 * count)
                        throw ArgumentError("bench: in " + std::to_string(set.dropped) +
                                            " random start-goal pairs the roadmap joined few ends in one "
                                            "component; is the model's roadmap for this scene?");
                }
                else if (minDetour > 1 && queryDetour(scene, roadmap, q) < minDetour)
                {
                    if (++set.tooDirect > 1000 * count)
                        throw ArgumentError(
                            "bench: " + std::to_string(set.tooDirect) +
                            " random start-goal pairs, too few with a detour of --min-detour " +
                            std::to_string(minDetour) + "; lower it");
                }
                else
                {
                    set.queries.push_back(std::move(q));
                    ++added;
                }
            }
        }

        /** The request files' queries; an invalid one is an error naming it, or, with
            --skip-invalid-requests, left out and counted. */
        void addRequests(const BenchOptions& o, const Scene& scene, QuerySet& set)
        {
            for (const auto& path : o.requests)
            {
                FieldInference::Query q = loadRequest(scene, path);
                try
                {
                    scene.checkFreeState(q.start, path + ": start");
                    scene.checkFreeState(q.goal, path + ": goal");
                }
                catch (const ArgumentError&)
                {
                    if (!o.skipInvalidRequests)
                        throw;
                    ++set.invalidRequests;
                    continue;
                }
                set.queries.push_back(std::move(q));
            }
            set.requests = set.validRequests = set.queries.size();
        }

        /** The queries: the --request files (with --queries the first of them), topped up (or, without
            them, made up) with random ones inside one roadmap component to --queries. */
        QuerySet benchQueries(const BenchOptions& o, const std::shared_ptr<const Scene>& scene)
        {
            QuerySet set;
            addRequests(o, *scene, set);
            const std::size_t wanted =
                o.requests.empty() || o.topUp ? static_cast<std::size_t>(o.queries) : set.queries.size();
            if (set.queries.size() > wanted)
            {
                set.queries.resize(wanted);
                set.requests = wanted;
            }
            if (set.queries.size() < wanted)
            {
                FreeStateSampler sampler(scene, o.seed, SpeedField(scene).dMin());
                addRandomQueries(*scene, sampler, *loadModel(scene, o.sources.model, roadmapOf(o)).roadmap,
                                 wanted - set.queries.size(), o.minDetour, set);
            }
            if (set.queries.empty())
                throw ArgumentError("bench: none of the " + std::to_string(o.requests.size()) +
                                    " --request files has a free start and goal in this scene");
            return set;
        }

        /** \e x as a run property, every digit kept (std::to_string keeps six decimals). */
        std::string realText(double x)
        {
            char text[32];
            std::snprintf(text, sizeof text, "%.17g", x);
            return text;
        }

        /** What Benchmark ran: outcomes[planner][query] from its recorded experiment data, and the paths
            kept (the successes', every path with --paths-png). */
        struct BenchRuns
        {
            std::vector<std::vector<RunOutcome>> outcomes;
            std::vector<std::vector<Path>> paths;
        };

        /** Runs every planner on every query in one ompl::tools::Benchmark: run j of each planner is query j.
            Besides OMPL's properties each run records its query, cost, first solution and the reference
            check of its path. */
        BenchRuns runPlanners(const BenchOptions& o, const std::shared_ptr<const Scene>& scene,
                              const ob::SpaceInformationPtr& si, const std::vector<std::string>& names,
                              const std::vector<ob::PlannerPtr>& planners,
                              const std::vector<FieldInference::Query>& queries, const PathRecheck& recheck)
        {
            og::SimpleSetup ss(si);
            auto setQuery = [&](std::size_t q)
            {
                ob::ScopedState<> s(si), g(si);
                vectorToState(queries[q].start, s.get());
                vectorToState(queries[q].goal, g.get());
                ss.setStartAndGoalStates(s, g);
            };
            setQuery(0);
            const ob::OptimizationObjectivePtr objective = makeObjective(o, si, scene);
            // Length is only measured: OMPL's PRM family stops at its first solution when no objective is
            // set (an infinite cost threshold) and would optimise until the limit with one.
            if (o.sources.objective == "time")
                ss.setOptimizationObjective(objective);
            FirstSolutionClock firstSolution(ss.getProblemDefinition());
            ompl::tools::Benchmark benchmark(ss, "ompl-hnt bench " + scene->name());
            for (const auto& p : planners)
                benchmark.addPlanner(p);
            const std::size_t n = queries.size();
            BenchRuns runs{{}, std::vector<std::vector<Path>>(planners.size(), std::vector<Path>(n))};
            std::size_t started = 0;  // Benchmark's events say which planner, not which run
            Progress progress("bench", planners.size() * n);
            benchmark.setPreRunEvent(
                [&](const ob::PlannerPtr&)
                {
                    const std::size_t run = started++;
                    setQuery(run % n);
                    if (const auto travel = std::dynamic_pointer_cast<TravelTimeObjective>(objective))
                        travel->setFieldHeuristic(withoutLearned(names[run / n]) != names[run / n]);
                    firstSolution.start();
                });
            benchmark.setPostRunEvent(
                [&](const ob::PlannerPtr& planner, ompl::tools::Benchmark::RunProperties& properties)
                {
                    const std::size_t p = (started - 1) / n, q = (started - 1) % n;
                    properties["query INTEGER"] = std::to_string(q);
                    const auto pdef = planner->getProblemDefinition();
                    properties["cost REAL"] = realText(
                        pdef->hasExactSolution() ? pdef->getSolutionPath()->cost(objective).value() : 0.0);
                    if (const double first = firstSolution.stop(); first >= 0)
                        properties["time to first solution REAL"] = realText(first);
                    const bool success = recordedOutcome(names[p], properties, o.timeLimit).success;
                    Path path =
                        success || !o.pathsPng.empty() ? solutionPath(planner, scene->dimension()) : Path();
                    properties["collides BOOLEAN"] = success && recheck.collides(path) ? "1" : "0";
                    runs.paths[p][q] = std::move(path);
                    progress.add();
                });
            // No simplification for travel time: OMPL's shortcutting shortens length and would undo what a
            // time optimiser found.
            ompl::tools::Benchmark::Request request(o.timeLimit, 8192.0, static_cast<unsigned>(n), 0.05,
                                                    false, false, o.sources.objective == "length");
            benchmark.benchmark(request);
            progress.finish();
            if (!o.log.empty())
                writeStreamAtomically(o.log, [&](std::ostream& out) { benchmark.saveResultsToStream(out); });

            for (const auto& experiment : benchmark.getRecordedExperimentData().planners)
            {
                std::vector<RunOutcome> outcomes(n);
                for (const auto& run : experiment.runs)
                    outcomes.at(std::stoul(run.at("query INTEGER"))) =
                        recordedOutcome(names[runs.outcomes.size()], run, o.timeLimit);
                runs.outcomes.push_back(std::move(outcomes));
            }
            return runs;
        }

        /** The queries whose FMM path is at least 1.5 times the straight line (none without FMM). */
        std::vector<std::size_t> hardQueries(const std::vector<FieldInference::Query>& queries,
                                             const std::vector<RunOutcome>* fmm)
        {
            std::vector<std::size_t> hard;
            for (std::size_t q = 0; fmm && q < queries.size(); ++q)
                if ((*fmm)[q].success &&
                    (*fmm)[q].length >= 1.5 * (queries[q].goal - queries[q].start).norm())
                    hard.push_back(q);
            return hard;
        }

        /** The same queries in one batched call to an HNTFields planner: the amortised cost per query. */
        void addBatchedRun(nlohmann::json& j, HNTFields& hnt,
                           const std::vector<FieldInference::Query>& queries, double timeLimit)
        {
            hnt.clear();
            const double n = static_cast<double>(queries.size());
            const auto start = std::chrono::steady_clock::now();
            const auto batch = hnt.planBatch(queries, ob::timedPlannerTerminationCondition(timeLimit * n));
            const double seconds = secondsSince(start);
            const auto reached =
                std::count_if(batch.begin(), batch.end(), [](const auto& r) { return r.reached; });
            j["batched_time_per_query_s"] = seconds / n;
            j["batched_success_rate"] = double(reached) / n;
        }

        void printTable(const nlohmann::json& out, const std::vector<std::string>& names)
        {
            std::printf(
                "%s: %zu queries (%zu hard), %g s limit, %s cost, %s motion check; 'collide': successful "
                "paths in collision when checked again (%s, states %g of the extent apart)\n\n%-24s %8s %8s "
                "%11s %11s %9s %9s %10s %9s %8s\n",
                out["scene"].get<std::string>().c_str(), out["queries"].get<std::size_t>(),
                out["hard_queries"].get<std::size_t>(), out["time_limit_s"].get<double>(),
                out["objective"].get<std::string>().c_str(), out["motion_check"].get<std::string>().c_str(),
                out["recheck"]["collision"].get<std::string>().c_str(), PathRecheck::kResolution, "planner",
                "success", "hard", "median [s]", "mean [s]", "length", "vs FMM", "first [s]", "cost/FMM",
                "collide");
            auto orDash = [](const nlohmann::json& value, const char* format)
            {
                char text[32] = "-";
                if (value.is_number())
                    std::snprintf(text, sizeof text, format, value.get<double>());
                return std::string(text);
            };
            for (const auto& name : names)
            {
                const auto& r = out["planners"][name];
                std::printf("%-24s %7.1f%% %7.1f%% %11.4f %11.4f %9.3f %9s %10s %9s %8s\n", name.c_str(),
                            100 * r["success_rate"].get<double>(),
                            r["hard"].is_null() ? 0.0 : 100 * r["hard"]["success_rate"].get<double>(),
                            r["time_median_s"].get<double>(), r["time_mean_s"].get<double>(),
                            r["length_mean"].get<double>(),
                            orDash(r["length_ratio_fmm_mean"], "%.3f").c_str(),
                            orDash(r["first_solution_median_s"], "%.4f").c_str(),
                            orDash(r["cost_ratio_fmm_mean"], "%.3f").c_str(),
                            orDash(r["collisions"], "%.0f").c_str());
            }
        }

        void runBench(BenchOptions o)
        {
            for (const std::string& entry : o.sources.extraModels)
                if (const std::size_t eq = entry.find('=');
                    eq == 0 || eq == std::string::npos || eq + 1 == entry.size())
                    throw ArgumentError("--extra-model '" + entry + "': expected LABEL=PATH");
            const auto scene = loadCliScene(o.scene, o.robot, o.motionCheck);
            const std::vector<std::string> names = splitList(o.planners);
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
                {"dropped_queries", set.dropped},
                {"min_detour", o.minDetour},
                {"redrawn_direct_queries", set.tooDirect},
                {"requests", set.requests},
                {"valid_requests", set.validRequests},
                {"invalid_requests", set.invalidRequests},
                {"time_limit_s", o.timeLimit},
                {"objective", o.sources.objective},
                {"motion_check", scene->motionCheck().name()},
                {"recheck", {{"collision", recheck.checker()}, {"resolution", PathRecheck::kResolution}}},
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
            ->check(CLI::PositiveNumber);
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
        cmd->add_flag("--json", o->json,
                      "Print JSON (planners.NAME.success_rate, time_median_s, time_mean_s, time_sd_s, "
                      "length_mean, length_ratio_fmm_mean, cost_mean, cost_ratio_fmm_mean, "
                      "first_solution_median_s, collisions (successful paths that a finer FCL check finds "
                      "in collision), hard, batched_time_per_query_s; queries, requests, invalid_requests, "
                      "dropped_queries, min_detour, redrawn_direct_queries, "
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
