#include "ompl_hnt/ompl/TravelTimeObjective.h"

#include <algorithm>
#include <cmath>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/TimeFieldObjective.h"

namespace ompl_hnt
{
    namespace ob = ompl::base;

    TravelTimeObjective::TravelTimeObjective(const ob::SpaceInformationPtr& si,
                                             std::shared_ptr<const SpeedField> speed,
                                             std::shared_ptr<const TimeField> field, double scale)
        : ob::StateCostIntegralObjective(si, true),
          speed_(std::move(speed)),
          field_(std::move(field)),
          scale_(scale)
    {
        const std::size_t d = si->getStateDimension();
        if (!speed_ || speed_->scene().dimension() != d)
            throw ArgumentError("TravelTimeObjective: needs the speed field of a " + std::to_string(d) +
                                "-D scene");
        if (field_ && field_->dimension() != d)
            throw ArgumentError("TravelTimeObjective: the space is " + std::to_string(d) +
                                "-D but the time field is " + std::to_string(field_->dimension()) + "-D");
        // The field's times are only a bound of this cost under the speed it learned.
        if (field_ && (std::abs(field_->model().dMin - speed_->dMin()) > 1e-9 * speed_->dMax() ||
                       std::abs(field_->model().dMax - speed_->dMax()) > 1e-9 * speed_->dMax()))
            throw ArgumentError(
                "TravelTimeObjective: the time field learned another speed (d_min, d_max) than "
                "the one given");
        if (!(scale_ > 0) || !std::isfinite(scale_))
            throw ArgumentError(
                "TravelTimeObjective: the field heuristic's scale must be positive and finite");
        description_ = "Travel time under the H-NTFields speed";
        useField_ = field_ != nullptr;
        // motionCostHeuristic() reads useField_ at each call, so the goal heuristic follows the switch.
        setCostToGoHeuristic(goalStateHeuristic([this](const ob::State* a, const ob::State* b)
                                                { return motionCostHeuristic(a, b).value(); }));
    }

    ob::Cost TravelTimeObjective::stateCost(const ob::State* s) const
    {
        return ob::Cost(1.0 / speed_->speed(stateToVector(s, speed_->scene().dimension())));
    }

    ob::Cost TravelTimeObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const
    {
        const double distance = si_->distance(s1, s2);
        if (!useField_)
            return ob::Cost(distance);
        // A bound above the motion's own cost would break AIT*'s consistency. The cap costs the motion's
        // integral of 1 / S* (a speed lookup per validity-resolution step), so it is only paid where the
        // field rises above the distance, which no motion's cost undercuts.
        const double bound = timeFieldBound(*field_, scale_, s1, s2);
        return ob::Cost(bound <= distance ? bound : std::min(bound, motionCost(s1, s2).value()));
    }

    void TravelTimeObjective::setFieldHeuristic(bool on)
    {
        if (on && !field_)
            throw ArgumentError("TravelTimeObjective: no time field for the field heuristic");
        useField_ = on;
    }
}  // namespace ompl_hnt
