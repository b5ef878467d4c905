#pragma once

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <functional>
#include <memory>

#include "ompl_hnt/nn/TimeField.h"

namespace ompl_hnt
{
    /** \brief A cost-to-go heuristic from a learned time field, for OptimizationObjective::
        setCostToGoHeuristic(): max(|s - g|, scale * T(s, g)) for a GoalState goal g (a goal region without a
        single state gets its distanceGoal()).

        On admissibility: T is a travel time under the speed S* <= 1, so the exact T is at least the
        geodesic length and scale = 1 overestimates the length cost-to-go near walls (by up to
        1 / S*_min = 10 by default): an inflated heuristic that buys speed with optimality, like weighted
        A*. Since S* >= S*_min, scale = S*_min (d_min / d_max) keeps an exact field admissible; a learned
        field has its own error (far pairs come out short, which errs on the admissible side). */
    ompl::base::CostToGoHeuristic timeFieldCostToGo(std::shared_ptr<const TimeField> field,
                                                    double scale = 1.0);

    /** \brief A cost-to-go heuristic from a bound between two states: \e bound(state, goal state) toward a
        GoalState, distanceGoal() toward another GoalRegion (a lower bound of length and of time), else 0. */
    ompl::base::CostToGoHeuristic goalStateHeuristic(
        std::function<double(const ompl::base::State*, const ompl::base::State*)> bound);

    /** \brief max(|a - b|, scale * T(a, b)): the bound that timeFieldCostToGo() and the objectives build
        (T without the network's smoothing of |a - b|, so the bound is 0 at a = b). */
    double timeFieldBound(const TimeField& field, double scale, const ompl::base::State* a,
                          const ompl::base::State* b);

    /** \brief Path length, with the time field as costToGo() (see timeFieldCostToGo()), which RRT*-family
        planners use to prune. With \e fieldMotionHeuristic the field also answers motionCostHeuristic();
        BIT* and AIT* build their heuristics from that and treat it as a lower bound of each edge's cost,
        which the inflated field is not: measured with OMPL 1.5.2, BIT* then lost its solutions or crashed
        (demos/informed_heuristic.cpp), so it is off by default and meant for RRT*-family planners; for BIT*
       and AIT*, TravelTimeObjective's cost (travel time) is one the field does bound from below. Throws
       ArgumentError on a scale that is not positive or a space of another dimension than the field. */
    class TimeFieldObjective : public ompl::base::PathLengthOptimizationObjective
    {
      public:
        TimeFieldObjective(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const TimeField> field,
                           double scale = 1.0, bool fieldMotionHeuristic = false);

        ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                             const ompl::base::State* s2) const override;

        double scale() const { return scale_; }

      private:
        std::shared_ptr<const TimeField> field_;
        double scale_;
        bool fieldMotionHeuristic_;
    };
}  // namespace ompl_hnt
