#include "ompl_hnt/geometry/Components.h"

#include <algorithm>

#include "ompl_hnt/util/UnionFind.h"

namespace ompl_hnt
{
    std::vector<int> labelConnectedComponents(const std::vector<int>& counts,
                                              const std::vector<std::uint8_t>& free)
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
        std::vector<int> labels(free.size(), -1);
        int components = 0;
        for (std::size_t i = 0; i < free.size(); ++i)
            if (free[i])
            {
                const std::size_t root = sets.find(i);
                if (labels[root] < 0)
                    labels[root] = components++;
                labels[i] = labels[root];
            }
        return labels;
    }

    int countConnectedComponents(const std::vector<int>& counts, const std::vector<std::uint8_t>& free)
    {
        const std::vector<int> labels = labelConnectedComponents(counts, free);
        return labels.empty() ? 0 : *std::max_element(labels.begin(), labels.end()) + 1;
    }
}  // namespace ompl_hnt
