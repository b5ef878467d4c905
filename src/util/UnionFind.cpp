#include "ompl_hnt/util/UnionFind.h"

#include <numeric>

namespace ompl_hnt
{
    UnionFind::UnionFind(std::size_t n) : parent_(n)
    {
        std::iota(parent_.begin(), parent_.end(), std::size_t{0});
    }

    std::size_t UnionFind::find(std::size_t i)
    {
        while (parent_[i] != i)
            i = parent_[i] = parent_[parent_[i]];
        return i;
    }
}  // namespace ompl_hnt
