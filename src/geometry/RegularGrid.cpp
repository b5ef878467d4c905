#include "ompl_hnt/geometry/RegularGrid.h"

#include <algorithm>
#include <cmath>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    RegularGrid::RegularGrid(const Bounds& bounds, int resolution) : bounds_(bounds)
    {
        const std::size_t d = bounds.dimension();
        if (d < 1 || d > 3)
            throw ArgumentError("grid: dimension must be 1 to 3, not " + std::to_string(d));
        if (resolution < 2)
            throw ArgumentError("grid: resolution must be >= 2, not " + std::to_string(resolution));
        const double cell = bounds.maxExtent() / resolution;
        spacing_.resize(static_cast<Eigen::Index>(d));
        size_ = 1;
        for (std::size_t a = 0; a < d; ++a)
        {
            const double extent = bounds.extents()[static_cast<Eigen::Index>(a)];
            const int n = std::max(2, static_cast<int>(std::lround(extent / cell)));
            counts_.push_back(n);
            strides_.push_back(size_);
            spacing_[static_cast<Eigen::Index>(a)] = extent / n;
            size_ *= static_cast<std::size_t>(n);
            if (size_ > (std::size_t{1} << 26))
                throw ArgumentError("grid: resolution " + std::to_string(resolution) +
                                    " gives over 64 M nodes");
        }
    }

    Eigen::VectorXd RegularGrid::position(std::size_t index) const
    {
        Eigen::VectorXd p(static_cast<Eigen::Index>(dimension()));
        for (std::size_t a = 0; a < dimension(); ++a)
        {
            const auto i = static_cast<Eigen::Index>(a);
            p[i] = bounds_.lo()[i] + (coordinate(index, a) + 0.5) * spacing_[i];
        }
        return p;
    }

    Eigen::VectorXd RegularGrid::latticeCoordinates(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        Eigen::VectorXd u = (q - bounds_.lo()).cwiseQuotient(spacing_).array() - 0.5;
        for (std::size_t a = 0; a < dimension(); ++a)
        {
            const auto i = static_cast<Eigen::Index>(a);
            u[i] = std::clamp(u[i], 0.0, static_cast<double>(counts_[a] - 1));
        }
        return u;
    }

    std::size_t RegularGrid::nearestNode(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        const Eigen::VectorXd u = latticeCoordinates(q);
        std::size_t index = 0;
        for (std::size_t a = 0; a < dimension(); ++a)
            index += static_cast<std::size_t>(std::lround(u[static_cast<Eigen::Index>(a)])) * strides_[a];
        return index;
    }
}  // namespace ompl_hnt
