#include "geometry/BoxHierarchy.h"

#include <algorithm>
#include <numeric>

namespace ompl_hnt
{
    BoxHierarchy::BoxHierarchy(const std::vector<Eigen::AlignedBox3d>& boxes, int leafItems)
        : items_(boxes.size())
    {
        std::iota(items_.begin(), items_.end(), 0);
        nodes_.reserve(2 * boxes.size() / static_cast<std::size_t>(std::max(1, leafItems)) + 1);
        build(boxes, 0, static_cast<int>(items_.size()), std::max(1, leafItems));
    }

    int BoxHierarchy::build(const std::vector<Eigen::AlignedBox3d>& boxes, int first, int count,
                            int leafItems)
    {
        const int index = static_cast<int>(nodes_.size());
        nodes_.emplace_back();
        Eigen::AlignedBox3d box, centres;
        for (int i = first; i < first + count; ++i)
        {
            const Eigen::AlignedBox3d& b =
                boxes[static_cast<std::size_t>(items_[static_cast<std::size_t>(i)])];
            box.extend(b);
            centres.extend(b.center());
        }
        nodes_[static_cast<std::size_t>(index)].box = box;
        if (count <= leafItems)
        {
            nodes_[static_cast<std::size_t>(index)].first = first;
            nodes_[static_cast<std::size_t>(index)].count = count;
            return index;
        }
        // Halve the items at the median centre along the longest side of the centres' box.
        Eigen::Index axis;
        centres.sizes().maxCoeff(&axis);
        const int half = count / 2;
        std::nth_element(items_.begin() + first, items_.begin() + first + half,
                         items_.begin() + first + count,
                         [&](int u, int v)
                         {
                             return boxes[static_cast<std::size_t>(u)].center()[axis] <
                                    boxes[static_cast<std::size_t>(v)].center()[axis];
                         });
        build(boxes, first, half, leafItems);
        const int right = build(boxes, first + half, count - half, leafItems);
        nodes_[static_cast<std::size_t>(index)].right = right;
        return index;
    }
}  // namespace ompl_hnt
