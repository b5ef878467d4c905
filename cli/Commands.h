#pragma once

#include <CLI/CLI.hpp>

// The subcommands of ompl-hnt, one file each.
namespace ompl_hnt::cli
{
    void addInfoCommand(CLI::App& app);
    void addFmmCommand(CLI::App& app);
    void addRoadmapCommand(CLI::App& app);
    void addTrainCommand(CLI::App& app);
    void addEvalCommand(CLI::App& app);
    void addRenderCommand(CLI::App& app);
    void addDemoCommand(CLI::App& app);
    void addPlanCommand(CLI::App& app);
    void addBenchCommand(CLI::App& app);
}  // namespace ompl_hnt::cli
