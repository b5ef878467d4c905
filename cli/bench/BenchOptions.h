#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "CommonOptions.h"
#include "PlannerFactory.h"
#include "ompl_hnt/ompl/TravelTimeObjective.h"

namespace ompl_hnt::cli
{
    /** \brief What `ompl-hnt bench` was asked to do: its options as parsed. */
    struct BenchOptions
    {
        std::string scene, log, pathsPng;
        RobotArguments robot;
        std::string motionCheck = "exact";
        PlannerSources sources;
        std::vector<std::string> requests;  // motion-plan request files, before any random queries
        bool topUp = false;                 // --queries given beside --request: random ones up to it
        bool skipInvalidRequests = false;
        std::vector<std::string> batched;  // HNTFields planners also run in one planBatch (empty: all)
        std::vector<std::string> planners{
            "HNTFields", "HNTFields-field", "HNTFields-mpc", "HNTFields-gradient", "RRTConnect", "LazyPRM",
            "FMM"};
        int queries = 100;
        double minDetour = 1.0;  // random queries' least detour (queryDetour()); 1: any
        double timeLimit = 10.0;
        std::uint64_t seed = 1;
        double heuristicScale = TravelTimeObjective::kDefaultFieldScale;
        bool json = false;
    };
}  // namespace ompl_hnt::cli
