#pragma once

#include <cstdint>
#include <vector>

namespace ompl_hnt
{
    /** \brief Number of connected components of the free cells of an n-dimensional lattice, neighbours
        sharing a face (axis 0 varies fastest in \e free). */
    int countConnectedComponents(const std::vector<int>& counts, const std::vector<std::uint8_t>& free);

    /** \brief The component of every cell of the lattice (as countConnectedComponents() joins them):
        0, 1, ... in order of each component's first cell, -1 for a cell that is not free. */
    std::vector<int> labelConnectedComponents(const std::vector<int>& counts,
                                              const std::vector<std::uint8_t>& free);
}  // namespace ompl_hnt
