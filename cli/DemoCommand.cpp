#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "Commands.h"
#include "CommonOptions.h"
#include "JsonOutput.h"
#include "bench/RunSummary.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/ompl/FMMPlanner.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/render/FieldPictures.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/scene/SceneStatistics.h"
#include "ompl_hnt/train/ModelFiles.h"
#include "ompl_hnt/train/Pipeline.h"
#include "ompl_hnt/util/AtomicFile.h"
#include "ompl_hnt/util/Progress.h"

namespace ompl_hnt::cli
{
    namespace
    {
        namespace ob = ompl::base;
        namespace og = ompl::geometric;

        // Default training: the library defaults within a budget that keeps the demo under 5 minutes.
        struct DemoOptions
        {
            std::string scene = "gen:rooms2d?rows=3&cols=3&seed=1";
            std::string out = "demo-out";
            int queries = 100;
            std::uint64_t seed = 1;
            double timeLimit = 10.0;
            PipelineOptions training = []
            {
                PipelineOptions p;
                p.trainer.timeBudget = 240;
                return p;
            }();
            bool json = false;
        };

        struct Query
        {
            Eigen::VectorXd start, goal;
        };

        /** One run, and its path for the pictures. */
        struct Outcome
        {
            RunOutcome run;
            std::vector<Eigen::VectorXd> path;
        };

        // One query through SimpleSetup, the way a user would run it; RRTConnect's path gets OMPL's default
        // simplification (its time counted), FMM's is already near-geodesic.
        Outcome plan(const ob::SpaceInformationPtr& si, const ob::PlannerPtr& planner, const Query& q,
                     double limit, bool simplify)
        {
            og::SimpleSetup ss(si);
            ob::ScopedState<> start(si), goal(si);
            vectorToState(q.start, start.get());
            vectorToState(q.goal, goal.get());
            ss.setStartAndGoalStates(start, goal);
            planner->clear();
            ss.setPlanner(planner);
            const ob::PlannerStatus status = ss.solve(limit);
            Outcome o;
            o.run.time = ss.getLastPlanComputationTime();
            if (status != ob::PlannerStatus::EXACT_SOLUTION)
                return o;
            if (simplify)
            {
                ss.simplifySolution();
                o.run.time += ss.getLastSimplificationTime();
            }
            const og::PathGeometric& path = ss.getSolutionPath();
            o.run.success = path.check() && o.run.time <= limit;
            o.run.length = path.length();
            for (std::size_t i = 0; i < path.getStateCount(); ++i)
                o.path.push_back(stateToVector(path.getState(i), si->getStateDimension()));
            return o;
        }

        /** Trains the default model (progress bars) and saves it with its roadmap into the output folder. */
        TrainedField train(const std::shared_ptr<const Scene>& scene, const DemoOptions& o)
        {
            PipelineOptions p = o.training;
            p.progress = !o.json;
            TrainedField trained = trainTimeField(scene, p);
            saveModel(trained, o.out + "/model.hnt");
            if (!o.json)
                std::printf("trained in %.1f s (%zu steps, %.1f ms/step), saved %s/model.hnt\n",
                            trained.report.seconds, trained.report.steps, trained.report.stepMilliseconds,
                            o.out.c_str());
            return trained;
        }

        std::vector<std::string> drawPictures(const DemoOptions& o, const SpeedField& speed,
                                              const TimeField& field, const SphereRoadmap& roadmap,
                                              const FMMPlanner& fmm, const std::vector<Query>& queries,
                                              const std::vector<std::vector<Outcome>>& outcomes)
        {
            const double z = speed.scene().dimension() == 3 ? queries.back().goal[2] : 0.0;
            const std::vector<std::string> files{o.out + "/scene.png", o.out + "/roadmap.png",
                                                 o.out + "/field.png", o.out + "/paths.png"};
            const auto speedPicture = drawSpeedField(speed, z);
            Picture scene(*speedPicture);
            scene.title(speed.scene().name() + ": the speed field S*");
            scene.save(files[0]);
            Picture withRoadmap(*speedPicture);
            drawRoadmap(withRoadmap, roadmap);
            withRoadmap.title(std::to_string(roadmap.size()) + " roadmap spheres and their edges");
            withRoadmap.legend("sphere", {0.8, 0.8, 0.8}, 0);
            withRoadmap.legend("edge", {0.95, 0.7, 0.55}, 1);
            withRoadmap.save(files[1]);
            // The FMM planner keeps the field of the last goal it solved: draw that query.
            drawLearnedBesideFmm(field, speed, queries.back().goal)->save(files[2]);
            Picture paths(*speedPicture);
            if (fmm.timeGrid())
                drawTimeContours(paths, *fmm.timeGrid(), z);
            const std::vector<Colour> colours{{1.0, 0.35, 0.1}, {0.1, 0.8, 1.0}, {0.9, 0.9, 0.9}};
            const std::vector<std::string> names{"HNTFields", "RRTConnect", "FMM"};
            for (std::size_t p = 0; p < outcomes.size(); ++p)
            {
                drawPath(paths, outcomes[p].back().path, colours[p], p == 0);
                paths.legend(names[p], colours[p], static_cast<int>(p));
            }
            paths.title("the last query's paths over S*, with FMM's T contours");
            paths.save(files[3]);
            return files;
        }

