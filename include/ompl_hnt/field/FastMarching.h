#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <vector>

#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/geometry/RegularGrid.h"

namespace ompl_hnt
{
    /** \brief Travel times from one source on a RegularGrid, with multilinear queries. Blocked or
        unreached nodes hold +inf and are left out of the interpolation. */
    class TimeGrid
    {
      public:
        TimeGrid(RegularGrid grid, std::vector<double> times, Eigen::VectorXd source);

        const RegularGrid& grid() const { return grid_; }
        const std::vector<double>& times() const { return times_; }
        const Eigen::VectorXd& source() const { return source_; }

        /** \brief T(q), interpolated over the finite corners around q; +inf when none is finite. */
        double time(const Eigen::Ref<const Eigen::VectorXd>& q) const;

        /** \brief grad T(q), interpolated from node gradients (central differences, one-sided next to
            blocked nodes); zero where T is unknown. */
        Eigen::VectorXd gradient(const Eigen::Ref<const Eigen::VectorXd>& q) const;

      private:
        Eigen::VectorXd nodeGradient(std::size_t index) const;

        RegularGrid grid_;
        std::vector<double> times_;
        Eigen::VectorXd source_;
    };

    /** \brief Fast marching for the Eikonal equation |grad T| = 1 / S on a regular grid: second-order
        upwind differences where two known neighbours line up, first-order otherwise. The ground truth
        for field accuracy and the engine of the FMM planner. */
    class FastMarching
    {
      public:
        /** \brief \e speed per grid node, > 0 where free and 0 where blocked. */
        FastMarching(RegularGrid grid, std::vector<double> speed);

        /** \brief Samples \e field on a grid of \e resolution cells along the longest side. */
        FastMarching(const SpeedField& field, int resolution);

        const RegularGrid& grid() const { return grid_; }
        const std::vector<double>& speed() const { return speed_; }

        /** \brief Times from \e source. The free corners of the source's cell start from the straight-line
            time. Throws ArgumentError when the source is outside the grid or has no free node near it.
            Returns nothing when \e stop (polled every few thousand nodes) asks to stop. */
        std::optional<TimeGrid> solve(const Eigen::Ref<const Eigen::VectorXd>& source,
                                      const std::function<bool()>& stop = {}) const;

      private:
        double update(std::size_t index, const std::vector<double>& times,
                      const std::vector<std::uint8_t>& known) const;

        RegularGrid grid_;
        std::vector<double> speed_;
    };

    /** \brief A grid fine enough for ground truth: for a map, a whole number of nodes per cell giving at
        least 256 along the longest side (so nodes never straddle a cell edge); otherwise 256 in 2D and
        64 in 3D. */
    int defaultFmmResolution(const Scene& scene);
}  // namespace ompl_hnt
