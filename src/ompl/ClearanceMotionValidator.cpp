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

    double ClearanceMotionValidator::validFraction(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
    {
        const double length = (b - a).norm();
        double s = 0.0;  // arc length reached so far; everything before it is free
        while (true)
        {
            const Eigen::VectorXd q = length > 0 ? Eigen::VectorXd(a + (s / length) * (b - a)) : a;
            if (!scene_->bounds().contains(q))
                return length > 0 ? s / length : 0.0;
            const double radius = scene_->robot().freeRadius(scene_->clearance(q));
            if (radius < tolerance_)
                return length > 0 ? s / length : 0.0;
            if (s + radius >= length)
                return 1.0;
            s += radius;
        }
    }

    bool ClearanceMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const
    {
        const std::size_t d = scene_->dimension();
        const bool ok = validFraction(stateToVector(s1, d), stateToVector(s2, d)) >= 1.0;
        ok ? ++valid_ : ++invalid_;
        return ok;
    }

    bool ClearanceMotionValidator::checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                                               std::pair<ompl::base::State*, double>& lastValid) const
    {
        const std::size_t d = scene_->dimension();
        const double fraction = validFraction(stateToVector(s1, d), stateToVector(s2, d));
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
