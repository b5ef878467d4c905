#pragma once

#include <cstdint>
#include <vector>

namespace ompl_hnt
{
    /** \brief Disjoint sets over 0 .. n-1 with path halving. */
    class UnionFind
    {
      public:
        explicit UnionFind(std::size_t n);
        std::size_t find(std::size_t i);
        void join(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

      private:
        std::vector<std::size_t> parent_;
    };

    /** \brief Number of connected components of the free cells of an n-dimensional lattice, neighbours
        sharing a face (axis 0 varies fastest in \e free). */
    int countConnectedComponents(const std::vector<int>& counts, const std::vector<std::uint8_t>& free);
}  // namespace ompl_hnt
