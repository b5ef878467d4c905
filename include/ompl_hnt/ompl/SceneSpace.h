#pragma once

#include <ompl/base/SpaceInformation.h>
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ompl_hnt/geometry/Scene.h"

namespace ompl_hnt
{
    /** \brief A ready SpaceInformation for a scene: a RealVectorStateSpace with the scene's bounds, a
        SceneValidityChecker and a ClearanceMotionValidator (exact), set up. */
    ompl::base::SpaceInformationPtr makeSpaceInformation(std::shared_ptr<const Scene> scene);

    /** \brief Copies a RealVectorStateSpace state into a vector of \e dimension coordinates. */
    Eigen::VectorXd stateToVector(const ompl::base::State* state, std::size_t dimension);

    /** \brief Copies \e q into a RealVectorStateSpace state. */
    void vectorToState(const Eigen::Ref<const Eigen::VectorXd>& q, ompl::base::State* state);

    /** \brief Throws ArgumentError unless \e si's space is a RealVectorStateSpace of the scene's dimension
        whose bounds match the scene's (to 1e-9 of its size). \e who names the caller in the message. */
    void checkSpaceMatchesScene(const ompl::base::SpaceInformation& si, const Scene& scene,
                                const std::string& who);
}  // namespace ompl_hnt
