#include "ompl_hnt/geometry/Obstacle.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_hnt
{
    Obstacle Obstacle::box(const Eigen::Vector3d& center, const Eigen::Vector3d& size)
    {
        Obstacle o;
        o.type = Type::Box;
        o.center = center;
        o.size = size;
        return o;
    }

    Obstacle Obstacle::sphere(const Eigen::Vector3d& center, double radius)
    {
        Obstacle o;
        o.type = Type::Sphere;
        o.center = center;
        o.radius = radius;
        return o;
    }

    Obstacle Obstacle::cylinder(const Eigen::Vector3d& center, double radius, double height)
    {
        Obstacle o;
        o.type = Type::Cylinder;
        o.center = center;
        o.radius = radius;
        o.height = height;
        return o;
    }

    Obstacle Obstacle::triangleMesh(std::shared_ptr<const TriangleMesh> mesh)
    {
        Obstacle o;
        o.type = Type::Mesh;
        o.mesh = std::move(mesh);
        return o;
    }

    double Obstacle::reach() const
    {
        double extent = 0.0;  // from the centre, in any direction
        switch (type)
        {
            case Type::Box:
                extent = 0.5 * size.norm();
                break;
            case Type::Sphere:
                extent = radius;
                break;
            case Type::Cylinder:
                extent = std::hypot(radius, 0.5 * height);
                break;
            case Type::Mesh:
            {
                double farthest = 0.0;
                for (const Eigen::Vector3d& v : mesh->vertices)
                {
                    if (!v.allFinite())
                        return std::numeric_limits<double>::quiet_NaN();
                    farthest = std::max(farthest, v.cwiseAbs().maxCoeff());
                }
                return farthest;
            }
        }
        const double r = center.cwiseAbs().maxCoeff() + std::abs(extent);
        return std::isfinite(r) ? r : std::numeric_limits<double>::quiet_NaN();
    }
}  // namespace ompl_hnt
