#include "geometry/PrimitiveDistance.h"

#include <algorithm>
#include <cmath>

namespace ompl_hnt
{
    namespace
    {
        /** The axis-aligned box around shape \e s (a rotated box's or cylinder's own box turned). */
        Eigen::AlignedBox3d boxAround(const PrimitiveDistance::Shape& s)
        {
            if (s.mesh)
                return s.mesh->box();
            const Eigen::Vector3d extent = s.type == Obstacle::Type::Sphere
                                               ? s.half
                                               : Eigen::Vector3d(s.toLocal.transpose().cwiseAbs() * s.half);
            return Eigen::AlignedBox3d(s.center - extent, s.center + extent);
        }

        /** Shape \e o in closed form; in 2D a flat one in the z = 0 plane (no rotation, a sphere a disc),
            whose distances to points of that plane are the planar ones. */
        PrimitiveDistance::Shape shapeOf(int dimension, const Obstacle& o)
        {
            PrimitiveDistance::Shape s;
            s.type = o.type;
            s.center = o.center;
            s.toLocal = o.rotation.transpose();
            switch (o.type)
            {
                case Obstacle::Type::Box:
                    s.half = 0.5 * o.size;
                    break;
                case Obstacle::Type::Sphere:
                    s.radius = o.radius;
                    s.half = Eigen::Vector3d::Constant(o.radius);
                    break;
                case Obstacle::Type::Cylinder:
                    s.radius = o.radius;
                    s.half = Eigen::Vector3d(o.radius, o.radius, 0.5 * o.height);
                    break;
                case Obstacle::Type::Mesh:
                    s.mesh = std::make_shared<const TriangleBvh>(*o.mesh);
                    s.center = s.mesh->box().center();
                    s.half = 0.5 * s.mesh->box().sizes();
                    s.toLocal.setIdentity();
                    break;
            }
            if (dimension == 2)
            {
                s.type = s.type == Obstacle::Type::Box ? Obstacle::Type::Box : Obstacle::Type::Cylinder;
                s.center.z() = 0;
                s.half.z() = 0;
                s.toLocal.setIdentity();
            }
            s.bound = s.half.norm();
            return s;
        }

        std::vector<PrimitiveDistance::Shape> shapesOf(int dimension, const std::vector<Obstacle>& obstacles)
        {
            std::vector<PrimitiveDistance::Shape> out;
            out.reserve(obstacles.size());
            for (const Obstacle& o : obstacles)
                out.push_back(shapeOf(dimension, o));
            return out;
        }

        std::vector<Eigen::AlignedBox3d> boxesAround(const std::vector<PrimitiveDistance::Shape>& shapes)
        {
            std::vector<Eigen::AlignedBox3d> out;
            out.reserve(shapes.size());
            for (const auto& s : shapes)
                out.push_back(boxAround(s));
            return out;
        }

        FlatObstacle flatOf(const PrimitiveDistance::Shape& s)
        {
            FlatObstacle f{};
            f.kind = s.type == Obstacle::Type::Box        ? FlatObstacle::Kind::Box
                     : s.type == Obstacle::Type::Cylinder ? FlatObstacle::Kind::Cylinder
                                                          : FlatObstacle::Kind::Sphere;
            for (int i = 0; i < 3; ++i)
            {
                f.centre[i] = static_cast<float>(s.center[i]);
                f.half[i] = static_cast<float>(s.half[i]);
                for (int j = 0; j < 3; ++j)
                    f.toLocal[3 * i + j] = static_cast<float>(s.toLocal(i, j));
            }
            f.bound = static_cast<float>(s.type == Obstacle::Type::Sphere ? s.radius : s.bound);
            return f;
        }
    }  // namespace