        void runDemo(const DemoOptions& o)
        {
            const auto scene = loadScene(o.scene);
            const SceneStatistics stats = computeSceneStatistics(*scene);
            auto speed = std::make_shared<const SpeedField>(scene);
            if (std::filesystem::exists(o.out) && !std::filesystem::is_directory(o.out))
                throw ArgumentError("--out '" + o.out + "' is a file, not a folder");
            std::filesystem::create_directories(o.out);
            if (!o.json)
                std::printf("scene %s: %zuD, %zu obstacles, %.1f %% free, %d component(s)\n",
                            scene->name().c_str(), scene->dimension(), scene->obstacleCount(),
                            100 * stats.freeFraction, stats.components);
            const TrainedField trained = train(scene, o);
            const auto field = std::make_shared<const TimeField>(trained.model);

            FreeStateSampler sampler(scene, o.seed, speed->dMin());
            std::vector<Query> queries;
            for (int i = 0; i < o.queries; ++i)
                queries.push_back({sampler.sample(), sampler.sample()});

            const ob::SpaceInformationPtr si = makeSpaceInformation(scene);
            auto fmm = std::make_shared<FMMPlanner>(si, speed, defaultFmmResolution(*scene));
            const std::vector<std::pair<ob::PlannerPtr, bool>> planners{
                {std::make_shared<HNTFields>(si, field, trained.roadmap), false},
                {std::make_shared<og::RRTConnect>(si), true},
                {fmm, false}};
            std::vector<std::vector<Outcome>> outcomes(planners.size());
            std::vector<std::vector<RunOutcome>> runs(planners.size());
            for (std::size_t p = 0; p < planners.size(); ++p)
            {
                Progress progress(planners[p].first->getName(), queries.size(), !o.json);
                for (const Query& q : queries)
                {
                    outcomes[p].push_back(plan(si, planners[p].first, q, o.timeLimit, planners[p].second));
                    runs[p].push_back(outcomes[p].back().run);
                    progress.add();
                }
            }
            nlohmann::json results;  // FMM, the last planner, is the yardstick of lengths
            for (std::size_t p = 0; p < planners.size(); ++p)
                results[planners[p].first->getName()] = summariseRuns(runs[p], &runs.back());
            const auto pictures = drawPictures(o, *speed, *field, *trained.roadmap, *fmm, queries, outcomes);

            const nlohmann::json summary{
                {"scene", scene->name()},      {"queries", o.queries},
                {"time_limit_s", o.timeLimit}, {"training", trainingJson(trained, o.out + "/model.hnt")},
                {"planners", results},         {"pictures", pictures}};
            writeStreamAtomically(o.out + "/summary.json",
                                  [&](std::ostream& out) { out << jsonText(summary) << "\n"; });
            if (o.json)
            {
                std::cout << jsonText(summary) << "\n";
                return;
            }
            std::printf("\n%-12s %8s %12s %12s\n", "planner", "success", "median [s]", "mean length");
            for (const auto& [name, r] : results.items())
                std::printf("%-12s %7.0f%% %12.4f %12.3f\n", name.c_str(),
                            100 * r["success_rate"].get<double>(), r["time_median_s"].get<double>(),
                            r["length_mean"].get<double>());
            std::printf(
                "\npictures in %s/: scene.png (S*), roadmap.png, field.png (learned T beside FMM's), "
                "paths.png\n",
                o.out.c_str());
        }
    }  // namespace

    void addDemoCommand(CLI::App& app)
    {
        auto options = std::make_shared<DemoOptions>();
        CLI::App* cmd = app.add_subcommand(
            "demo",
            "Generate a multi-room scene, build its roadmap, train a time field, plan "
            "queries with HNTFields, RRTConnect and FMM, compare them and draw pictures into "
            "demo-out/");
        cmd->add_option("--scene", options->scene, "Scene (default: the 3x3-room building)")
            ->capture_default_str();
        cmd->add_option("--out", options->out, "Output folder")->capture_default_str();
        cmd->add_option("--queries", options->queries, "Random start-goal queries")
            ->capture_default_str()
            ->check(CLI::Range(1, 100000));
        cmd->add_option("--seed", options->seed, "Seed of the queries")->capture_default_str();
        cmd->add_option("--time-limit", options->timeLimit, "Seconds per query and planner")
            ->capture_default_str()
            ->check(seconds());
        cmd->add_option("--epochs", options->training.trainer.epochs, "Training epochs")
            ->capture_default_str()
            ->check(CLI::Range(1, 1000000));
        cmd->add_option("--pairs", options->training.pairs.pairs, "Training pairs")
            ->capture_default_str()
            ->check(CLI::Range(1, 100000000));
        cmd->add_option("--train-seconds", options->training.trainer.timeBudget,
                        "Training time budget (0: none)")
            ->capture_default_str();
        cmd->add_flag("--json", options->json, "Print the summary as JSON");
        cmd->callback([options] { runDemo(*options); });
    }
}  // namespace ompl_hnt::cli
