#include "ompl_hnt/ompl/TimeFieldObjective.h"

#include <cmath>

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/SceneSpace.h"

namespace ompl_hnt
{
    namespace ob = ompl::base;

    namespace
    {
        void checkScale(double scale)
        {
            if (!(scale > 0) || !std::isfinite(scale))
                throw ArgumentError("time field heuristic: scale must be positive and finite");
        }
    }  // namespace

    double timeFieldBound(const TimeField& field, double scale, const ob::State* a, const ob::State* b)
    {
        const Eigen::VectorXd qa = stateToVector(a, field.dimension()),
                              qb = stateToVector(b, field.dimension());
        // The network smooths |a - b| by epsilon so that T is differentiable at a = b, which leaves T(a, a) >
        // 0; a lower bound must vanish there (BIT* takes the goal's cost-to-go from it), so it is divided
        // out.
        const double d = (qa - qb).norm(),
                     epsilon = field.model().architecture.epsilon * field.model().scale();
        return d == 0 ? 0.0 : std::max(d, scale * field.time(qa, qb) * d / std::hypot(d, epsilon));
    }

    ob::CostToGoHeuristic goalStateHeuristic(std::function<double(const ob::State*, const ob::State*)> bound)
    {
        return [bound = std::move(bound)](const ob::State* state, const ob::Goal* goal)
        {
            if (const auto* single = dynamic_cast<const ob::GoalState*>(goal))
                return ob::Cost(bound(state, single->getState()));
            if (const auto* region = dynamic_cast<const ob::GoalRegion*>(goal))
                return ob::Cost(std::max(0.0, region->distanceGoal(state)));
            return ob::Cost(0.0);
        };
    }

    ob::CostToGoHeuristic timeFieldCostToGo(std::shared_ptr<const TimeField> field, double scale)
    {
        if (!field)
            throw ArgumentError("time field heuristic: no time field");
        checkScale(scale);
        return goalStateHeuristic([field, scale](const ob::State* a, const ob::State* b)
                                  { return timeFieldBound(*field, scale, a, b); });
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
        return ob::Cost(timeFieldBound(*field_, scale_, s1, s2));
    }
}  // namespace ompl_hnt
