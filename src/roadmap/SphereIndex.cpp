#include "ompl_hnt/roadmap/SphereIndex.h"

#include <cmath>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    SphereIndex::SphereIndex(const Bounds& bounds, int cellsPerSide)
        : bounds_(bounds), cell_(bounds.maxExtent() / cellsPerSide)
    {
        // Only the first three axes are gridded; in higher dimensions the cells just hold more candidates.
        std::size_t total = 1;
        for (Eigen::Index a = 0; a < std::min<Eigen::Index>(bounds.extents().size(), 3); ++a)
        {
            counts_.push_back(std::max(1L, static_cast<long>(std::ceil(bounds.extents()[a] / cell_))));
            total *= static_cast<std::size_t>(counts_.back());
        }
        cells_.resize(total);
        centers_.resize(bounds.extents().size(), 0);
    }

    long SphereIndex::cellOf(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        long index = 0, stride = 1;
        for (std::size_t a = 0; a < counts_.size(); ++a)
        {
            const auto k = static_cast<Eigen::Index>(a);
            const long c = static_cast<long>(std::floor((q[k] - bounds_.lo()[k]) / cell_));
            if (c < 0 || c >= counts_[a])
                return -1;
            index += c * stride;
            stride *= counts_[a];
        }
        return index;
    }

    void SphereIndex::insert(std::uint32_t id, const Eigen::Ref<const Eigen::VectorXd>& center, double radius)
    {
        if (!(radius >= 0) || !std::isfinite(radius) || !center.allFinite())
            throw ArgumentError("sphere index: a sphere needs a finite centre and a finite radius >= 0");
        if (id >= radii_.size())
        {
            radii_.resize(id + 1, 0.0);
            centers_.conservativeResize(Eigen::NoChange, id + 1);
        }
        centers_.col(id) = center;
        radii_[id] = radius;
        const std::size_t d = counts_.size();
        std::vector<long> lo(d), hi(d), c(d);
        for (std::size_t a = 0; a < d; ++a)
        {
            const auto k = static_cast<Eigen::Index>(a);
            lo[a] =
                std::max(0L, static_cast<long>(std::floor((center[k] - radius - bounds_.lo()[k]) / cell_)));
            hi[a] = std::min(counts_[a] - 1,
                             static_cast<long>(std::floor((center[k] + radius - bounds_.lo()[k]) / cell_)));
            if (lo[a] > hi[a])
                return;
        }
        c = lo;
        while (true)
        {
            long index = 0, stride = 1;
            for (std::size_t a = 0; a < d; ++a)
            {
                index += c[a] * stride;
                stride *= counts_[a];
            }
            cells_[static_cast<std::size_t>(index)].push_back(id);
            std::size_t a = 0;
            while (a < d && ++c[a] > hi[a])
            {
                c[a] = lo[a];
                ++a;
            }
            if (a == d)
                return;
        }
    }

    bool SphereIndex::contains(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        bool found = false;
        forEachContaining(q, [&](std::uint32_t) { found = true; });
        return found;
    }

    int SphereIndex::countContaining(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        int n = 0;
        forEachContaining(q, [&](std::uint32_t) { ++n; });
        return n;
    }
}  // namespace ompl_hnt
