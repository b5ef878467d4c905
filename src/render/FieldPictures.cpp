#include "ompl_hnt/render/FieldPictures.h"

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
                                                 maxPixels);
        const std::size_t d = scene.dimension();
        picture->paint(
            [&](const Eigen::Vector2d& p)
            {
                const Eigen::VectorXd q = liftToScene(p, d, z);
                const double c = scene.clearance(q);
                return c > 0 ? viridis(field.speedFromClearance(c)) : Colour{0.18, 0.18, 0.2};
            });
        return picture;
    }

    void drawTimeContours(Picture& picture, const TimeGrid& times, double z, int levels)
    {
        const std::size_t d = times.grid().dimension();
        picture.contours([&](const Eigen::Vector2d& p) { return times.time(liftToScene(p, d, z)); }, levels,
                         {1.0, 1.0, 1.0});
        picture.dot(times.source().head<2>(), {0.9, 0.1, 0.1}, 6.0);
    }

    void drawPath(Picture& picture, const std::vector<Eigen::VectorXd>& path, const Colour& colour)
    {
        if (path.empty())
            return;
        std::vector<Eigen::Vector2d> points;
        for (const auto& q : path)
            points.emplace_back(q.head<2>());
        picture.polyline(points, colour, 2.5);
        picture.dot(points.front(), colour, 5.0);
        picture.dot(points.back(), colour, 5.0);
    }

    void drawRoadmap(Picture& picture, const SphereRoadmap& roadmap)
    {
        for (const auto& e : roadmap.edges())
            picture.polyline({roadmap.centers().col(e.a).head<2>(), roadmap.centers().col(e.b).head<2>()},
                             {1.0, 0.45, 0.2}, 0.8);
        for (std::uint32_t i = 0; i < roadmap.size(); ++i)
            picture.circle(roadmap.centers().col(i).head<2>(), roadmap.radii()[i], {0.95, 0.95, 0.95}, 0.7);
    }
}  // namespace ompl_hnt
