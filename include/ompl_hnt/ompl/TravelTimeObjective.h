#pragma once

#include <ompl/base/objectives/StateCostIntegralObjective.h>

#include <map>
#include <memory>
#include <mutex>
#include <vector>

#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/nn/TimeField.h"

namespace ompl_hnt
{
    /** \brief Minimise the travel time under the H-NTFields speed, the integral of 1 / S*(q) along the path
        (OMPL's trapezoidal StateCostIntegralObjective, interpolated at the space's validity resolution): the
        cost whose optimal cost-to-go the time field learns, so OMPL's optimising planners can be compared
        with FMM's times and can use the field as an admissible heuristic.

        Heuristics: the Euclidean distance bounds every motion's time from below (S* <= 1), and is
        motionCostHeuristic(), consistent and cheap. With the field heuristic on, costToGo() to a goal state
       is max(|a - g|, scale * T(a, g)), capped at the straight motion's own cost, computed once per state and
        goal and cached: the exact T is the least time over all paths, so it bounds the cost-to-go from below,
        and scale < 1 keeps a learned field (whose times run a few percent long) on the admissible side. BIT*
        orders its search by costToGo(); AIT* builds its heuristic from motionCostHeuristic() alone, so it
        plans as with the Euclidean heuristic. A field in the edge heuristics would cost a network call and a
        motion's cost integral for every candidate edge (for an arm a clearance query per step): measured in
        docs/RESULTS.md, "Workcells". OMPL 1.5.2's AIT* can fail an assertion of its own forward search under
        this objective and abort (an arm workcell, there); BIT* does not. */
    class TravelTimeObjective : public ompl::base::StateCostIntegralObjective
    {
      public:
        /// The field's times run several percent long at the median and more on real maps (docs/RESULTS.md,
        /// "The field"), so the heuristic uses 0.6 T to stay below the true time.
        static constexpr double kDefaultFieldScale = 0.6;
        /// States whose cost-to-go is kept (about 0.2 kB each); the cache starts again when full.
        static constexpr std::size_t kCachedStates = 1 << 18;

        /** \brief Without a field only the Euclidean heuristic is available. Throws ArgumentError when
            \e speed is missing or made for another dimension, or \e field has another dimension or learned
            another speed (d_min, d_max), or the scale is not positive and finite. */
        TravelTimeObjective(const ompl::base::SpaceInformationPtr& si,
                            std::shared_ptr<const SpeedField> speed,
                            std::shared_ptr<const TimeField> field = nullptr,
                            double scale = kDefaultFieldScale);

        /** \brief 1 / S*(q). */
        ompl::base::Cost stateCost(const ompl::base::State* s) const override;

        /** \brief The distance: no motion is faster than at speed 1. */
        ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                             const ompl::base::State* s2) const override;

        /** \brief Use the field in the heuristics (on by default when there is a field); throws
            ArgumentError when turning it on without one. Planners read the heuristic at every call, so a
            Benchmark can switch it between runs of one objective. */
        void setFieldHeuristic(bool on);
        bool fieldHeuristic() const { return useField_; }

        /** \brief In a RealVectorStateSpace with a sampleable goal, OMPL's direct ellipsoid sampler: a path's
            time is at least its length, so the states of any path cheaper than c lie where the distances to
            start and goal sum to less than c. Otherwise OMPL's rejection sampler. Rejection against the
            field's tighter cost-to-go would cost a network call per draw and keep few draws in 6-D. */
        ompl::base::InformedSamplerPtr allocInformedStateSampler(
            const ompl::base::ProblemDefinitionPtr& probDefn, unsigned int maxNumberCalls) const override;

      private:
        /** max(|a - goal|, scale T(a, goal)) capped at the straight motion's cost, cached per state and goal.
         */
        double fieldCostToGo(const ompl::base::State* a, const ompl::base::State* goal) const;

        std::shared_ptr<const SpeedField> speed_;
        std::shared_ptr<const TimeField> field_;
        double scale_;
        bool useField_ = false;
        mutable std::mutex cacheMutex_;
        mutable std::map<std::vector<double>, double>
            costToGo_;  ///< by the state's and the goal's coordinates
    };
}  // namespace ompl_hnt
