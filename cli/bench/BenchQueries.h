#pragma once

#include <memory>
#include <vector>

#include "BenchOptions.h"
#include "ompl_hnt/scene/Query.h"
#include "ompl_hnt/scene/Scene.h"

// Which queries bench plans: request files, random queries, and what was left out.
namespace ompl_hnt::cli
{
    /** Which queries a run plans: the --request files first (those valid in the scene, with
        --skip-invalid-requests), then random ones up to --queries. */
    struct QuerySet
    {
        std::vector<Query> queries;
        std::size_t requests = 0;                 ///< from request files
        std::size_t validRequests = 0;            ///< request files whose start and goal are free here
        std::size_t invalidRequests = 0;          ///< request files left out: start or goal not free here
        std::size_t redrawnAcrossComponents = 0;  ///< random pairs drawn again: ends no path joins
        std::size_t roadmapSplit =
            0;                      ///< random queries whose ends the roadmap does not join in one component
        std::size_t tooDirect = 0;  ///< random pairs drawn again: a detour below --min-detour
    };

    /** The queries: the --request files (with --queries the first of them), topped up (or, without
        them, made up) with random ones whose ends a path joins to --queries: by the free space's own
        pieces where they are computed (FreeSpaceComponents), else by a sampling search. */
    QuerySet benchQueries(const BenchOptions& o, const std::shared_ptr<const Scene>& scene);
}  // namespace ompl_hnt::cli
