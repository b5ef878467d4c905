#include "ompl_hnt/ompl/TimeFieldObjective.h"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/SceneSpace.h"

namespace ompl_hnt
{
    namespace ob = ompl::base;

    namespace
    {
        double heuristic(const TimeField& field, double scale, const ob::State* a, const ob::State* b)
        {
            const Eigen::VectorXd qa = stateToVector(a, field.dimension()),
                                  qb = stateToVector(b, field.dimension());
            return std::max((qa - qb).norm(), scale * field.time(qa, qb));
        }

        void checkScale(double scale)
        {
            if (!(scale > 0) || !std::isfinite(scale))
                throw ArgumentError("time field heuristic: scale must be positive and finite");
        }
    }  // namespace

    ob::CostToGoHeuristic timeFieldCostToGo(std::shared_ptr<const TimeField> field, double scale)
    {
        if (!field)
            throw ArgumentError("time field heuristic: no time field");
        checkScale(scale);
        return [field, scale](const ob::State* state, const ob::Goal* goal)
        {
            if (const auto* single = dynamic_cast<const ob::GoalState*>(goal))
                return ob::Cost(heuristic(*field, scale, state, single->getState()));
            if (const auto* region = dynamic_cast<const ob::GoalRegion*>(goal))
                return ob::Cost(std::max(0.0, region->distanceGoal(state)));
            return ob::Cost(0.0);
        };
    }

    TimeFieldObjective::TimeFieldObjective(const ob::SpaceInformationPtr& si,
                                           std::shared_ptr<const TimeField> field, double scale,
                                           bool fieldMotionHeuristic)
        : ob::PathLengthOptimizationObjective(si),
          field_(std::move(field)),
          scale_(scale),
          fieldMotionHeuristic_(fieldMotionHeuristic)
    {
        if (!field_)
            throw ArgumentError("TimeFieldObjective: no time field");
        checkScale(scale);
        if (si->getStateDimension() != field_->dimension())
            throw ArgumentError("TimeFieldObjective: the space is " +
                                std::to_string(si->getStateDimension()) + "-D but the time field is " +
                                std::to_string(field_->dimension()) + "-D");
        description_ = "Path length with a learned time-field heuristic";
        setCostToGoHeuristic(timeFieldCostToGo(field_, scale_));
    }

    ob::Cost TimeFieldObjective::motionCostHeuristic(const ob::State* s1, const ob::State* s2) const
    {
        if (!fieldMotionHeuristic_)
            return ob::PathLengthOptimizationObjective::motionCostHeuristic(s1, s2);
        return ob::Cost(heuristic(*field_, scale_, s1, s2));
    }
}  // namespace ompl_hnt
