#pragma once

#include <Eigen/Core>
#include <cmath>

#include "ompl_hnt/geometry/Bounds.h"
#include "ompl_hnt/util/Random.h"

// Uniform draws in a ball of the configuration space, for the pairs and a repair's draws where the edit is.
namespace ompl_hnt
{
    /** Uniform in the ball, redrawn while outside the bounds (balls are free of obstacles, not of the walls
        of the box); the centre after 64 draws outside. */
    inline Eigen::VectorXd sampleBall(const Eigen::VectorXd& center, double radius, const Bounds& bounds,
                                      SplitMix64& rng)
    {
        const auto d = center.size();
        for (int attempt = 0; attempt < 64; ++attempt)
        {
            Eigen::VectorXd dir(d);
            for (Eigen::Index k = 0; k < d; ++k)
                dir[k] = rng.normal();
            const double norm = dir.norm();
            if (norm == 0)
                continue;
            const Eigen::VectorXd q =
                center + dir * (radius * std::pow(rng.uniform(), 1.0 / static_cast<double>(d)) / norm);
            if (bounds.contains(q))
                return q;
        }
        return center;
    }
}  // namespace ompl_hnt
