#pragma once

#include <string>
#include <vector>

#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/render/Picture.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"

namespace ompl_hnt
{
    /** \brief A picture of the speed field S* over the scene's x-y window (for a 3D scene, its slice at
        height \e z): viridis where free, dark grey in collision. */
    std::unique_ptr<Picture> drawSpeedField(const SpeedField& field, double z = 0.0, int maxPixels = 800);

    /** \brief Adds iso-lines of a time field (same slice) and marks its source. */
    void drawTimeContours(Picture& picture, const TimeGrid& times, double z = 0.0, int levels = 24);

    /** \brief Adds a path (its x-y projection) with its start and end marked, and named "start" and "goal"
        when \e labelEnds. */
    void drawPath(Picture& picture, const std::vector<Eigen::VectorXd>& path, const Colour& colour,
                  bool labelEnds = false);

    /** \brief Adds a roadmap's spheres (outlines) and edges (x-y projections). */
    void drawRoadmap(Picture& picture, const SphereRoadmap& roadmap);

    /** \brief \e q2 lifted to the scene's dimension: (x, y) in 2D, (x, y, z) in 3D. */
    Eigen::VectorXd liftToScene(const Eigen::Vector2d& q2, std::size_t dimension, double z);

    /** \brief The paper's Figure 2 for one goal: the learned field's speed 1/|grad T| and T contours (left)
        beside S* and FMM's T (right), on the x-y window (the slice at the goal's height in 3D). */
    std::unique_ptr<Picture> drawLearnedBesideFmm(const TimeField& field, const SpeedField& speed,
                                                  const Eigen::VectorXd& goal, int resolution = 256);
}  // namespace ompl_hnt
