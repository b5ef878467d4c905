#pragma once

#include <memory>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <vector>

#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/scene/Query.h"

namespace ompl_hnt
{
    /** The complete fallback of guided and field inference: OMPL's RRT-Connect from \e problem's start states
        to its goal on the user's SpaceInformation (their sampler within the bounds, their checker and motion
        validator) until \e ptc, on a problem of its own (\e problem gets no solution from it), its path's
        vertices reduced. Null when it found none. */
    std::shared_ptr<ompl::geometric::PathGeometric> sampleFallbackPath(
        const ompl::base::SpaceInformationPtr& si, const ompl::base::ProblemDefinition& problem,
        const ompl::base::PlannerTerminationCondition& ptc);

    /** Whether \e roadmap joins the start and goal of one of \e queries to nodes of one component: where none
        is, guided and field inference have no route to follow and the fallback is the whole search. */
    bool roadmapJoinsAQuery(const SphereRoadmap& roadmap, const std::vector<Query>& queries);
}  // namespace ompl_hnt
