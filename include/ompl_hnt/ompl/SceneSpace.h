#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>
#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief A ready SpaceInformation for a scene: a RealVectorStateSpace with the scene's bounds, a
        SceneValidityChecker and a ClearanceMotionValidator, which checks motions as the scene's
        MotionCheck says (exact, or OMPL's discrete states at the check's resolution, in batches); set up. */
    ompl::base::SpaceInformationPtr makeSpaceInformation(std::shared_ptr<const Scene> scene);

    /** \brief Copies a RealVectorStateSpace state into a vector of \e dimension coordinates. */
    Eigen::VectorXd stateToVector(const ompl::base::State* state, std::size_t dimension);

    /** \brief Copies \e q into a RealVectorStateSpace state. */
    void vectorToState(const Eigen::Ref<const Eigen::VectorXd>& q, ompl::base::State* state);

    /** \brief The real coordinates of a state of \e space, in copyToReals() order (any space whose
        coordinates are real values: real-vector spaces and compounds of them). */
    Eigen::VectorXd stateToVector(const ompl::base::StateSpace& space, const ompl::base::State* state);

    /** \brief Sets the real coordinates of a state of \e space from \e q (copyFromReals() order). */
    void vectorToState(const ompl::base::StateSpace& space, const Eigen::Ref<const Eigen::VectorXd>& q,
                       ompl::base::State* state);

    /** \brief The coordinate bounds of a RealVectorStateSpace, or of a CompoundStateSpace whose subspaces
        are (recursively) such spaces, in copyToReals() order: the spaces whose states are plain vectors of
        bounded coordinates, as MoveIt's joint-group spaces of revolute and prismatic joints are. Throws
        ArgumentError naming \e who and the first subspace of another type (SE2, SO3, ...). */
    Bounds realVectorBounds(const ompl::base::StateSpace& space, const std::string& who);

    /** \brief Throws ArgumentError naming \e who unless \e space's coordinates are real values
        (realVectorBounds) with the dimension and bounds of \e expected (to 1e-9 of its size); \e what names
        the owner of \e expected in the message ("scene", "model"). */
    void checkSpaceBounds(const ompl::base::StateSpace& space, const Bounds& expected, const std::string& who,
                          const std::string& what);

    /** \brief checkSpaceBounds() against the scene's bounds. */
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
