#include <cstdio>
#include <iostream>

#include "Commands.h"
#include "CommonOptions.h"
#include "JsonOutput.h"
#include "Measures.h"
#include "OutputFiles.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/scene/SceneStatistics.h"

namespace ompl_hnt::cli
{
    namespace
    {
        struct InfoOptions
        {
            std::string scene;
            RobotArguments robot;
            int resolution = 0;
            bool json = false;
            std::string out;
        };

        void runInfo(const InfoOptions& o)
        {
            const auto start = std::chrono::steady_clock::now();
            const auto scene = loadCliScene(o.scene, o.robot);
            if (!o.out.empty())
                saveSceneFile(*scene, o.out);
            const SceneStatistics stats = computeSceneStatistics(*scene, o.resolution);
            if (o.json)
            {
                nlohmann::json out{{"scene", scene->name()},
                                   {"dimension", scene->dimension()},
                                   {"bounds", boundsJson(*scene)},
                                   {"robot", scene->robot().description()},
                                   {"free_fraction", stats.freeFraction},
                                   {"obstacles", scene->obstacleCount()},
                                   {"components", stats.components},
                                   {"statistics_resolution", stats.resolution},
                                   {"statistics_samples", stats.samples},
                                   {"time_s", secondsSince(start)}};
                if (!o.out.empty())
                    out["out"] = o.out;
                std::cout << jsonText(out) << "\n";
                return;
            }
            std::printf("scene       %s\n", scene->name().c_str());
            std::printf("dimension   %zu\n", scene->dimension());
            std::printf("bounds     ");
            for (std::size_t i = 0; i < scene->dimension(); ++i)
                std::printf(" [%g, %g]", scene->bounds().lo()[static_cast<Eigen::Index>(i)],
                            scene->bounds().hi()[static_cast<Eigen::Index>(i)]);
            std::printf("\nrobot       %s\n", scene->robot().description().c_str());
            std::printf("obstacles   %zu%s\n", scene->obstacleCount(),
                        scene->occupancyGrid() ? " (merged rectangles of blocked cells)" : "");
            std::printf("free        %.2f %% (%s)\n", 100.0 * stats.freeFraction,
                        stats.samples      ? (std::to_string(stats.samples) + " uniform draws").c_str()
                        : stats.resolution ? ("grid " + std::to_string(stats.resolution)).c_str()
                                           : "exact, map cells");
            if (stats.components >= 0)
                std::printf("components  %d\n", stats.components);
            if (!o.out.empty())
                std::printf("written     %s (JSON scene file)\n", o.out.c_str());
        }
    }  // namespace

    void addInfoCommand(CLI::App& app)
    {
        auto options = std::make_shared<InfoOptions>();
        CLI::App* cmd =
            app.add_subcommand("info", "Describe a scene: dimension, bounds, free space, components");
        addSceneArgument(*cmd, options->scene);
        addRobotOptions(*cmd, options->robot);
        cmd->add_option("--resolution", options->resolution,
                        "Grid cells along the longest side for free space and components (0: exact for maps, "
                        "else 512 in 2D, 96 in 3D)")
            ->check(CLI::Range(0, 4096));
        cmd->add_flag("--json", options->json,
                      "Print JSON (keys: dimension, bounds, free_fraction, obstacles, "
                      "components)");
        cmd->add_option("--out", options->out,
                        "Also write the scene as a JSON scene file (a point robot among boxes, spheres and "
                        "cylinders: a generated scene, a map's merged rectangles) to edit it as text; it "
                        "loads into a scene of the same fingerprint, so train --from repairs a model for it");
        cmd->callback(
            [cmd, options]
            {
                refuseOutputsThatAreInputs(*cmd);
                runInfo(*options);
            });
    }
}  // namespace ompl_hnt::cli
