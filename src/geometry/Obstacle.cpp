#include "ompl_hnt/geometry/Obstacle.h"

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

    std::pair<Eigen::Vector3d, Eigen::Vector3d> Obstacle::aabb() const
    {
        switch (type)
        {
            case Type::Box:
                return {center - 0.5 * size, center + 0.5 * size};
            case Type::Sphere:
                return {center.array() - radius, center.array() + radius};
            case Type::Cylinder:
            {
                const Eigen::Vector3d half(radius, radius, 0.5 * height);
                return {center - half, center + half};
            }
            case Type::Mesh:
            {
                Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
                Eigen::Vector3d hi = -lo;
                for (const auto& v : mesh->vertices)
                {
                    lo = lo.cwiseMin(v);
                    hi = hi.cwiseMax(v);
                }
                return {lo, hi};
            }
        }
        return {center, center};
    }
}  // namespace ompl_hnt
