#include "ompl_hnt/ompl/ClearanceMotionValidator.h"

#include <ompl/base/SpaceInformation.h>

#include "ompl_hnt/ompl/SceneSpace.h"

namespace ompl_hnt
{
    ClearanceMotionValidator::ClearanceMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                                       std::shared_ptr<const Scene> scene, double tolerance)
        : ompl::base::MotionValidator(si), scene_(std::move(scene)), tolerance_(tolerance)
    {
    }

    bool ClearanceMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const
    {
        const ompl::base::StateSpace& space = *si_->getStateSpace();
        const bool ok =
            scene_->isSegmentValid(stateToVector(space, s1), stateToVector(space, s2), tolerance_);
        ok ? ++valid_ : ++invalid_;
        return ok;
    }

    bool ClearanceMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                               std::pair<ompl::base::State*, double>& lastValid) const
    {
        const ompl::base::StateSpace& space = *si_->getStateSpace();
        const double fraction =
            scene_->segmentValidFraction(stateToVector(space, s1), stateToVector(space, s2), tolerance_);
        if (fraction >= 1.0)
        {
            ++valid_;
            return true;
        }
        ++invalid_;
        // The exact check's fraction ends at the blocking point: back off so the reported state is strictly
        // valid. The discrete one's is the last valid state, as OMPL's DiscreteMotionValidator reports it.
        lastValid.second = scene_->motionCheck().isDiscrete() ? fraction : std::max(0.0, fraction - 1e-9);
        if (lastValid.first)
            si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        return false;
    }
}  // namespace ompl_hnt
