#include "RunSummary.h"

#include <cmath>

#include "PlannerFactory.h"
#include "ompl_hnt/util/Statistics.h"

namespace ompl_hnt::cli
{
    RunOutcome recordedOutcome(const std::string& planner, const ompl::tools::Benchmark::RunProperties& run,
                               double limit)
    {
        auto has = [&](const std::string& key) { return run.count(key) > 0; };
        auto real = [&](const std::string& key) { return has(key) ? std::stod(run.at(key)) : 0.0; };
        auto yes = [&](const std::string& key) { return has(key) && run.at(key) == "1"; };
        RunOutcome o;
        // Without simplification (--objective time) every planner is read as it returned its path.
        const bool simplify = isSampling(planner) && has("simplified solution length REAL");
        o.time = real("time REAL") + (simplify ? real("simplification time REAL") : 0.0);
        o.length = simplify ? real("simplified solution length REAL") : real("solution length REAL");
        const bool valid =
            simplify ? yes("simplified correct solution BOOLEAN") : yes("correct solution BOOLEAN");
        // An anytime optimiser succeeds by having a solution when the limit stops it.
        o.success = yes("solved BOOLEAN") && valid && (o.time <= limit || optimisesUntilTheLimit(planner));
        if (has("cost REAL"))
            o.cost = real("cost REAL");
        if (has("time to first solution REAL"))
            o.firstSolution = real("time to first solution REAL");
        if (has("rescues INTEGER"))
            o.rescues = std::stoi(run.at("rescues INTEGER"));
        if (has("sampled INTEGER"))
            o.sampled = yes("sampled INTEGER");
        if (has("own time REAL"))
            o.ownTime = real("own time REAL");
        if (has("collides BOOLEAN"))
            o.collides = yes("collides BOOLEAN");
        return o;
    }

    namespace
    {
        double standardDeviation(const std::vector<double>& v)
        {
            const double m = mean(v);
            double squares = 0;
            for (const double x : v)
                squares += (x - m) * (x - m);
            return v.size() > 1 ? std::sqrt(squares / static_cast<double>(v.size() - 1)) : 0.0;
        }

        nlohmann::json meanOrNull(const std::vector<double>& v)
        {
            return v.empty() ? nlohmann::json() : nlohmann::json(mean(v));
        }
    }  // namespace

    nlohmann::json summariseRuns(const std::vector<RunOutcome>& outcomes,
                                 const std::vector<std::size_t>& subset, const std::vector<RunOutcome>* fmm)
    {
        std::vector<double> times, ownTimes, lengths, lengthRatios, costs, costRatios, firsts;
        std::size_t successes = 0, told = 0, rescued = 0, rechecked = 0, collisions = 0, sampled = 0;
        for (const std::size_t q : subset)
        {
            const RunOutcome& o = outcomes[q];
            times.push_back(o.time);
            if (o.ownTime)
                ownTimes.push_back(*o.ownTime);
            told += o.rescues.has_value();
            rescued += o.rescues.value_or(0) > 0;
            rechecked += o.collides.has_value();
            if (!o.success)
                continue;
            ++successes;
            collisions += o.collides.value_or(false);
            sampled += o.sampled;
            lengths.push_back(o.length);
            if (o.cost)
                costs.push_back(*o.cost);
            if (o.firstSolution)
                firsts.push_back(*o.firstSolution);
            const RunOutcome* best = fmm ? &(*fmm)[q] : nullptr;
            if (best && best->success && best->length > 0)
            {
                lengthRatios.push_back(o.length / best->length);
                if (o.cost && best->cost && *best->cost > 0)
                    costRatios.push_back(*o.cost / *best->cost);
            }
        }
        nlohmann::json j{
            {"queries", subset.size()},
            {"success_rate", subset.empty() ? 0.0 : double(successes) / double(subset.size())},
            {"time_median_s", median(times)},
            {"time_mean_s", mean(times)},
            {"time_sd_s", standardDeviation(times)},
            {"length_mean", mean(lengths)},
            {"length_ratio_fmm_mean", meanOrNull(lengthRatios)},
            {"cost_mean", meanOrNull(costs)},
            {"cost_ratio_fmm_mean", meanOrNull(costRatios)},
            {"first_solution_median_s", firsts.empty() ? nlohmann::json() : nlohmann::json(median(firsts))}};
        if (rechecked)
            j["collisions"] = collisions;
        if (told)
            j["rescue_rate"] = double(rescued) / double(told);
        if (!ownTimes.empty())
            j["own_time_median_s"] = median(ownTimes);
        if (sampled)
            j["sampled_by_fallback"] = sampled;
        return j;
    }

    nlohmann::json summariseRuns(const std::vector<RunOutcome>& outcomes, const std::vector<RunOutcome>* fmm)
    {
        std::vector<std::size_t> all(outcomes.size());
        std::iota(all.begin(), all.end(), 0);
        return summariseRuns(outcomes, all, fmm);
    }
}  // namespace ompl_hnt::cli
