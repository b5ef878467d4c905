#include "geometry/PrimitiveDistance.h"

#include <algorithm>
#include <cmath>

namespace ompl_hnt
{
    std::unique_ptr<const PrimitiveDistance> PrimitiveDistance::of(int dimension,
                                                                   const std::vector<Obstacle>& obstacles)
    {
        if (dimension != 3)
            return nullptr;
        auto out = std::make_unique<PrimitiveDistance>();
        for (const Obstacle& o : obstacles)
        {
            Shape s;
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
            s.bound = s.half.norm();
            out->shapes_.push_back(s);
        }
        return out;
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
