#pragma once

#include <cstddef>
#include <vector>

namespace ompl_hnt
{
    /** \brief Disjoint sets over 0 .. n-1 with path halving. */
    class UnionFind
    {
      public:
        explicit UnionFind(std::size_t n);
        /** \brief The representative of \e i's set. */
        std::size_t find(std::size_t i);
        /** \brief Merges the sets of \e a and \e b. */
        void join(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

      private:
        std::vector<std::size_t> parent_;
    };
}  // namespace ompl_hnt
