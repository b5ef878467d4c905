#pragma once

// Library-internal: a bounding-volume hierarchy of axis-aligned boxes over numbered items (a mesh's
// triangles, a world's obstacles), for nearest-item searches that visit only the boxes nearer than the best
// item found so far.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace ompl_hnt
{
    class BoxHierarchy
    {
      public:
        /** \brief The hierarchy of items whose boxes are \e boxes (item i: boxes[i]), split at the median
            centre along the longest side until at most \e leafItems remain. */
        explicit BoxHierarchy(const std::vector<Eigen::AlignedBox3d>& boxes, int leafItems = 4);

        /** \brief The box that holds every item (empty without items). */
        const Eigen::AlignedBox3d& box() const { return nodes_.front().box; }

        /** \brief The item nearest to \e p by \e distance2(item, best2), the item's squared distance to \e p
            (any value of at least \e best2 when it is not nearer than that), which must be no less than the
            squared distance of its box; the item is taken exactly when that value is below the \e best2
            passed with it. \e best2 enters as the squared bound and leaves as the nearest
            item's squared distance; returns that item, or -1 when none is nearer than the bound. */
        template <typename SquaredDistance>
        int nearest(const Eigen::Vector3d& p, double& best2, const SquaredDistance& distance2) const
        {
            int found = -1;
            if (items_.empty() || !(box().squaredExteriorDistance(p) < best2))
                return found;
            std::array<int, 64> stack;  // depth of a median split: log2 of the items, far below 64
            int top = 0;
            stack[top++] = 0;
            while (top > 0)
            {
                const int index = stack[--top];
                const Node& node = nodes_[static_cast<std::size_t>(index)];
                if (!(node.box.squaredExteriorDistance(p) < best2))
                    continue;
                if (node.right < 0)
                {
                    for (int i = node.first; i < node.first + node.count; ++i)
                    {
                        const int item = items_[static_cast<std::size_t>(i)];
                        const double d2 = distance2(item, best2);
                        if (d2 < best2)
                        {
                            best2 = d2;
                            found = item;
                        }
                    }
                    continue;
                }
                // The nearer child last, so that it is searched first.
                const int left = index + 1;
                const bool leftNearer =
                    nodes_[static_cast<std::size_t>(left)].box.squaredExteriorDistance(p) <
                    nodes_[static_cast<std::size_t>(node.right)].box.squaredExteriorDistance(p);
                stack[top++] = leftNearer ? node.right : left;
                stack[top++] = leftNearer ? left : node.right;
            }
            return found;
        }

      private:
        struct Node
        {
            Eigen::AlignedBox3d box;
            int first = 0, count = 0;  ///< a leaf's items, in items_
            int right = -1;            ///< an inner node: its second child (the first follows it)
        };

        int build(const std::vector<Eigen::AlignedBox3d>& boxes, int first, int count, int leafItems);

        std::vector<int> items_;  ///< the items in leaf order
        std::vector<Node> nodes_;
    };
}  // namespace ompl_hnt
