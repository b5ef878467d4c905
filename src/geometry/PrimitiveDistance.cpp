#include "geometry/PrimitiveDistance.h"

#include "geometry/FclGeometry.h"

#include <algorithm>
#include <cmath>

namespace ompl_hnt
{
    namespace
    {
        std::shared_ptr<const fcl::CollisionObjectd> placedMesh(const Obstacle& o)
        {
            auto object = std::make_shared<fcl::CollisionObjectd>(makeFclGeometry(3, o), fclPose(3, o));
            object->computeAABB();
            return object;
        }
    }  // namespace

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
                    s.mesh = placedMesh(o);
                    s.center = 0.5 * (s.mesh->getAABB().min_ + s.mesh->getAABB().max_);
                    s.half = 0.5 * (s.mesh->getAABB().max_ - s.mesh->getAABB().min_);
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
        return ballDistance(i, p, r, nearest) <= 0;
    }

    double PrimitiveDistance::ballDistance(std::size_t i, const Eigen::Vector3d& p, double r,
                                           Eigen::Vector3d& nearest) const
    {
        const Shape& s = shapes_[i];
        return s.mesh ? meshDistance(s, p, r, nearest) : distance(i, p, nearest) - r;
    }

    double PrimitiveDistance::meshDistance(const Shape& s, const Eigen::Vector3d& p, double r,
                                           Eigen::Vector3d& nearest) const
    {
        const fcl::CollisionObjectd ball(std::make_shared<fcl::Sphered>(r),
                                         fcl::Transform3d(Eigen::Translation3d(p)));
        // FCL's distance between a shape and a mesh it penetrates is not defined: collide first.
        fcl::CollisionResultd contact;
        if (fcl::collide(&ball, s.mesh.get(), fcl::CollisionRequestd(), contact) > 0)
        {
            nearest = p;
            return 0.0;
        }
        fcl::DistanceResultd result;
        fcl::distance(&ball, s.mesh.get(), fcl::DistanceRequestd(true), result);
        nearest = result.nearest_points[1];
        return result.min_distance;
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
