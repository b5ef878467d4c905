#include "AnytimeImprovement.h"

#include <cmath>

#include <ompl/geometric/PathSimplifier.h>

namespace ompl_hnt
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        // A round's relative gain below which it counts as flat, the flat rounds in a row after which the
        // path has converged, and the shortcut attempts a round per state of the path.
        constexpr double kConverged = 1e-3;
        constexpr unsigned kFlatRounds = 2;
        constexpr unsigned kAttemptsPerState = 10;
    }  // namespace

    unsigned improvePath(const ob::SpaceInformationPtr& si, const ob::OptimizationObjectivePtr& objective,
                         og::PathGeometric& path, const ob::PlannerTerminationCondition& ptc,
                         const BetterPath& better)
    {
        og::PathSimplifier simplifier(si, ob::GoalPtr(), objective);
        ob::Cost cost = path.cost(objective);
        unsigned rounds = 0, flat = 0;
        while (!ptc && !objective->isSatisfied(cost) && flat < kFlatRounds)
        {
            ++rounds;
            og::PathGeometric candidate(path);
            const auto attempts = static_cast<unsigned>(kAttemptsPerState * candidate.getStateCount());
            simplifier.shortcutPath(candidate, attempts, attempts);
            // A piece of a motion that a discrete validator passed need not pass it again (its checked states
            // move): the user's validator judges every motion of the candidate.
            const ob::Cost c = candidate.cost(objective);
            if (!objective->isCostBetterThan(c, cost) || !candidate.check())
            {
                ++flat;
                continue;
            }
            const double gain = std::abs(cost.value() - c.value()) / std::max(std::abs(cost.value()), 1e-300);
            flat = gain < kConverged ? flat + 1 : 0;
            path = candidate;
            cost = c;
            better(path, cost);
        }
        return rounds;
    }
}  // namespace ompl_hnt
