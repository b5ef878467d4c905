#pragma once

#include <CLI/CLI.hpp>

namespace ompl_hnt::cli
{
    /** \brief Throws ArgumentError when an output option (--out, --png, --arm-png, --log, --paths-png) names
       the same file as an input (the scene, --model, --roadmap, --robot, --srdf, --request, --extra-model,
       --from), or one of their companions (a model's roadmap beside it): writing it would destroy the input.
     */
    void refuseOutputsThatAreInputs(const CLI::App& cmd);
}  // namespace ompl_hnt::cli
