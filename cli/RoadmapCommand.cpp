#include <cstdio>
#include <iostream>

#include "Commands.h"
#include "CommonOptions.h"
#include "JsonOutput.h"
#include "OutputFiles.h"
#include "ompl_hnt/render/FieldPictures.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/util/Progress.h"

namespace ompl_hnt::cli
{
    namespace
    {
        constexpr std::size_t kCoverageSamples =
            10000;  ///< free states the printed coverage is estimated from

        struct RoadmapOptions
        {
            std::string scene, out, png;
            RobotArguments robot;
            std::string motionCheck = "exact";
            SphereRoadmapOptions build;
            bool json = false;
        };

        void runRoadmap(const RoadmapOptions& o)
        {
            const auto scene = loadCliScene(o.scene, o.robot, o.motionCheck);
            const auto field = std::make_shared<const SpeedField>(scene);
            std::shared_ptr<const SphereRoadmap> roadmap;
            {
                Progress progress("roadmap", o.build.maxNodes);
                roadmap = SphereRoadmap::build(field, o.build, &progress);
            }
            const SphereRoadmap::Coverage coverage = roadmap->coverage(kCoverageSamples);
            if (!o.out.empty())
                roadmap->save(o.out);
            if (!o.png.empty())
            {
                const double z = scene->dimension() == 3 ? scene->bounds().center()[2] : 0.0;
                auto picture = drawSpeedField(*field, z);
                drawRoadmap(*picture, *roadmap);
                picture->save(o.png);
            }
            const auto& s = roadmap->stats();
            if (o.json)
            {
                nlohmann::json out{{"scene", scene->name()},
                                   {"nodes", roadmap->size()},
                                   {"edges", roadmap->edges().size()},
                                   {"components", roadmap->componentCount()},
                                   {"coverage", coverage.fraction},
                                   {"coverage_free_draws", coverage.free},
                                   {"motion_check", scene->motionCheck().name()},
                                   {"build_time_s", s.seconds},
                                   {"samples", s.samples},
                                   {"budget_reached", s.budgetReached},
                                   {"sample_budget_reached", s.sampleBudgetReached},
                                   {"bridges", s.bridges},
                                   {"bridge_samples", s.bridgeSamples},
                                   {"bridge_budget_reached", s.bridgeBudgetReached},
                                   {"growth_rounds", s.growthRounds},
                                   {"join_searches", s.joinSearches},
                                   {"joins", s.joins},
                                   {"join_nodes", s.joinNodes},
                                   {"join_budget_reached", s.joinBudgetReached},
                                   {"components_may_join", roadmap->componentsMayJoin()}};
                if (!o.out.empty())
                    out["out"] = o.out;
                std::cout << jsonText(out) << "\n";
                return;
            }
            std::printf("scene       %s\n", scene->name().c_str());
            std::printf("nodes       %zu%s\n", roadmap->size(), s.budgetReached ? " (budget reached)" : "");
            std::printf("edges       %zu\n", roadmap->edges().size());
            std::printf("components  %d\n", roadmap->componentCount());
            std::printf("coverage    %.4f of free space inside a sphere", coverage.fraction);
            if (coverage.free < kCoverageSamples)
                std::printf(" (from the %zu free states of %zu draws)", coverage.free, coverage.draws);
            std::printf("\nbuild       %.3f s, %zu samples\n", s.seconds, s.samples);
            if (s.sampleBudgetReached)
                std::printf(
                    "            stopped at the sample budget: the free space (%.2g %% of the draws) is too "
                    "small a share of the bounds to cover; tighter bounds help\n",
                    100.0 * static_cast<double>(s.free) / static_cast<double>(s.samples));
            if (s.bridgeSamples)
                std::printf("bridges     %zu narrow nodes joining components (%zu more samples)%s\n",
                            s.bridges, s.bridgeSamples,
                            s.bridgeBudgetReached ? ", stopped at the budget of exact segment checks "
                                                    "(a fragmented scene)"
                                                  : "");
            if (s.growthRounds)
                std::printf("growth      %zu doubling(s) of the node budget\n", s.growthRounds);
            if (s.joinSearches)
                std::printf(
                    "joins       %zu of %zu components searched joined to another (%zu nodes)%s\n", s.joins,
                    s.joinSearches, s.joinNodes,
                    s.joinBudgetReached ? ", stopped by --grow-seconds before every one was searched" : "");
            if (const std::string note = componentsNote(*roadmap); !note.empty())
                std::printf("            %s\n", note.c_str());
            if (!o.out.empty())
                std::printf("saved       %s\n", o.out.c_str());
            if (!o.png.empty())
                std::printf("picture     %s\n", o.png.c_str());
        }
    }  // namespace

    void addRoadmapCommand(CLI::App& app)
    {
        auto o = std::make_shared<RoadmapOptions>();
        CLI::App* cmd = app.add_subcommand("roadmap", "Build the sparse sphere-packing roadmap of a scene");
        addSceneArgument(*cmd, o->scene);
        addRobotOptions(*cmd, o->robot);
        addMotionCheckOption(*cmd, o->motionCheck, "the edges between spheres that do not overlap");
        cmd->add_option("--nodes", o->build.maxNodes, "Node budget")
            ->capture_default_str()
            ->check(CLI::Range(1, 10000000));
        addRoadmapGrowthOptions(*cmd, o->build);
        cmd->add_option("--rejections", o->build.rejectionRun,
                        "Stop after this many consecutive samples that are already covered")
            ->capture_default_str()
            ->check(CLI::Range(1, 100000000));
        cmd->add_option("--neighbours", o->build.neighbours, "Straight-line connections tried per node")
            ->capture_default_str();
        cmd->add_option("--bridge-samples", o->build.bridgeSampleFactor,
                        "Draws looking for passages below the smallest sphere, times the main phase's (only "
                        "when it leaves several components; 0: off)")
            ->capture_default_str();
        cmd->add_option("--bridge-detour", o->build.bridgeDetour,
                        "A narrow draw becomes a node when the graph's way past it is this many times longer")
            ->capture_default_str();
        cmd->add_option("--seed", o->build.seed, "Random seed")->capture_default_str();
        cmd->add_option("--out", o->out, "Save the roadmap to this file (versioned binary)");
        cmd->add_option("--png", o->png, "Picture of spheres, edges and the speed field");
        cmd->add_flag("--json", o->json,
                      "Print JSON (keys: nodes, edges, components, coverage, coverage_free_draws, "
                      "build_time_s, sample_budget_reached)");
        cmd->callback(
            [o, cmd]
            {
                refuseOutputsThatAreInputs(*cmd);
                runRoadmap(*o);
            });
    }
}  // namespace ompl_hnt::cli
