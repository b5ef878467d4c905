#include <cstdio>
#include <iostream>

#include "Commands.h"
#include "CommonOptions.h"
#include "JsonOutput.h"
#include "Measures.h"
#include "OutputFiles.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/ompl/FMMPlanner.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/render/FieldPictures.h"
#include "ompl_hnt/scene/SceneLoader.h"

namespace ompl_hnt::cli
{
    namespace
    {
        struct FmmOptions
        {
            std::string scene, goal, query, png;
            double robotRadius = 0;  ///< --robot-radius
            int resolution = 0;
            bool json = false;
        };

        /** The FMM planner's path from \e query to \e goal (the same field, traced down -grad T). */
        std::vector<Eigen::VectorXd> fmmPath(const std::shared_ptr<const Scene>& scene,
                                             const std::shared_ptr<const SpeedField>& speed, int resolution,
                                             const Eigen::VectorXd& query, const Eigen::VectorXd& goal)
        {
            const auto si = makeSpaceInformation(scene);
            auto planner = std::make_shared<FMMPlanner>(si, speed, resolution);
            auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
            ompl::base::ScopedState<> start(si), end(si);
            vectorToState(query, start.get());
            vectorToState(goal, end.get());
            pdef->setStartAndGoalStates(start, end);
            planner->setProblemDefinition(pdef);
            planner->setup();
            std::vector<Eigen::VectorXd> path;
            if (planner->solve(10.0))
                for (const ompl::base::State* s :
                     pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->getStates())
                    path.push_back(stateToVector(s, scene->dimension()));
            return path;
        }

        void runFmm(const FmmOptions& o)
        {
            const auto scene = loadScene(o.scene, o.robotRadius);
            const Eigen::VectorXd goal = parsePoint(o.goal, "--goal");
            scene->checkFreeState(goal, "goal");
            std::optional<Eigen::VectorXd> query;
            if (!o.query.empty())
            {
                query = parsePoint(o.query, "--query");
                scene->checkFreeState(*query, "query");
            }
            const auto speedField = std::make_shared<const SpeedField>(scene);
            const SpeedField& speed = *speedField;
            const int resolution = o.resolution ? o.resolution : defaultFmmResolution(*scene);
            auto start = std::chrono::steady_clock::now();
            const FastMarching marching(speed, resolution);
            const double speedTime = secondsSince(start);
            start = std::chrono::steady_clock::now();
            const TimeGrid times = *marching.solve(goal);
            const double fmmTime = secondsSince(start);

            const double t = query ? times.time(*query) : std::numeric_limits<double>::quiet_NaN();
            if (!o.png.empty())
            {
                const double z = scene->dimension() == 3 ? goal[2] : 0.0;
                auto picture = drawSpeedField(speed, z);
                drawTimeContours(*picture, times, z);
                picture->title("fast marching on " + scene->name() + ": S* and T from the goal");
                picture->legend("T contours (equal times)", {1, 1, 1}, 0);
                picture->legend("goal", {0.9, 0.1, 0.1}, 1);
                if (query && std::isfinite(t))
                {
                    drawPath(*picture, fmmPath(scene, speedField, resolution, *query, goal), {1.0, 0.6, 0.0},
                             true);
                    picture->legend("path from the query", {1.0, 0.6, 0.0}, 2);
                }
                else if (query)
                    picture->dot(query->head<2>(), {1.0, 0.6, 0.0}, 6.0);
                picture->save(o.png);
            }
            nlohmann::json grid = marching.grid().counts();
            if (o.json)
            {
                nlohmann::json out{
                    {"scene", scene->name()},    {"goal", toJson(goal)},  {"grid", grid},
                    {"resolution", resolution},  {"d_min", speed.dMin()}, {"d_max", speed.dMax()},
                    {"speed_time_s", speedTime}, {"time_s", fmmTime}};
                if (query)
                {
                    out["query"] = toJson(*query);
                    out["T"] = std::isfinite(t) ? nlohmann::json(t) : nlohmann::json(nullptr);
                    out["reachable"] = std::isfinite(t);
                    out["euclidean"] = (*query - goal).norm();
                }
                if (!o.png.empty())
                    out["png"] = o.png;
                std::cout << jsonText(out) << "\n";
                return;
            }
            std::printf("scene         %s\n", scene->name().c_str());
            std::printf("grid          %s nodes, spacing %.4g\n", grid.dump().c_str(),
                        marching.grid().spacing().minCoeff());
            std::printf("speed field   d_min %.4g, d_max %.4g, sampled in %.3f s\n", speed.dMin(),
                        speed.dMax(), speedTime);
            std::printf("fast marching %.3f s\n", fmmTime);
            if (query && std::isfinite(t))
                std::printf("T(query)      %.6g (straight line %.6g)\n", t, (*query - goal).norm());
            else if (query)
                std::printf("T(query)      unreachable from the goal\n");
            if (!o.png.empty())
                std::printf("picture       %s\n", o.png.c_str());
        }
    }  // namespace

    void addFmmCommand(CLI::App& app)
    {
        auto options = std::make_shared<FmmOptions>();
        CLI::App* cmd =
            app.add_subcommand("fmm", "Ground-truth travel times by fast marching under the speed field S*");
        addSceneArgument(*cmd, options->scene);
        addRobotRadiusOption(*cmd, options->robotRadius);
        cmd->add_option("--goal", options->goal, "Source of the time field, X,Y[,Z]")->required();
        cmd->add_option("--query", options->query, "Report T at this point, X,Y[,Z]");
        cmd->add_option("--resolution", options->resolution,
                        "Grid cells along the longest side (default: 256 in 2D, 64 in 3D, whole nodes per "
                        "cell for maps)")
            ->check(CLI::Range(0, 4096));
        cmd->add_option(
            "--png", options->png,
            "Write a picture: speed field (colour), T contours and, with --query, its path to the "
            "goal (for 3D, the slice through the goal)");
        cmd->add_flag("--json", options->json, "Print JSON (keys: T, grid, time_s, ...)");
        cmd->callback(
            [options, cmd]
            {
                refuseOutputsThatAreInputs(*cmd);
                runFmm(*options);
            });
    }
}  // namespace ompl_hnt::cli
