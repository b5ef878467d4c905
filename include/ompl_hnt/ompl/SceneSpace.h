#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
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

    /** \brief Adds \e path to \e data as a chain: a start vertex, the states between, a goal vertex. */
    void addPathToPlannerData(const ompl::geometric::PathGeometric& path, ompl::base::PlannerData& data);

    /** \brief Adds \e path to \e planner's problem as its solution: exact when \e mayBeExact and the path's
        last state satisfies the goal, else approximate with that state's distance to the goal. */
    ompl::base::PlannerStatus addSolution(const ompl::base::Planner& planner,
                                          const std::shared_ptr<ompl::geometric::PathGeometric>& path,
                                          bool mayBeExact = true);
}  // namespace ompl_hnt
