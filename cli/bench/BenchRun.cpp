#include "BenchRun.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <algorithm>
#include <cstdio>

#include "FirstSolutionClock.h"
#include "Measures.h"
#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/util/AtomicFile.h"
#include "ompl_hnt/util/Progress.h"

namespace ompl_hnt::cli
{
    namespace
    {
        namespace og = ompl::geometric;

        /** The run's path: HNTFields' own (the bench reports its length, not that of OMPL's simplification of
            it), else the problem's solution (simplified, for a sampling planner, as its length is). */
        Path solutionPath(const ob::PlannerPtr& planner, std::size_t dimension)
        {
            Path path;
            std::shared_ptr<const ob::Path> solution = planner->getProblemDefinition()->getSolutionPath();
            if (const auto hnt = std::dynamic_pointer_cast<const HNTFields>(planner))
                solution = hnt->lastPath();
            if (const auto* geometric = dynamic_cast<const og::PathGeometric*>(solution.get()))
                for (std::size_t i = 0; i < geometric->getStateCount(); ++i)
                    path.push_back(stateToVector(geometric->getState(i), dimension));
            return path;
        }

        /** Path length (what OMPL's optimising planners minimise by default) or travel time under the speed
            field, whose heuristics take the field for the -learned planners: what cost_* measures. */
        ob::OptimizationObjectivePtr makeObjective(const BenchOptions& o, const ob::SpaceInformationPtr& si,
                                                   const std::shared_ptr<const Scene>& scene)
        {
            if (o.sources.objective == "length")
                return std::make_shared<ob::PathLengthOptimizationObjective>(si);
            ModelLoadOptions fieldOnly;
            fieldOnly.loadRoadmap = false;
            return std::make_shared<TravelTimeObjective>(si, std::make_shared<const SpeedField>(scene),
                                                         loadModel(scene, o.sources.model, fieldOnly).field,
                                                         o.heuristicScale);
        }

        /** \e x as a run property, every digit kept (std::to_string keeps six decimals). */
        std::string realText(double x)
        {
            char text[32];
            std::snprintf(text, sizeof text, "%.17g", x);
            return text;
        }
    }  // namespace

    /** Runs every planner on every query in one ompl::tools::Benchmark: run j of each planner is query j.
        Besides OMPL's properties each run records its query, cost, first solution and the reference
        check of its path. */
    BenchRuns runPlanners(const BenchOptions& o, const std::shared_ptr<const Scene>& scene,
                          const ob::SpaceInformationPtr& si, const std::vector<std::string>& names,
                          const std::vector<ob::PlannerPtr>& planners, const std::vector<Query>& queries,
                          const PathRecheck& recheck)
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
                if (!o.pathsPng.empty())  // kept for the picture only: a long run does not hold them all
                    runs.paths[p][q] = std::move(path);
                progress.add();
            });
        // No simplification for travel time: OMPL's shortcutting shortens length and would undo what a
        // time optimiser found.
        ompl::tools::Benchmark::Request request(o.timeLimit, 8192.0, static_cast<unsigned>(n), 0.05, false,
                                                false, o.sources.objective == "length");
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

    /** The same queries in one batched call to an HNTFields planner: the amortised cost per query. */
    void addBatchedRun(nlohmann::json& j, HNTFields& hnt, const std::vector<Query>& queries, double timeLimit)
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
}  // namespace ompl_hnt::cli
