#pragma once

// What the roadmap's builder, queries and file share: the Boost.Graph copy of the edges and the sphere
// index's grid. Library-internal.

#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <cstddef>

#include "ompl_hnt/roadmap/SphereRoadmap.h"

namespace ompl_hnt
{
    struct SphereRoadmap::Graph
    {
        struct Weight
        {
            double time;
        };
        using Csr = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Weight>;
        Csr csr;
    };

    /** Cells per axis of the sphere index: fine in 2D, coarse above. */
    inline int sphereIndexCells(std::size_t dimension)
    {
        return dimension == 2 ? 256 : 64;
    }
}  // namespace ompl_hnt
