#pragma once

#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <memory>

#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/nn/TimeField.h"

namespace ompl_hnt
{
    /** \brief Minimise the travel time under the H-NTFields speed, the integral of 1 / S*(q) along the path
        (OMPL's trapezoidal StateCostIntegralObjective, interpolated at the space's validity resolution): the
        cost whose optimal cost-to-go the time field learns, so OMPL's optimising planners can be compared
        with FMM's times and can use the field as an admissible heuristic.

        Heuristics: the Euclidean distance bounds every motion's time from below (S* <= 1). With the field
        heuristic on, motionCostHeuristic() and costToGo() are max(|a - b|, scale * T(a, b)), capped at the
        straight motion's own cost; the exact T is the least time over all paths, so it bounds a motion's time
        and the cost-to-go from below, and scale < 1 keeps a learned field (whose times run a few percent
        long) on the admissible side. The cap holds the motion bound where the field still overestimates, as
        AIT*'s forward search assumes (OMPL 1.5.2 aborts on an assertion otherwise); a learned T can still be
        inconsistent along AIT*'s reverse search, so AIT* aborts less often, not never. BIT* and AIT* build
        every heuristic from motionCostHeuristic(), which is why this objective, unlike TimeFieldObjective's
        length cost, can give them the field. */
    class TravelTimeObjective : public ompl::base::StateCostIntegralObjective
    {
      public:
        /// The field's times run several percent long at the median and more on real maps (docs/RESULTS.md,
        /// "The field"), so the heuristic uses 0.6 T to stay below the true time.
        static constexpr double kDefaultFieldScale = 0.6;

        /** \brief Without a field only the Euclidean heuristic is available. Throws ArgumentError when
            \e speed is missing or made for another dimension, or \e field has another dimension or learned
            another speed (d_min, d_max), or the scale is not positive and finite. */
        TravelTimeObjective(const ompl::base::SpaceInformationPtr& si,
                            std::shared_ptr<const SpeedField> speed,
                            std::shared_ptr<const TimeField> field = nullptr,
                            double scale = kDefaultFieldScale);

        /** \brief 1 / S*(q). */
        ompl::base::Cost stateCost(const ompl::base::State* s) const override;

        ompl::base::Cost motionCostHeuristic(const ompl::base::State* s1,
                                             const ompl::base::State* s2) const override;

        /** \brief Use the field in the heuristics (on by default when there is a field); throws
            ArgumentError when turning it on without one. Planners read the heuristic at every call, so a
            Benchmark can switch it between runs of one objective. */
        void setFieldHeuristic(bool on);
        bool fieldHeuristic() const { return useField_; }

      private:
        std::shared_ptr<const SpeedField> speed_;
        std::shared_ptr<const TimeField> field_;
        double scale_;
        bool useField_ = false;
    };
}  // namespace ompl_hnt
