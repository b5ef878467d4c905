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
        const bool ok = scene_->segmentValidFraction(stateToVector(space, s1), stateToVector(space, s2),
                                                     tolerance_) >= 1.0;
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
        // Back off from the blocking point so the reported state is strictly valid.
        lastValid.second = std::max(0.0, fraction - 1e-9);
        if (lastValid.first)
            si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        return false;
    }
}  // namespace ompl_hnt
