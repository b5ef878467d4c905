#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numeric>
#include <thread>

#include "Cli.h"
#include "PathRecheck.h"
#include "UntrainedModel.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/ompl/FMMPlanner.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/TravelTimeObjective.h"
#include "ompl_hnt/render/Charts.h"
#include "ompl_hnt/render/FieldPictures.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/util/AtomicFile.h"
#include "ompl_hnt/util/Progress.h"
#include "ompl_hnt/util/Statistics.h"

namespace ompl_hnt::cli
{
    namespace
    {
        namespace ob = ompl::base;
        namespace og = ompl::geometric;

        struct BenchOptions
        {
            std::string scene, model, roadmap, log, pathsPng;
            RobotArguments robot;
            std::string motionCheck = "exact";
            std::vector<std::string> extraModels;  // LABEL=PATH, for planners named HNTFields...@LABEL
            std::string untrainedModel;            // HNTFields...@untrained: the control made for this run
            std::vector<std::string> requests;     // motion-plan request files instead of random queries
            std::string planners =
                "HNTFields,HNTFields-field,HNTFields-mpc,HNTFields-gradient,RRTConnect,LazyPRM,FMM";
            int queries = 100;
            double timeLimit = 10.0;
            std::uint64_t seed = 1;
            std::string objective = "length";
            double heuristicScale = TravelTimeObjective::kDefaultFieldScale;
            std::vector<std::string> settings;
            bool json = false;
        };

        /** What one planner did on one query: success under DESIGN.md section 5 (exact, valid, in time). */
        struct Outcome
        {
            bool success = false;
            double time = 0, length = 0;
            double cost = 0;            ///< the cost under the objective of the path the run ends with
            double firstSolution = -1;  ///< when an anytime planner reported its first solution (-1: never)
            int rescues = -1;       ///< HNTFields: times the roadmap finished the field's plan (-1: not told)
            bool collides = false;  ///< a success whose path the reference check finds in collision
        };

        /** The planner behind BITstar-learned and the like (the field in TravelTimeObjective's heuristics);
            other names are their own. */
        std::string withoutLearned(const std::string& name)
        {
            const std::string suffix = "-learned";
            const bool learned = name.size() > suffix.size() &&
                                 name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
            return learned ? name.substr(0, name.size() - suffix.size()) : name;
        }

        // Planners that OMPL users simplify (their time includes it); ours are returned shortcut already.
        bool isSampling(const std::string& name)
        {
            return name.rfind("HNTFields", 0) != 0 && name != "FMM";
        }

        /** Anytime optimisers: they improve their solution until the limit by design, so they always end
            a little past it (and simplification comes on top). */
        bool optimisesUntilTheLimit(const std::string& name)
        {
            const std::string base = withoutLearned(name);
            return base == "PRMstar" || base == "RRTstar" || base == "BITstar" || base == "AITstar";
        }

        /** The model of a planner named BASE@LABEL (from --extra-model LABEL=PATH), else --model. */
        std::string modelFor(const std::string& name, const BenchOptions& o)
        {
            const std::size_t at = name.find('@');
            if (at == std::string::npos)
                return o.model;
            if (name.substr(at + 1) == "untrained" && !o.untrainedModel.empty())
                return o.untrainedModel;
            const std::string label = name.substr(at + 1) + "=";
            for (const auto& entry : o.extraModels)
                if (entry.compare(0, label.size(), label) == 0)
                    return entry.substr(label.size());
            throw ArgumentError("planner '" + name + "': no --extra-model " + label + "PATH");
        }

