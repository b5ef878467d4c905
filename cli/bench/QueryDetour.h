#pragma once

#include "ompl_hnt/inference/FieldInference.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt::cli
{
    /** \brief How far a query's way round is against its straight line, in any dimension: the length of the
        roadmap's route from start to goal (through the node centres), shortcut greedily by free straight
        segments of \e scene, over the straight line's length (1 when the straight line is free). Throws
        ArgumentError as SphereRoadmap::route() does. */
    double queryDetour(const Scene& scene, const SphereRoadmap& roadmap, const Query& query);
}  // namespace ompl_hnt::cli
