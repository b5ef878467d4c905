#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "ompl_hnt/geometry/Bounds.h"

namespace ompl_hnt
{
    /** \brief Which balls contain a point: a uniform grid over (at most the first three axes of) the bounds
        whose cells list every ball whose bounding box touches them. Inserting a ball of radius r costs
        (2r / cell)^min(d,3) cells. */
    class SphereIndex
    {
      public:
        /** \brief \e cellsPerSide cells along the longest side of \e bounds. */
        SphereIndex(const Bounds& bounds, int cellsPerSide);

        void insert(std::uint32_t id, const Eigen::Ref<const Eigen::VectorXd>& center, double radius);

        /** \brief Calls f(id) for every inserted ball that contains \e q (none when q is outside the bounds).
         */
        template <typename F>
        void forEachContaining(const Eigen::Ref<const Eigen::VectorXd>& q, F&& f) const
        {
            const long cell = cellOf(q);
            if (cell < 0)
                return;
            for (std::uint32_t id : cells_[static_cast<std::size_t>(cell)])
                if ((q - centers_.col(id)).squaredNorm() < radii_[id] * radii_[id])
                    f(id);
        }

        bool contains(const Eigen::Ref<const Eigen::VectorXd>& q) const;
        int countContaining(const Eigen::Ref<const Eigen::VectorXd>& q) const;

      private:
        long cellOf(const Eigen::Ref<const Eigen::VectorXd>& q) const;

        Bounds bounds_;
        double cell_;
        std::vector<long> counts_;
        std::vector<std::vector<std::uint32_t>> cells_;
        Eigen::MatrixXd centers_;  // grows with insert(); column id is ball id
        std::vector<double> radii_;
    };
}  // namespace ompl_hnt
