#include "ompl_hnt/geometry/Components.h"

#include "ompl_hnt/util/UnionFind.h"

namespace ompl_hnt
{
    int countConnectedComponents(const std::vector<int>& counts, const std::vector<std::uint8_t>& free)
    {
        UnionFind sets(free.size());
        std::size_t stride = 1;
        for (int count : counts)
        {
            for (std::size_t i = 0; i < free.size(); ++i)
            {
                const bool hasNext =
                    (i / stride) % static_cast<std::size_t>(count) + 1 < static_cast<std::size_t>(count);
                if (free[i] && hasNext && free[i + stride])
                    sets.join(i, i + stride);
            }
            stride *= static_cast<std::size_t>(count);
        }
        int components = 0;
        for (std::size_t i = 0; i < free.size(); ++i)
            components += free[i] && sets.find(i) == i;
        return components;
    }
}  // namespace ompl_hnt
