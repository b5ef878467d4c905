#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

namespace ompl_hnt
{
    /** \brief A triangle surface in world coordinates (meshes are surfaces, not solids: a point inside a
        closed mesh is at its distance from the surface). */
    struct TriangleMesh
    {
        std::vector<Eigen::Vector3d> vertices;
        std::vector<std::array<int, 3>> triangles;
    };

    /** \brief One obstacle of a scene, described in world coordinates. In a 2D scene only x and y of
        \c center and \c size are used: a box is a rectangle, a sphere or cylinder is a disc. Cylinders
        stand along z, then turn by \c rotation about their centre (3D only; 2D scenes and the pictures
        ignore it). */
    struct Obstacle
    {
        enum class Type
        {
            Box,
            Sphere,
            Cylinder,
            Mesh
        };

        Type type = Type::Box;
        Eigen::Vector3d center = Eigen::Vector3d::Zero();
        Eigen::Vector3d size = Eigen::Vector3d::Zero();          ///< full side lengths of a box
        double radius = 0.0;                                     ///< sphere and cylinder
        double height = 0.0;                                     ///< cylinder, along z
        Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< box and cylinder orientation (3D)
        std::shared_ptr<const TriangleMesh> mesh;                ///< mesh, already scaled and placed

        static Obstacle box(const Eigen::Vector3d& center, const Eigen::Vector3d& size);
        static Obstacle sphere(const Eigen::Vector3d& center, double radius);
        static Obstacle cylinder(const Eigen::Vector3d& center, double radius, double height);
        static Obstacle triangleMesh(std::shared_ptr<const TriangleMesh> mesh);

        /** \brief A bound on the largest |coordinate| of any of its points (NaN where a number is not
            finite): a scene refuses an obstacle that reaches beyond Bounds::kLargestCoordinate, whose squared
            distances would overflow FCL's box tree. */
        double reach() const;
    };
}  // namespace ompl_hnt
