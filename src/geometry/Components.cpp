#include "ompl_hnt/geometry/Components.h"

#include <numeric>

namespace ompl_hnt
{
    int countConnectedComponents(const std::vector<int>& counts, const std::vector<std::uint8_t>& free)
    {
        std::vector<std::size_t> parent(free.size());
        std::iota(parent.begin(), parent.end(), std::size_t{0});
        auto find = [&](std::size_t i)
        {
            while (parent[i] != i)
                i = parent[i] = parent[parent[i]];
            return i;
        };
        std::size_t stride = 1;
        for (int count : counts)
        {
            for (std::size_t i = 0; i < free.size(); ++i)
            {
                const bool hasNext =
                    (i / stride) % static_cast<std::size_t>(count) + 1 < static_cast<std::size_t>(count);
                if (free[i] && hasNext && free[i + stride])
                    parent[find(i)] = find(i + stride);
            }
            stride *= static_cast<std::size_t>(count);
        }
        int components = 0;
        for (std::size_t i = 0; i < free.size(); ++i)
            components += free[i] && find(i) == i;
        return components;
    }
}  // namespace ompl_hnt
