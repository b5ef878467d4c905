#include "ompl_hnt/ompl/TravelTimeObjective.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/samplers/informed/PathLengthDirectInfSampler.h>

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
        // Read at each call, so the goal heuristic follows setFieldHeuristic().
        setCostToGoHeuristic(
            goalStateHeuristic([this](const ob::State* a, const ob::State* goal)
                               { return useField_ ? fieldCostToGo(a, goal) : si_->distance(a, goal); }));
    }

    ob::Cost TravelTimeObjective::stateCost(const ob::State* s) const
    {
        return ob::Cost(1.0 / speed_->speed(stateToVector(s, speed_->scene().dimension())));
    }

    ob::Cost TravelTimeObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const
    {
        return ob::Cost(si_->distance(s1, s2));
    }

    double TravelTimeObjective::fieldCostToGo(const ob::State* a, const ob::State* goal) const
    {
        const std::size_t d = si_->getStateDimension();
        std::vector<double> key(2 * d);
        for (std::size_t i = 0; i < d; ++i)
        {
            key[i] = *si_->getStateSpace()->getValueAddressAtIndex(a, static_cast<unsigned>(i));
            key[d + i] = *si_->getStateSpace()->getValueAddressAtIndex(goal, static_cast<unsigned>(i));
        }
        {
            std::lock_guard<std::mutex> lock(cacheMutex_);
            if (const auto hit = costToGo_.find(key); hit != costToGo_.end())
                return hit->second;
        }
        // A bound above the straight motion's cost would not bound the cost-to-go where that motion is free;
        // the cap costs the motion's integral of 1 / S*, paid only where the field rises above the distance.
        const double distance = si_->distance(a, goal), bound = timeFieldBound(*field_, scale_, a, goal);
        const double value = bound <= distance ? bound : std::min(bound, motionCost(a, goal).value());
        std::lock_guard<std::mutex> lock(cacheMutex_);
        if (costToGo_.size() >= kCachedStates)
            costToGo_.clear();
        costToGo_.emplace(std::move(key), value);
        return value;
    }

    ob::InformedSamplerPtr TravelTimeObjective::allocInformedStateSampler(
        const ob::ProblemDefinitionPtr& probDefn, unsigned int maxNumberCalls) const
    {
        const auto& space = si_->getStateSpace();
        if (space->getType() == ob::STATE_SPACE_REAL_VECTOR && !space->isCompound() &&
            probDefn->getGoal()->hasType(ob::GOAL_SAMPLEABLE_REGION))
            return std::make_shared<ob::PathLengthDirectInfSampler>(probDefn, maxNumberCalls);
        return ob::StateCostIntegralObjective::allocInformedStateSampler(probDefn, maxNumberCalls);
    }

    void TravelTimeObjective::setFieldHeuristic(bool on)
    {
        if (on && !field_)
            throw ArgumentError("TravelTimeObjective: no time field for the field heuristic");
        useField_ = on;
    }
}  // namespace ompl_hnt
