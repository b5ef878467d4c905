#pragma once

#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief How much of a scene is free and in how many pieces. */
    struct SceneStatistics
    {
        double freeFraction = 0.0;  ///< share of the bounds' volume that is valid
        int components = 0;         ///< connected components of the free space; -1: not computed (above 3D)
        int resolution = 0;         ///< grid cells along the longest side used; 0 = exact from map cells
        int samples = 0;            ///< uniform draws used instead of a grid (above 3D)
    };

    /** \brief For a map scene with a point robot of radius 0, exact from its cells. Otherwise from the
        validity of the nodes of a RegularGrid with \e resolution cells along the longest side (0: 512 in
        2D, 96 in 3D), nodes sharing a face joined: a wall thinner than a grid cell may then be missed.
        Above three dimensions (arms): the free share of 20000 uniform draws, components not computed. */
    SceneStatistics computeSceneStatistics(const Scene& scene, int resolution = 0);
}  // namespace ompl_hnt
