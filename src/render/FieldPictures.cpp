#include "ompl_hnt/render/FieldPictures.h"

#include <limits>

namespace ompl_hnt
{
    Eigen::VectorXd liftToScene(const Eigen::Vector2d& q2, std::size_t dimension, double z)
    {
        Eigen::VectorXd q(static_cast<Eigen::Index>(dimension));
        q.head<2>() = q2;
        if (dimension == 3)
            q[2] = z;
        return q;
    }

    std::unique_ptr<Picture> drawSpeedField(const SpeedField& field, double z, int maxPixels)
    {
        const Scene& scene = field.scene();
        auto picture = std::make_unique<Picture>(scene.bounds().lo().head<2>(), scene.bounds().hi().head<2>(),
                                                 maxPixels, mapFigureMargins());
        const std::size_t d = scene.dimension();
        picture->paint(
            [&](const Eigen::Vector2d& p)
            {
                const Eigen::VectorXd q = liftToScene(p, d, z);
                return scene.isValid(q) ? viridis(field.speed(q)) : Colour{0.18, 0.18, 0.2};
            });
        picture->colourBar("speed S* (share of the top speed)", field.dMin() / field.dMax(), 1.0);
        return picture;
    }

    void drawTimeContours(Picture& picture, const TimeGrid& times, double z, int levels)
    {
        const std::size_t d = times.grid().dimension();
        picture.contours([&](const Eigen::Vector2d& p) { return times.time(liftToScene(p, d, z)); }, levels,
                         {1.0, 1.0, 1.0});
        picture.dot(times.source().head<2>(), {0.9, 0.1, 0.1}, 6.0);
        picture.text(times.source().head<2>(), " goal", {1, 1, 1}, 14.0);
    }

    void drawPath(Picture& picture, const std::vector<Eigen::VectorXd>& path, const Colour& colour,
                  bool labelEnds)
    {
        if (path.empty())
            return;
        std::vector<Eigen::Vector2d> points;
        for (const auto& q : path)
            points.emplace_back(q.head<2>());
        picture.polyline(points, colour, 2.5);
        picture.dot(points.front(), colour, 5.0);
        picture.dot(points.back(), colour, 5.0);
        if (labelEnds)
        {
            picture.text(points.front(), " start", {1, 1, 1}, 14.0);
            picture.text(points.back(), " goal", {1, 1, 1}, 14.0);
        }
    }

    void drawRoadmap(Picture& picture, const SphereRoadmap& roadmap)
    {
        for (const auto& e : roadmap.edges())
            picture.polyline({roadmap.centers().col(e.a).head<2>(), roadmap.centers().col(e.b).head<2>()},
                             {0.95, 0.7, 0.55}, 0.6);
        for (std::uint32_t i = 0; i < roadmap.size(); ++i)
            picture.circle(roadmap.centers().col(i).head<2>(), roadmap.radii()[i], {0.8, 0.8, 0.8}, 0.5);
    }

    namespace
    {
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

    }  // namespace

    std::unique_ptr<Picture> drawLearnedBesideFmm(const TimeField& field, const SpeedField& speed,
                                                  const Eigen::VectorXd& goal, int resolution)
    {
        const Scene& scene = speed.scene();
        const LearnedSlice learned = sampleLearned(field, scene, goal, resolution);
        const TimeGrid truth = *FastMarching(speed, defaultFmmResolution(scene)).solve(goal);

        // Two panels side by side: learned (left) and FMM (right), one window twice as wide.
        const Eigen::Vector2d lo = scene.bounds().lo().head<2>(), hi = scene.bounds().hi().head<2>();
        const double width = hi.x() - lo.x();
        auto picture =
            std::make_unique<Picture>(lo, Eigen::Vector2d(hi.x() + width, hi.y()), 1200, mapFigureMargins());
        const double z = scene.dimension() == 3 ? goal[2] : 0.0;
        const Colour wall{0.18, 0.18, 0.2};
        auto panel = [&](const Eigen::Vector2d& p, auto&& left, auto&& right)
        { return p.x() <= hi.x() ? left(p) : right(Eigen::Vector2d(p.x() - width, p.y())); };
        picture->paint(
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
                        const Eigen::VectorXd x = liftToScene(q, scene.dimension(), z);
                        return scene.isValid(x) ? viridis(speed.speed(x)) : wall;
                    });
            });
        picture->contours(
            [&](const Eigen::Vector2d& p)
            {
                return panel(
                    p,
                    [&](const Eigen::Vector2d& q)
                    { return learned.time[static_cast<Eigen::Index>(learned.grid.nearestNode(q))]; },
                    [&](const Eigen::Vector2d& q)
                    {
                        const Eigen::VectorXd x = liftToScene(q, scene.dimension(), z);
                        return scene.isValid(x) ? truth.time(x) : std::numeric_limits<double>::quiet_NaN();
                    });
            },
            30, {1.0, 1.0, 1.0});
        for (const Eigen::Vector2d& at :
             {Eigen::Vector2d(goal.head<2>()), Eigen::Vector2d(goal.head<2>() + Eigen::Vector2d(width, 0))})
        {
            picture->dot(at, {0.9, 0.1, 0.1}, 6.0);
            picture->text(at, " goal", {1, 1, 1}, 14.0);
        }
        picture->title("left: learned field (" + field.model().mode +
                       "), speed 1/|grad T| and T contours;  right: FMM, S* and T");
        picture->legend("T contours (equal times)", {1, 1, 1}, 0);
        picture->legend("goal", {0.9, 0.1, 0.1}, 1);
        picture->colourBar("speed (share of the top speed)", 0.0, 1.0);
        return picture;
    }
}  // namespace ompl_hnt
