#pragma once

#include <memory>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

namespace ompl_hnt
{
    /** The complete fallback of guided and field inference: OMPL's RRT-Connect from \e problem's start states
        to its goal on the user's SpaceInformation (their sampler within the bounds, their checker and motion
        validator) until \e ptc, on a problem of its own (\e problem gets no solution from it), its path's
        vertices reduced. Null when it found none. */
    std::shared_ptr<ompl::geometric::PathGeometric> sampleFallbackPath(
        const ompl::base::SpaceInformationPtr& si, const ompl::base::ProblemDefinition& problem,
        const ompl::base::PlannerTerminationCondition& ptc);
}  // namespace ompl_hnt
