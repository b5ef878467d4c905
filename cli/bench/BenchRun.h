#pragma once

#include <ompl/base/Planner.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "BenchOptions.h"
#include "PathRecheck.h"
#include "RunSummary.h"
#include "ompl_hnt/ompl/HNTFields.h"

// Running bench's planners: every planner on every query in one ompl::tools::Benchmark, and the batched run.
namespace ompl_hnt::cli
{
    namespace ob = ompl::base;

    using Path = std::vector<Eigen::VectorXd>;

    /** What Benchmark ran: outcomes[planner][query] from its recorded experiment data, and with --paths-png
        every path (for the picture; empty otherwise). */
    struct BenchRuns
    {
        std::vector<std::vector<RunOutcome>> outcomes;
        std::vector<std::vector<Path>> paths;
    };

    /** Runs every planner on every query in one ompl::tools::Benchmark: run j of each planner is query j.
        Besides OMPL's properties each run records its query, cost, first solution and the reference
        check of its path. */
    BenchRuns runPlanners(const BenchOptions& o, const std::shared_ptr<const Scene>& scene,
                          const ob::SpaceInformationPtr& si, const std::vector<std::string>& names,
                          const std::vector<ob::PlannerPtr>& planners, const std::vector<Query>& queries,
                          const PathRecheck& recheck);

    /** The same queries in one batched call to an HNTFields planner: the amortised cost per query. */
    void addBatchedRun(nlohmann::json& j, HNTFields& hnt, const std::vector<Query>& queries,
                       double timeLimit);
}  // namespace ompl_hnt::cli
