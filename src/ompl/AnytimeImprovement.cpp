#include "AnytimeImprovement.h"

#include <cmath>

#include <ompl/geometric/PathSimplifier.h>

#include "ompl_hnt/ompl/SceneSpace.h"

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

        // A path of the problem before its start states changed (ProblemDefinition keeps its solutions) is
        // not one to improve.
        bool solvesTheProblem(const ob::SpaceInformation& si, const ob::ProblemDefinition& pdef,
                              const og::PathGeometric& path)
        {
            if (path.getStateCount() == 0)
                return false;
            bool fromAStart = false;
            for (unsigned i = 0; i < pdef.getStartStateCount() && !fromAStart; ++i)
                fromAStart = si.equalStates(path.getState(0), pdef.getStartState(i));
            return fromAStart && pdef.getGoal()->isSatisfied(path.getState(path.getStateCount() - 1));
        }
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

    std::shared_ptr<og::PathGeometric> improveSolution(const ob::Planner& planner,
                                                       const std::shared_ptr<og::PathGeometric>& first,
                                                       const ob::PlannerTerminationCondition& ptc)
    {
        const ob::SpaceInformationPtr& si = planner.getSpaceInformation();
        const ob::ProblemDefinitionPtr& pdef = planner.getProblemDefinition();
        const ob::OptimizationObjectivePtr& objective = pdef->getOptimizationObjective();
        og::PathGeometric path(*first);
        if (const auto earlier = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
            earlier && pdef->hasExactSolution() && earlier != first &&
            solvesTheProblem(*si, *pdef, *earlier) &&
            objective->isCostBetterThan(earlier->cost(objective), path.cost(objective)))
            path = *earlier;
        std::shared_ptr<og::PathGeometric> best = first;
        const auto& report = pdef->getIntermediateSolutionCallback();
        improvePath(
            si, objective, path, ptc,
            [&](const og::PathGeometric& better, const ob::Cost& cost)
            {
                best = std::make_shared<og::PathGeometric>(better);
                addSolution(planner, best);
                if (report)
                    report(&planner,
                           std::vector<const ob::State*>(best->getStates().begin(), best->getStates().end()),
                           cost);
            });
        return best;
    }
}  // namespace ompl_hnt
