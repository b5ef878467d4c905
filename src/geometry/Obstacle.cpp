#include "ompl_hnt/geometry/Obstacle.h"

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
}  // namespace ompl_hnt
