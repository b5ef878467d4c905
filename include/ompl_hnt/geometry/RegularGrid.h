#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <vector>

#include "ompl_hnt/geometry/Bounds.h"

namespace ompl_hnt
{
    /** \brief A regular lattice over a box: the bounds cut into cells of (nearly) equal side, one node at the
        centre of each cell. Axis 0 varies fastest in node indices. Used by FMM, statistics and pictures. */
    class RegularGrid
    {
      public:
        /** \brief \e resolution cells along the longest side; other axes get as many cells as keep them
            square (at least 2). Throws ArgumentError for resolution < 2 or grids over 64 M nodes. */
        RegularGrid(const Bounds& bounds, int resolution);

        std::size_t dimension() const { return counts_.size(); }
        const std::vector<int>& counts() const { return counts_; }
        const Eigen::VectorXd& spacing() const { return spacing_; }
        const Bounds& bounds() const { return bounds_; }
        std::size_t size() const { return size_; }
        /** \brief Distance between consecutive node indices along axis a. */
        std::size_t stride(std::size_t axis) const { return strides_[axis]; }

        Eigen::VectorXd position(std::size_t index) const;
        /** \brief Lattice coordinate of node \e index along axis \e a. */
        int coordinate(std::size_t index, std::size_t axis) const
        {
            return static_cast<int>((index / strides_[axis]) % static_cast<std::size_t>(counts_[axis]));
        }

        /** \brief Continuous lattice coordinates of q (node i sits at i), clamped to the node range. */
        Eigen::VectorXd latticeCoordinates(const Eigen::Ref<const Eigen::VectorXd>& q) const;

        /** \brief The node nearest to q (clamped into the grid). */
        std::size_t nearestNode(const Eigen::Ref<const Eigen::VectorXd>& q) const;

        /** \brief Calls f(index, weight) for the 2^d nodes around q with multilinear weights. */
        template <typename F>
        void forEachCorner(const Eigen::Ref<const Eigen::VectorXd>& q, F&& f) const;

        /** \brief Calls f(index) for every node of the 3^d block around node \e index except itself. */
        template <typename F>
        void forEachNeighbour(std::size_t index, F&& f) const;

      private:
        Bounds bounds_;
        std::vector<int> counts_;
        std::vector<std::size_t> strides_;
        Eigen::VectorXd spacing_;
        std::size_t size_ = 0;
    };

    template <typename F>
    void RegularGrid::forEachCorner(const Eigen::Ref<const Eigen::VectorXd>& q, F&& f) const
    {
        const Eigen::VectorXd u = latticeCoordinates(q);
        const std::size_t d = dimension();
        std::array<int, 3> base{};
        std::array<double, 3> frac{};
        for (std::size_t a = 0; a < d; ++a)
        {
            base[a] = std::min(static_cast<int>(u[static_cast<Eigen::Index>(a)]), counts_[a] - 2);
            frac[a] = u[static_cast<Eigen::Index>(a)] - base[a];
        }
        for (unsigned corner = 0; corner < (1u << d); ++corner)
        {
            double weight = 1.0;
            std::size_t index = 0;
            for (std::size_t a = 0; a < d; ++a)
            {
                const bool upper = (corner >> a) & 1u;
                weight *= upper ? frac[a] : 1.0 - frac[a];
                index += static_cast<std::size_t>(base[a] + upper) * strides_[a];
            }
            f(index, weight);
        }
    }

    template <typename F>
    void RegularGrid::forEachNeighbour(std::size_t index, F&& f) const
    {
        const std::size_t d = dimension();
        std::array<int, 3> offset{-1, -1, -1};
        while (true)
        {
            bool inside = true, self = true;
            std::ptrdiff_t j = static_cast<std::ptrdiff_t>(index);
            for (std::size_t a = 0; a < d; ++a)
            {
                const int c = coordinate(index, a) + offset[a];
                inside = inside && c >= 0 && c < counts_[a];
                self = self && offset[a] == 0;
                j += offset[a] * static_cast<std::ptrdiff_t>(strides_[a]);
            }
            if (inside && !self)
                f(static_cast<std::size_t>(j));
            std::size_t a = 0;
            while (a < d && ++offset[a] > 1)
                offset[a++] = -1;
            if (a == d)
                return;
        }
    }
}  // namespace ompl_hnt