        /** BIT* without progress properties: OMPL 1.5.2's read its graph's sizes from structures its search
           is changing, and Benchmark's sampling thread crashed on them. */
        class UnsampledBITstar : public og::BITstar
        {
          public:
            explicit UnsampledBITstar(const ob::SpaceInformationPtr& si) : og::BITstar(si)
            {
                plannerProgressProperties_.clear();
            }
        };

        ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si,
                                   const std::shared_ptr<const Scene>& scene, const BenchOptions& o)
        {
            const std::string base = name.substr(0, name.find('@'));
            // A model's roadmap sits beside it, except for --model when --roadmap says otherwise.
            const std::string model = modelFor(name, o), roadmap = model == o.model ? o.roadmap : "";
            if (base == "HNTFields" || base == "HNTFields-guided")
                return makeHNTFields(si, model, roadmap, "guided", o.settings, name);
            if (base == "HNTFields-mpc" || base == "HNTFields-gradient" || base == "HNTFields-field")
                return makeHNTFields(si, model, roadmap, base.substr(10), o.settings, name);
            if (name == "FMM")
                return std::make_shared<FMMPlanner>(si, std::make_shared<const SpeedField>(scene),
                                                    defaultFmmResolution(*scene));
            if (name == "RRTConnect")
                return std::make_shared<og::RRTConnect>(si);
            if (name == "LazyPRM")
                return std::make_shared<og::LazyPRM>(si);
            if (name == "PRMstar")
                return std::make_shared<og::PRMstar>(si);
            const std::string informed = withoutLearned(name);
            if (informed != name && o.objective != "time")
                throw ArgumentError(
                    "planner '" + name +
                    "': the learned heuristic bounds travel time, not length (--objective time)");
            ob::PlannerPtr planner;
            if (informed == "RRTstar")
                planner = std::make_shared<og::RRTstar>(si);
            else if (informed == "BITstar")
            {
                auto bit = std::make_shared<UnsampledBITstar>(si);
                // A learned heuristic can overestimate somewhere, and OMPL 1.5.2's BIT* then prunes vertices
                // of its own best path and crashes publishing it (ompl/ompl#949, #1317): no pruning with it.
                bit->setPruning(informed == name);
                planner = bit;
            }
            else if (informed == "AITstar")
                planner = std::make_shared<og::AITstar>(si);
            else
                throw ArgumentError(
                    "unknown planner '" + name +
                    "' (choose from HNTFields, HNTFields-field, HNTFields-mpc, HNTFields-gradient, "
                    "RRTConnect, "
                    "LazyPRM, PRMstar, RRTstar, BITstar, AITstar (each of the last three also "
                    "with -learned), FMM)");
            if (informed != name)
                planner->setName(name);  // BIT* keeps its own default name ("kBITstar"): results use ours
            return planner;
        }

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

        Outcome readRun(const std::string& planner, std::map<std::string, std::string>& run, double limit)
        {
            auto real = [&](const std::string& key) { return run.count(key) ? std::stod(run[key]) : 0.0; };
            auto yes = [&](const std::string& key) { return run.count(key) && run[key] == "1"; };
            Outcome o;
            // Without simplification (--objective time) every planner is read as it returned its path.
            const bool simplify = isSampling(planner) && run.count("simplified solution length REAL");
            o.time = real("time REAL") + (simplify ? real("simplification time REAL") : 0.0);
            o.length = simplify ? real("simplified solution length REAL") : real("solution length REAL");
            const bool valid =
                simplify ? yes("simplified correct solution BOOLEAN") : yes("correct solution BOOLEAN");
            // An anytime optimiser succeeds by having a solution when the limit stops it.
            o.success =
                yes("solved BOOLEAN") && valid && (o.time <= limit || optimisesUntilTheLimit(planner));
            if (run.count("rescues INTEGER"))
                o.rescues = std::stoi(run["rescues INTEGER"]);
            return o;
        }

