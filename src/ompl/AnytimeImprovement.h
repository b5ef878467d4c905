#pragma once

#include <functional>
#include <memory>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_hnt
{
    /** Called with each better path and its cost. */
    using BetterPath = std::function<void(const ompl::geometric::PathGeometric&, const ompl::base::Cost&)>;

    /** Improves \e path under \e objective after the first solution, as an anytime planner does: rounds of
        OMPL's objective-aware random shortcuts between points anywhere on the path
       (PathSimplifier::shortcutPath, every motion checked by the user's motion validator; its perturbPath
       left paths that fail PathGeometric::check() here), each kept only when it lowers the cost, until \e ptc
       ends, the objective is satisfied, or two rounds in a row gain under 0.1 % each (the path has converged:
       a MoveIt request, whose path-length objective is never satisfied, does not wait out its planning time).
       Returns the rounds run. */
    unsigned improvePath(const ompl::base::SpaceInformationPtr& si,
                         const ompl::base::OptimizationObjectivePtr& objective,
                         ompl::geometric::PathGeometric& path,
                         const ompl::base::PlannerTerminationCondition& ptc, const BetterPath& better);

    /** The anytime improvement of \e planner's exact path \e first, just added to its problem, under the
        problem's objective: improvePath() from the best exact path the problem holds (this solve's or an
        earlier one's that runs from a current start state into the goal), each better path added to the
       problem and reported to its intermediate-solution callback. Returns the best path (\e first if none was
       better). */
    std::shared_ptr<ompl::geometric::PathGeometric> improveSolution(
        const ompl::base::Planner& planner, const std::shared_ptr<ompl::geometric::PathGeometric>& first,
        const ompl::base::PlannerTerminationCondition& ptc);
}  // namespace ompl_hnt
