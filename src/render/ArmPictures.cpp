#include "ompl_hnt/render/ArmPictures.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    namespace
    {
        const Colour kObstacle{0.78, 0.78, 0.80}, kObstacleEdge{0.45, 0.45, 0.50}, kTrace{0.95, 0.35, 0.10},
            kBase{0.15, 0.45, 0.85};

        /** The states at fractions 0, 1/(n-1), ..., 1 of the path's joint-space length. */
        std::vector<Eigen::VectorXd> evenlyAlong(const std::vector<Eigen::VectorXd>& path, std::size_t n)
        {
            std::vector<double> at{0.0};
            for (std::size_t i = 1; i < path.size(); ++i)
                at.push_back(at.back() + (path[i] - path[i - 1]).norm());
            std::vector<Eigen::VectorXd> states;
            std::size_t segment = 1;
            for (std::size_t k = 0; k < n; ++k)
            {
                const double s = n > 1 ? at.back() * double(k) / double(n - 1) : 0.0;
                while (segment + 1 < path.size() && at[segment] < s)
                    ++segment;
                if (path.size() == 1)
                {
                    states.push_back(path.front());
                    continue;
                }
                const double length = at[segment] - at[segment - 1];
                const double t = length > 0 ? std::clamp((s - at[segment - 1]) / length, 0.0, 1.0) : 1.0;
                states.push_back(path[segment - 1] + t * (path[segment] - path[segment - 1]));
            }
            return states;
        }

        /** Points whose convex hull is the obstacle's outline in any view (a mesh: its vertices). */
        std::vector<Eigen::Vector3d> outlinePoints(const Obstacle& o)
        {
            std::vector<Eigen::Vector3d> points;
            if (o.type == Obstacle::Type::Box)
                for (int corner = 0; corner < 8; ++corner)
                {
                    const Eigen::Vector3d sign(corner & 1 ? 1 : -1, corner & 2 ? 1 : -1, corner & 4 ? 1 : -1);
                    points.push_back(o.center + o.rotation * (0.5 * sign.cwiseProduct(o.size)));
                }
            else if (o.type == Obstacle::Type::Cylinder)
                for (int k = 0; k < 32; ++k)
                {
                    const double a = 2 * M_PI * (k % 16) / 16.0, z = k < 16 ? -0.5 : 0.5;
                    points.push_back(o.center + o.rotation * Eigen::Vector3d(o.radius * std::cos(a),
                                                                             o.radius * std::sin(a),
                                                                             z * o.height));
                }
            else if (o.type == Obstacle::Type::Mesh && o.mesh)
                points = o.mesh->vertices;
            return points;
        }

        double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
        {
            return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
        }

        /** Andrew's monotone chain. */
        std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p)
        {
            std::sort(p.begin(), p.end(),
                      [](const auto& a, const auto& b)
                      { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
            if (p.size() < 3)
                return p;
            std::vector<Eigen::Vector2d> hull(2 * p.size());
            std::size_t k = 0;
            for (std::size_t i = 0; i < p.size(); ++i)
            {
                while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
                    --k;
                hull[k++] = p[i];
            }
            for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;)
            {
                while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
                    --k;
                hull[k++] = p[i];
            }
            hull.resize(k - 1);
            return hull;
        }

        /** The views' placement in the picture, side by side: an arm's front (x, z) and top (x, y); a mobile
            manipulator's top view alone. */
        struct Views
        {
            Eigen::Vector3d lo, hi;  // the workspace window
            double gap;
            bool topOnly = false;

            int panels() const { return topOnly ? 1 : 2; }
            bool isTop(int panel) const { return topOnly || panel == 1; }
            double width() const { return hi.x() - lo.x(); }
            double height() const
            {
                return topOnly ? hi.y() - lo.y() : std::max(hi.z() - lo.z(), hi.y() - lo.y());
            }
            Eigen::Vector2d project(const Eigen::Vector3d& p, int panel) const
            {
                const double up = isTop(panel) ? hi.y() - p.y() : hi.z() - p.z();
                return {panel * (width() + gap) + p.x() - lo.x(), up};
            }
        };

        /** A window around everything the robot reaches along the path, padded by a fifth of its size. */
        Views viewsOf(const UrdfRobot& robot, const std::vector<Eigen::VectorXd>& dense)
        {
            Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
            for (const auto& q : dense)
                for (const auto& link : robot.posedLinks(q))
                {
                    lo = lo.cwiseMin(link.pose.translation());
                    hi = hi.cwiseMax(link.pose.translation());
                    for (const auto& [centre, radius] : link.spheres)
                    {
                        lo = lo.cwiseMin(centre - Eigen::Vector3d::Constant(radius));
                        hi = hi.cwiseMax(centre + Eigen::Vector3d::Constant(radius));
                    }
                }
            const Eigen::Vector3d pad = Eigen::Vector3d::Constant(0.2 * (hi - lo).maxCoeff() + 0.05);
            return {lo - pad, hi + pad, 0.1 * (hi - lo + 2 * pad).x()};
        }

        /** A mobile manipulator's window: the whole floor its base may cover, from above. */
        Views floorView(const Scene& scene)
        {
            const Bounds& b = scene.bounds();
            const Eigen::Vector3d pad(0.03 * (b.hi()[0] - b.lo()[0]), 0.03 * (b.hi()[1] - b.lo()[1]), 0);
            return {Eigen::Vector3d(b.lo()[0], b.lo()[1], 0) - pad,
                    Eigen::Vector3d(b.hi()[0], b.hi()[1], 0) + pad, 0.0, true};
        }

        void drawObstacles(Picture& picture, const Scene& scene, const Views& views)
        {
            for (int panel = 0; panel < views.panels(); ++panel)
                for (const Obstacle& o : scene.world().obstacles())
                {
                    if (o.type == Obstacle::Type::Sphere)
                    {
                        picture.disc(views.project(o.center, panel), o.radius, kObstacle);
                        continue;
                    }
                    std::vector<Eigen::Vector2d> projected;
                    for (const Eigen::Vector3d& p : outlinePoints(o))
                        projected.push_back(views.project(p, panel));
                    picture.polygon(convexHull(std::move(projected)), kObstacle, kObstacleEdge);
                }
        }

        void drawPose(Picture& picture, const UrdfRobot& robot, const Eigen::VectorXd& q, const Views& views,
                      const Colour& colour, double opacity)
        {
            const auto links = robot.posedLinks(q);
            for (int panel = 0; panel < views.panels(); ++panel)
                for (const auto& link : links)
                {
                    for (const auto& [centre, radius] : link.spheres)
                        picture.disc(views.project(centre, panel), radius, colour, opacity);
                    // A planar base's x, y and theta are no links to draw.
                    const int base = robot.hasPlanarBase() ? int(UrdfRobot::kPlanarBaseJoints) : 0;
                    if (link.spheres.empty() && link.parent >= base)
                        picture.polyline({views.project(links[link.parent].pose.translation(), panel),
                                          views.project(link.pose.translation(), panel)},
                                         colour, 3.0);
                }
        }

        /** The path of \e link in the workspace. */
        void drawTrace(Picture& picture, const UrdfRobot& robot, const std::string& link,
                       const std::vector<Eigen::VectorXd>& dense, const Views& views, const Colour& colour)
        {
            for (int panel = 0; panel < views.panels(); ++panel)
            {
                std::vector<Eigen::Vector2d> trace;
                for (const auto& q : dense)
                    trace.push_back(views.project(robot.linkPose(link, q).translation(), panel));
                picture.polyline(trace, colour, 2.0);
            }
        }
    }  // namespace

    std::unique_ptr<Picture> drawArmPath(const Scene& scene, const UrdfRobot& robot,
                                         const std::vector<Eigen::VectorXd>& path, std::size_t poses,
                                         int maxPixels)
    {
        if (path.empty())
            throw ArgumentError("drawArmPath: the path is empty");
        for (const auto& q : path)
            if (static_cast<std::size_t>(q.size()) != robot.dimension())
                throw ArgumentError("drawArmPath: a state of " + std::to_string(q.size()) + " values for a " +
                                    std::to_string(robot.dimension()) + "-joint robot");
        const std::vector<Eigen::VectorXd> dense = evenlyAlong(path, 200);
        const Views views = robot.hasPlanarBase() ? floorView(scene) : viewsOf(robot, dense);
        auto picture = std::make_unique<Picture>(
            Eigen::Vector2d(0, 0),
            Eigen::Vector2d(views.panels() * views.width() + (views.panels() - 1) * views.gap,
                            views.height()),
            maxPixels, mapFigureMargins());
        drawObstacles(*picture, scene, views);
        const std::vector<Eigen::VectorXd> shown = evenlyAlong(path, std::max<std::size_t>(poses, 2));
        for (std::size_t k = 0; k < shown.size(); ++k)
        {
            const bool end = k == 0 || k + 1 == shown.size();
            drawPose(*picture, robot, shown[k], views, viridis(0.9 * double(k) / double(shown.size() - 1)),
                     end ? 0.85 : 0.35);
        }
        const std::vector<std::string> links = robot.linkNames();
        drawTrace(*picture, robot, links.back(), dense, views, kTrace);
        if (robot.hasPlanarBase())  // the base's link comes after its x, y and theta
            drawTrace(*picture, robot, links[UrdfRobot::kPlanarBaseJoints], dense, views, kBase);
        const double label = 0.04 * views.height();
        for (int panel = 0; panel < views.panels(); ++panel)
            picture->text({panel * (views.width() + views.gap) + 0.02 * views.width(), 1.2 * label},
                          views.isTop(panel) ? "top: x right, y up" : "front: x right, z up", {0.1, 0.1, 0.1},
                          14);
        picture->title(scene.name() + ": " + std::to_string(shown.size()) +
                       " poses along the path, start to goal");
        int line = 0;
        picture->legend("start", viridis(0.0), line++);
        picture->legend("goal", viridis(0.9), line++);
        picture->legend("tool path", kTrace, line++);
        if (robot.hasPlanarBase())
            picture->legend("base path", kBase, line++);
        picture->legend("obstacle", kObstacle, line);
        return picture;
    }
}  // namespace ompl_hnt
