#pragma once

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "BenchRun.h"
#include "ompl_hnt/scene/Query.h"
#include "ompl_hnt/scene/Scene.h"

// What bench reports beyond each planner's summary: the hard queries, the paths' picture, the table.
namespace ompl_hnt::cli
{
    /** The queries whose FMM path is at least 1.5 times the straight line (none without FMM). */
    std::vector<std::size_t> hardQueries(const std::vector<Query>& queries,
                                         const std::vector<RunOutcome>* fmm);

    // The paper's Figure 3: every planner's path for one query over the speed field, with a legend.
    void drawQueryPaths(const std::string& png, const std::shared_ptr<const Scene>& scene,
                        const std::vector<std::string>& names, const std::vector<Path>& paths,
                        const Query& query, std::size_t index);

    /** \brief The plain-text table of bench's JSON \e out, one row per planner of \e names. */
    void printTable(const nlohmann::json& out, const std::vector<std::string>& names);
}  // namespace ompl_hnt::cli
