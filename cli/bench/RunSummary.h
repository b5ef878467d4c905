#pragma once

#include <ompl/tools/benchmark/Benchmark.h>

#include <cstddef>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace ompl_hnt::cli
{
    /** \brief What one planner did on one query: success under DESIGN.md section 5 (exact, valid, in time).
     */
    struct RunOutcome
    {
        bool success = false;
        double time = 0;             ///< seconds of planning (and simplification where OMPL users simplify)
        double length = 0;           ///< of the path the run ends with
        std::optional<double> cost;  ///< under the problem's objective, where measured
        std::optional<double> firstSolution;  ///< when an anytime planner first had a solution
        std::optional<int> rescues;           ///< HNTFields: times the roadmap finished the field's plan
        bool sampled = false;                 ///< HNTFields: its sampling fallback found the path
        std::optional<bool> collides;  ///< whether the reference check finds the path in collision, where run
        std::optional<double>
            ownTime;  ///< HNTFields: its own solve() duration, without OMPL's per-run threads
    };

    /** \brief The outcome of one run as OMPL's Benchmark recorded it (with bench's own properties "query
        INTEGER", "cost REAL", "time to first solution REAL", "collides BOOLEAN"), for \e planner under the
        time \e limit. */
    RunOutcome recordedOutcome(const std::string& planner, const ompl::tools::Benchmark::RunProperties& run,
                               double limit);

    /** \brief Over the queries in \e subset: queries, success_rate, time_median_s, time_mean_s, time_sd_s
        (every run); own_time_median_s (HNTFields' own solve() time, where recorded); length_mean, cost_mean,
       first_solution_median_s (the successes, null where not measured); collisions (successes in collision,
       where the runs were checked again); rescue_rate (HNTFields); length_ratio_fmm_mean and
       cost_ratio_fmm_mean against \e fmm's outcomes on the same queries, null without them. */
    nlohmann::json summariseRuns(const std::vector<RunOutcome>& outcomes,
                                 const std::vector<std::size_t>& subset,
                                 const std::vector<RunOutcome>* fmm = nullptr);

    /** \brief summariseRuns over every outcome. */
    nlohmann::json summariseRuns(const std::vector<RunOutcome>& outcomes,
                                 const std::vector<RunOutcome>* fmm = nullptr);
}  // namespace ompl_hnt::cli
