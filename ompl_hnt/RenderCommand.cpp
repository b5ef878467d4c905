#include <cstdio>
#include <iostream>

#include "Cli.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/geometry/SceneLoader.h"
#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/render/FieldPictures.h"

namespace ompl_hnt::cli
{
    namespace
    {
        struct RenderOptions
        {
            std::string scene, model, goal, png;
            int resolution = 256;
        };

        // The learned field on the nodes of a 2D grid (the slice through the goal in 3D), one batched query:
        // T(q, goal) and the speed it implies, 1 / |grad_q T|.
        struct LearnedSlice
        {
            RegularGrid grid;
            Eigen::VectorXd time, speed;
        };

        LearnedSlice sampleLearned(const TimeField& field, const Scene& scene, const Eigen::VectorXd& goal,
                                   int resolution)
        {
            const Bounds window(scene.bounds().lo().head<2>(), scene.bounds().hi().head<2>());
            LearnedSlice s{RegularGrid(window, resolution), {}, {}};
            const auto n = static_cast<Eigen::Index>(s.grid.size());
            Eigen::MatrixXd points(static_cast<Eigen::Index>(scene.dimension()), n);
            for (Eigen::Index i = 0; i < n; ++i)
                points.col(i) = liftToScene(s.grid.position(static_cast<std::size_t>(i)), scene.dimension(),
                                            scene.dimension() == 3 ? goal[2] : 0.0);
            Eigen::MatrixXd gradient;
            field.timesAndGradients(points, goal.replicate(1, n), s.time, &gradient, nullptr);
            s.speed = gradient.colwise().norm().cwiseInverse().transpose();
            for (Eigen::Index i = 0; i < n; ++i)
                if (!scene.isValid(points.col(i)))
                    s.time[i] = s.speed[i] = std::numeric_limits<double>::quiet_NaN();
            return s;
        }

        void runRender(const RenderOptions& o)
        {
            const auto scene = loadScene(o.scene);
            const auto field = TimeField::load(o.model);
            if (field->dimension() != scene->dimension())
                throw ArgumentError("the model is " + std::to_string(field->dimension()) + "D, the scene " +
                                    std::to_string(scene->dimension()) + "D");
            const Eigen::VectorXd goal = parsePoint(o.goal, "--goal");
            scene->checkFreeState(goal, "goal");
            const SpeedField speed(scene, field->model().dMin, field->model().dMax);
            const LearnedSlice learned = sampleLearned(*field, *scene, goal, o.resolution);
            const TimeGrid truth = *FastMarching(speed, defaultFmmResolution(*scene)).solve(goal);

            // Two panels side by side: learned (left) and FMM (right), one window twice as wide.
            const Eigen::Vector2d lo = scene->bounds().lo().head<2>(), hi = scene->bounds().hi().head<2>();
            const double width = hi.x() - lo.x();
            Picture picture(lo, Eigen::Vector2d(hi.x() + width, hi.y()), 1200);
            const double z = scene->dimension() == 3 ? goal[2] : 0.0;
            const Colour wall{0.18, 0.18, 0.2};
            auto panel = [&](const Eigen::Vector2d& p, auto&& left, auto&& right)
            { return p.x() <= hi.x() ? left(p) : right(Eigen::Vector2d(p.x() - width, p.y())); };
            picture.paint(
                [&](const Eigen::Vector2d& p)
                {
                    return panel(
                        p,
                        [&](const Eigen::Vector2d& q)
                        {
                            const double s =
                                learned.speed[static_cast<Eigen::Index>(learned.grid.nearestNode(q))];
                            return std::isnan(s) ? wall : viridis(s);
                        },
                        [&](const Eigen::Vector2d& q)
                        {
                            const Eigen::VectorXd x = liftToScene(q, scene->dimension(), z);
                            return scene->isValid(x) ? viridis(speed.speed(x)) : wall;
                        });
                });
            picture.contours(
                [&](const Eigen::Vector2d& p)
                {
                    return panel(
                        p,
                        [&](const Eigen::Vector2d& q)
                        { return learned.time[static_cast<Eigen::Index>(learned.grid.nearestNode(q))]; },
                        [&](const Eigen::Vector2d& q)
                        {
                            const Eigen::VectorXd x = liftToScene(q, scene->dimension(), z);
                            return scene->isValid(x) ? truth.time(x)
                                                     : std::numeric_limits<double>::quiet_NaN();
                        });
                },
                30, {1.0, 1.0, 1.0});
            picture.dot(goal.head<2>(), {0.9, 0.1, 0.1}, 6.0);
            picture.dot(goal.head<2>() + Eigen::Vector2d(width, 0), {0.9, 0.1, 0.1}, 6.0);
            picture.label("learned (" + field->model().mode + "): speed 1/|grad T| and T  |  FMM: S* and T");
            picture.save(o.png);
            std::printf("picture %s\n", o.png.c_str());
        }
    }  // namespace

    void addRenderCommand(CLI::App& app)
    {
        auto o = std::make_shared<RenderOptions>();
        CLI::App* cmd = app.add_subcommand(
            "render",
            "Picture of a learned field (speed 1/|grad T|, T contours) beside FMM's S* and T for one goal");
        addSceneArgument(*cmd, o->scene);
        cmd->add_option("--model", o->model, "Model file (.hnt)")->required();
        cmd->add_option("--goal", o->goal,
                        "Goal X,Y[,Z] (in 3D the picture is the slice at the goal's height)")
            ->required();
        cmd->add_option("--png", o->png, "Output PNG")->required();
        cmd->add_option("--resolution", o->resolution, "Grid of learned-field queries along the longest side")
            ->capture_default_str()
            ->check(CLI::Range(16, 2048));
        cmd->callback([o] { runRender(*o); });
    }
}  // namespace ompl_hnt::cli