        /** Success rate and times over the queries in \e subset; lengths over the successes. */
        nlohmann::json summarise(const std::vector<Outcome>& outcomes, const std::vector<std::size_t>& subset,
                                 const std::vector<Outcome>* fmm)
        {
            std::vector<double> times, lengths, ratios, costs, costRatios, firsts;
            std::size_t successes = 0, told = 0, rescued = 0, collisions = 0;
            for (const std::size_t q : subset)
            {
                const Outcome& o = outcomes[q];
                times.push_back(o.time);
                told += o.rescues >= 0;
                rescued += o.rescues > 0;
                if (!o.success)
                    continue;
                ++successes;
                collisions += o.collides;
                lengths.push_back(o.length);
                costs.push_back(o.cost);
                if (o.firstSolution >= 0)
                    firsts.push_back(o.firstSolution);
                if (fmm && (*fmm)[q].success && (*fmm)[q].length > 0)
                {
                    ratios.push_back(o.length / (*fmm)[q].length);
                    costRatios.push_back(o.cost / (*fmm)[q].cost);
                }
            }
            auto mean = [](const std::vector<double>& v) {
                return v.empty() ? 0.0
                                 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
            };
            const double m = mean(times);
            double var = 0;
            for (const double t : times)
                var += (t - m) * (t - m);
            nlohmann::json j{
                {"queries", subset.size()},
                {"success_rate", subset.empty() ? 0.0 : double(successes) / double(subset.size())},
                {"time_median_s", median(times)},
                {"time_mean_s", m},
                {"time_sd_s", times.size() > 1 ? std::sqrt(var / double(times.size() - 1)) : 0.0},
                {"length_mean", mean(lengths)},
                {"collisions", collisions}};
            auto orNull = [](const std::vector<double>& v, double value)
            { return v.empty() ? nlohmann::json() : nlohmann::json(value); };
            j["length_ratio_fmm_mean"] = orNull(ratios, mean(ratios));
            j["cost_mean"] = mean(costs);
            j["cost_ratio_fmm_mean"] = orNull(costRatios, mean(costRatios));
            j["first_solution_median_s"] = orNull(firsts, median(firsts));
            if (told)
                j["rescue_rate"] = double(rescued) / double(told);
            return j;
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

        /** When a run first has a solution: an anytime planner's first report through the
           intermediate-solution callback (BIT*, RRT*), or the first exact solution its problem definition
           holds, polled each millisecond (AIT* of OMPL 1.5.2 reports none but stores each). */
        class FirstSolutionClock
        {
          public:
            explicit FirstSolutionClock(const ob::ProblemDefinitionPtr& pdef) : pdef_(pdef)
            {
                pdef_->setIntermediateSolutionCallback(
                    [this](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&)
                    { record(); });
            }
            ~FirstSolutionClock()
            {
                stop();
                pdef_->setIntermediateSolutionCallback(nullptr);
            }

            void start()
            {
                stop();
                first_ = -1;
                running_ = true;
                start_ = std::chrono::steady_clock::now();
                poller_ = std::thread(
                    [this]
                    {
                        for (; running_; std::this_thread::sleep_for(std::chrono::milliseconds(1)))
                            if (pdef_->hasExactSolution())
                                record();
                    });
            }

            /** Seconds from start() to the first solution, or -1. */
            double stop()
            {
                running_ = false;
                if (poller_.joinable())
                    poller_.join();
                return first_;
            }

          private:
            void record()
            {
                double none = -1;
                first_.compare_exchange_strong(none, secondsSince(start_));
            }

            ob::ProblemDefinitionPtr pdef_;
            std::chrono::steady_clock::time_point start_;
            std::atomic<double> first_{-1};
            std::atomic<bool> running_{false};
            std::thread poller_;
        };

        /** Path length (what OMPL's optimising planners minimise by default) or travel time under the speed
            field, whose heuristics take the field for the -learned planners: what cost_* measures. */
        ob::OptimizationObjectivePtr makeObjective(const BenchOptions& o, const ob::SpaceInformationPtr& si,
                                                   const std::shared_ptr<const Scene>& scene)
        {
            if (o.objective == "length")
                return std::make_shared<ob::PathLengthOptimizationObjective>(si);
            return std::make_shared<TravelTimeObjective>(si, std::make_shared<const SpeedField>(scene),
                                                         TimeField::load(o.model), o.heuristicScale);
        }

        ModelLoadOptions roadmapOf(const BenchOptions& o)
        {
            ModelLoadOptions load;
            load.roadmapPath = o.roadmap;
            return load;
        }

        /** \e count random queries whose ends lie in one component of free space (as the model's roadmap
            sees it: both join nodes of one component); pairs across components, which no planner can solve,
            are drawn again and counted in \e dropped. */
        std::vector<FieldInference::Query> feasibleQueries(
            FreeStateSampler& sampler, const std::shared_ptr<const SphereRoadmap>& roadmap, std::size_t count,
            std::size_t* dropped)
        {
            auto component = [&](const Eigen::VectorXd& q)
            {
                const auto node = roadmap->join(q);
                return node ? roadmap->components()[*node] : -1;
            };
            std::vector<FieldInference::Query> queries;
            while (queries.size() < count)
            {
                FieldInference::Query q{sampler.sample(), sampler.sample()};
                const int c = component(q.start);
                if (c >= 0 && c == component(q.goal))
                    queries.push_back(std::move(q));
                else if (++*dropped > 100 * count)
                    throw ArgumentError("bench: in " + std::to_string(*dropped) +
                                        " random start-goal pairs the roadmap joined few ends in one "
                                        "component; is the model's roadmap for this scene?");
            }
            return queries;
        }

        bool namesUntrained(const std::string& planners)
        {
            for (const std::string& name : splitList(planners))
                if (name.size() > 10 && name.compare(name.size() - 10, 10, "@untrained") == 0)
                    return true;
            return false;
        }

        void runBench(BenchOptions o)
        {
            for (const std::string& entry : o.extraModels)
                if (const std::size_t eq = entry.find('=');
                    eq == 0 || eq == std::string::npos || eq + 1 == entry.size())
                    throw ArgumentError("--extra-model '" + entry + "': expected LABEL=PATH");
            const auto scene = loadCliScene(o.scene, o.robot, o.motionCheck);
            std::unique_ptr<UntrainedModel> untrained;
            if (namesUntrained(o.planners) && !o.model.empty())
            {
                untrained = std::make_unique<UntrainedModel>(scene, o.model);
                o.untrainedModel = untrained->path();
            }
            if (!o.pathsPng.empty() && scene->dimension() > 3)
                throw ArgumentError("--paths-png draws 2D and 3D scenes only, not a " +
                                    std::to_string(scene->dimension()) + "-joint arm");
            const ob::SpaceInformationPtr si = makeSpaceInformation(scene);
            og::SimpleSetup ss(si);
            const std::vector<std::string> names = splitList(o.planners);
            if (names.empty())
                throw ArgumentError("--planners is empty");
            std::vector<ob::PlannerPtr> planners;
            for (const auto& name : names)
                planners.push_back(makePlanner(name, si, scene, o));

            const PathRecheck recheck(scene, o.scene, o.robot);
            const SpeedField speed(scene);
            FreeStateSampler sampler(scene, o.seed, speed.dMin());
            std::vector<FieldInference::Query> queries;
            for (const auto& path : o.requests)
            {
                queries.push_back(loadRequest(*scene, path));
                scene->checkFreeState(queries.back().start, path + ": start");
                scene->checkFreeState(queries.back().goal, path + ": goal");
            }
            std::size_t dropped = 0;
            if (o.requests.empty())
                queries = feasibleQueries(sampler, loadModel(scene, o.model, roadmapOf(o)).roadmap,
                                          static_cast<std::size_t>(o.queries), &dropped);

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
            if (o.objective == "time")
                ss.setOptimizationObjective(objective);
            FirstSolutionClock firstSolution(ss.getProblemDefinition());
            ompl::tools::Benchmark benchmark(ss, "ompl-hnt bench " + scene->name());
            for (const auto& p : planners)
                benchmark.addPlanner(p);
            // Benchmark runs every planner on run indices 0..n-1 in turn: run j of planner p is query j.
            std::size_t started = 0;
            const std::size_t n = queries.size();
            std::vector<std::vector<Outcome>> outcomes(planners.size(), std::vector<Outcome>(n));
            std::vector<std::vector<Path>> paths(planners.size(), std::vector<Path>(n));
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
                    const std::size_t q = (started - 1) % n;
                    properties["query INTEGER"] = std::to_string(q);
                    Outcome& outcome = outcomes[(started - 1) / n][q];
                    outcome = readRun(names[(started - 1) / n], properties, o.timeLimit);
                    const auto pdef = planner->getProblemDefinition();
                    if (pdef->hasExactSolution())
                        outcome.cost = pdef->getSolutionPath()->cost(objective).value();
                    outcome.firstSolution = firstSolution.stop();
                    properties["cost REAL"] = std::to_string(outcome.cost);
                    if (outcome.firstSolution >= 0)
                        properties["time to first solution REAL"] = std::to_string(outcome.firstSolution);
                    if (outcome.success || !o.pathsPng.empty())
                    {
                        Path path = solutionPath(planner, scene->dimension());
                        outcome.collides = outcome.success && recheck.collides(path);
                        paths[(started - 1) / n][q] = std::move(path);
                    }
                    progress.add();
                });
            // No simplification for travel time: OMPL's shortcutting shortens length and would undo what a
            // time optimiser found.
            ompl::tools::Benchmark::Request request(o.timeLimit, 8192.0, static_cast<unsigned>(n), 0.05,
                                                    false, false, o.objective == "length");
            benchmark.benchmark(request);
            progress.finish();
            if (!o.log.empty())
                writeStreamAtomically(o.log, [&](std::ostream& out) { benchmark.saveResultsToStream(out); });