    PrimitiveDistance::PrimitiveDistance(int dimension, const std::vector<Obstacle>& obstacles)
        : shapes_(shapesOf(dimension, obstacles)), hierarchy_(boxesAround(shapes_))
    {
        hasFlat_ = dimension == 3 && std::none_of(shapes_.begin(), shapes_.end(),
                                                  [](const Shape& s) { return s.mesh != nullptr; });
        if (hasFlat_)
            for (const Shape& s : shapes_)
                flat_.push_back(flatOf(s));
    }

    double PrimitiveDistance::pointDistance(const Eigen::Vector3d& p, Eigen::Vector3d* nearest) const
    {
        double best2 = std::numeric_limits<double>::infinity();
        // The search takes an item exactly when its distance beats the bound it was given: keep its point
        // then.
        const int found = hierarchy_.nearest(p, best2,
                                             [&](int i, double bound2)
                                             {
                                                 const Shape& s = shapes_[static_cast<std::size_t>(i)];
                                                 Eigen::Vector3d point;
                                                 const double d =
                                                     s.mesh ? s.mesh->distance(p, point, std::sqrt(bound2))
                                                            : distance(static_cast<std::size_t>(i), p, point);
                                                 if (nearest && d * d < bound2)
                                                     *nearest = point;
                                                 return d * d;
                                             });
        return found < 0 ? std::numeric_limits<double>::infinity() : std::sqrt(best2);
    }

    bool PrimitiveDistance::touches(std::size_t i, const Eigen::Vector3d& p, double r) const
    {
        const Shape& s = shapes_[i];
        const Eigen::Vector3d away = p - s.center;
        if (away.squaredNorm() > (s.bound + r) * (s.bound + r))  // outside the shape's bounding ball
            return false;
        Eigen::Vector3d nearest;
        if (s.mesh)  // a search bounded just above r finds a triangle exactly when one is within r
            return s.mesh->distance(p, nearest, std::nextafter(r, 2 * r + 1)) <= r;
        return distance(i, p, nearest) <= r;
    }

    double PrimitiveDistance::ballDistance(std::size_t i, const Eigen::Vector3d& p, double r,
                                           Eigen::Vector3d& nearest, double below) const
    {
        const Shape& s = shapes_[i];
        return s.mesh ? meshDistance(s, p, r, nearest, below) : distance(i, p, nearest) - r;
    }

    double PrimitiveDistance::meshDistance(const Shape& s, const Eigen::Vector3d& p, double r,
                                           Eigen::Vector3d& nearest, double below) const
    {
        const double d = s.mesh->distance(p, nearest, below + r);
        if (d >= below + r)
            return below;
        if (d <= r)  // the ball crosses the surface
        {
            nearest = p;
            return 0.0;
        }
        return d - r;
    }

    double PrimitiveDistance::distance(std::size_t i, const Eigen::Vector3d& p,
                                       Eigen::Vector3d& nearest) const
    {
        const Shape& s = shapes_[i];
        if (s.type == Obstacle::Type::Sphere)
        {
            const Eigen::Vector3d away = p - s.center;
            const double r = away.norm();
            if (r <= s.radius)
            {
                nearest = p;
                return 0.0;
            }
            nearest = s.center + away * (s.radius / r);
            return r - s.radius;
        }
        const Eigen::Vector3d local = s.toLocal * (p - s.center);
        Eigen::Vector3d closest;
        if (s.type == Obstacle::Type::Box)
            closest = local.cwiseMax(-s.half).cwiseMin(s.half);
        else  // a cylinder along its local z
        {
            const double rho = std::hypot(local.x(), local.y());
            const double scale = rho > s.radius ? s.radius / rho : 1.0;
            closest = Eigen::Vector3d(local.x() * scale, local.y() * scale,
                                      std::clamp(local.z(), -s.half.z(), s.half.z()));
        }
        const double d = (local - closest).norm();
        nearest = d > 0 ? Eigen::Vector3d(s.center + s.toLocal.transpose() * closest) : p;
        return d;
    }
}  // namespace ompl_hnt
