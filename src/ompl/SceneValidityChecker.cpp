#include "ompl_hnt/ompl/SceneValidityChecker.h"

#include "ompl_hnt/ompl/SceneSpace.h"

namespace ompl_hnt
{
    SceneValidityChecker::SceneValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                               std::shared_ptr<const Scene> scene)
        : ompl::base::StateValidityChecker(si), scene_(std::move(scene))
    {
        specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
    }

    Eigen::VectorXd SceneValidityChecker::toVector(const ompl::base::State* state) const
    {
        return stateToVector(*si_->getStateSpace(), state);
    }

    bool SceneValidityChecker::isValid(const ompl::base::State* state) const
    {
        return scene_->isValid(toVector(state));
    }

    bool SceneValidityChecker::isValid(const ompl::base::State* state, double& dist) const
    {
        const Eigen::VectorXd q = toVector(state);
        dist = scene_->clearance(q);
        return q.allFinite() && scene_->bounds().contains(q) && dist > 0.0;
    }

    double SceneValidityChecker::clearance(const ompl::base::State* state) const
    {
        return scene_->clearance(toVector(state));
    }
}  // namespace ompl_hnt