            const auto fmmAt = std::find(names.begin(), names.end(), "FMM");
            const std::vector<Outcome>* fmm =
                fmmAt == names.end() ? nullptr : &outcomes[fmmAt - names.begin()];
            std::vector<std::size_t> all(n), hard;
            std::iota(all.begin(), all.end(), 0);
            for (std::size_t q = 0; fmm && q < n; ++q)
                if ((*fmm)[q].success &&
                    (*fmm)[q].length >= 1.5 * (queries[q].goal - queries[q].start).norm())
                    hard.push_back(q);

            if (!o.pathsPng.empty())
            {
                const std::size_t q = hard.empty() ? 0 : hard.front();
                std::vector<Path> ofQuery;
                for (const auto& perPlanner : paths)
                    ofQuery.push_back(perPlanner[q]);
                drawQueryPaths(o.pathsPng, scene, names, ofQuery, queries[q], q);
            }

            nlohmann::json results;
            for (std::size_t p = 0; p < planners.size(); ++p)
            {
                nlohmann::json j = summarise(outcomes[p], all, fmm);
                j["hard"] = fmm ? summarise(outcomes[p], hard, fmm) : nlohmann::json();
                if (const auto hnt = std::dynamic_pointer_cast<HNTFields>(planners[p]))
                {
                    // The same queries in one batched call: the amortised cost per query.
                    hnt->clear();
                    const auto start = std::chrono::steady_clock::now();
                    const auto batch = hnt->planBatch(
                        queries, ob::timedPlannerTerminationCondition(o.timeLimit * double(n)));
                    const double seconds = secondsSince(start);
                    const auto reached =
                        std::count_if(batch.begin(), batch.end(), [](const auto& r) { return r.reached; });
                    j["batched_time_per_query_s"] = seconds / double(n);
                    j["batched_success_rate"] = double(reached) / double(n);
                }
                results[names[p]] = j;
            }
            const nlohmann::json out{
                {"scene", scene->name()},
                {"model", o.model},
                {"queries", n},
                {"hard_queries", hard.size()},
                {"dropped_queries", dropped},
                {"time_limit_s", o.timeLimit},
                {"objective", o.objective},
                {"motion_check", scene->motionCheck().name()},
                {"recheck", {{"collision", recheck.checker()}, {"resolution", PathRecheck::kResolution}}},
                {"seed", o.seed},
                {"log", o.log},
                {"planners", results}};
            if (o.json)
            {
                std::cout << jsonText(out) << "\n";
                return;
            }
            std::printf(
                "%s: %zu queries (%zu hard), %g s limit, %s cost, %s motion check; 'collide': successful "
                "paths in collision when checked again (%s, states %g of the extent apart)\n\n%-24s %8s %8s "
                "%11s %11s %9s %9s %10s %9s %8s\n",
                scene->name().c_str(), n, hard.size(), o.timeLimit, o.objective.c_str(),
                scene->motionCheck().name().c_str(), recheck.checker().c_str(), PathRecheck::kResolution,
                "planner", "success", "hard", "median [s]", "mean [s]", "length", "vs FMM", "first [s]",
                "cost/FMM", "collide");
            auto orDash = [](const nlohmann::json& value, const char* format)
            {
                char text[32] = "-";
                if (!value.is_null())
                    std::snprintf(text, sizeof text, format, value.get<double>());
                return std::string(text);
            };
            for (const auto& name : names)
            {
                const auto& r = results[name];
                std::printf(
                    "%-24s %7.1f%% %7.1f%% %11.4f %11.4f %9.3f %9s %10s %9s %8zu\n", name.c_str(),
                    100 * r["success_rate"].get<double>(),
                    r["hard"].is_null() ? 0.0 : 100 * r["hard"]["success_rate"].get<double>(),
                    r["time_median_s"].get<double>(), r["time_mean_s"].get<double>(),
                    r["length_mean"].get<double>(), orDash(r["length_ratio_fmm_mean"], "%.3f").c_str(),
                    orDash(r["first_solution_median_s"], "%.4f").c_str(),
                    orDash(r["cost_ratio_fmm_mean"], "%.3f").c_str(), r["collisions"].get<std::size_t>());
            }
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
        cmd->add_option("--model", o->model, "Model file (.hnt) trained on this scene")->required();
        cmd->add_option("--roadmap", o->roadmap, "Its roadmap (default: the model's path + r)");
        cmd->add_option(
            "--extra-model", o->extraModels,
            "LABEL=PATH: another model, for planners named e.g. HNTFields-mpc@LABEL (repeatable). The label "
            "'untrained' needs none: HNTFields@untrained and the like plan on --model's roadmap with a field "
            "of "
            "its architecture trained for 100 steps (made for the run), the control for what training adds");
        auto* queries = cmd->add_option("--queries", o->queries, "Random start-goal queries")
                            ->capture_default_str()
                            ->check(CLI::Range(1, 100000));
        cmd->add_option(
               "--request", o->requests,
               "MoveIt motion-plan request YAML as a query instead of random ones (repeatable; with --robot)")
            ->excludes(queries)
            ->needs(cmd->get_option("--robot"));
        cmd->add_option("--planners", o->planners,
                        "Comma-separated: HNTFields (guided), HNTFields-field, HNTFields-mpc, "
                        "HNTFields-gradient (each "
                        "with an optional @LABEL of --extra-model), RRTConnect, LazyPRM, PRMstar, RRTstar, "
                        "BITstar, AITstar, FMM")
            ->capture_default_str();
        cmd->add_option("--time-limit", o->timeLimit, "Seconds per query and planner")
            ->capture_default_str()
            ->check(seconds());
        cmd->add_option("--seed", o->seed, "Seed of the queries")->capture_default_str();
        cmd->add_option("--objective", o->objective,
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
        cmd->add_option("--set", o->settings,
                        "HNTFields parameter, PARAM=VALUE (repeatable), e.g. samples=32");
        cmd->add_flag("--json", o->json,
                      "Print JSON (planners.NAME.success_rate, time_median_s, time_mean_s, time_sd_s, "
                      "length_mean, length_ratio_fmm_mean, cost_mean, cost_ratio_fmm_mean, "
                      "first_solution_median_s, collisions (successful paths that a finer FCL check finds "
                      "in collision), hard, batched_time_per_query_s; queries, motion_check, recheck)");
        cmd->callback(
            [o, cmd]
            {
                refuseOutputsThatAreInputs(*cmd);
                runBench(*o);
            });
    }
}  // namespace ompl_hnt::cli
