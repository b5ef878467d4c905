#pragma once

// Library-internal: closed-form distances from points to the solid primitives of a 3-D world, for the
// sphere-model fast path of UrdfRobot (FCL stays the reference); a mesh among them is searched through its
// own bounding-volume hierarchy (TriangleBvh), one robot sphere at a time, behind its bounding ball.

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "geometry/TriangleBvh.h"
#include "ompl_hnt/geometry/CollisionWorld.h"
#include "ompl_hnt/geometry/Obstacle.h"

namespace ompl_hnt
{
    class PrimitiveDistance
    {
      public:
        /** \brief One obstacle in the form its closed form needs. */
        struct Shape
        {
            Obstacle::Type type = Obstacle::Type::Box;
            Eigen::Vector3d center = Eigen::Vector3d::Zero();
            Eigen::Matrix3d toLocal =
                Eigen::Matrix3d::Identity();  ///< world -> shape frame (the transposed rotation)
            Eigen::Vector3d half =
                Eigen::Vector3d::Zero();  ///< box: half sides; cylinder: (radius, radius, half height)
            double radius = 0;            ///< sphere and cylinder
            double bound = 0;             ///< radius of a ball about center that holds the shape
            std::shared_ptr<const TriangleBvh> mesh;  ///< a mesh (its triangles in world coordinates)
        };

        /** \brief The world's obstacles in closed form (meshes through FCL), or null when the world is 2-D.
         */
        static std::unique_ptr<const PrimitiveDistance> of(int dimension,
                                                           const std::vector<Obstacle>& obstacles);

        std::size_t size() const { return shapes_.size(); }
        const Shape& shape(std::size_t i) const { return shapes_[i]; }

        /** \brief Distance from the ball of radius \e r about \e p to shape \e i: distance(i, p) - r, 0
            inside (a mesh is a surface, as CollisionWorld has it);
            \e nearest receives the nearest point of the shape. A distance of \e below or more may be
            reported as \e below, \e nearest then unset: a mesh that far is not searched. */
        double ballDistance(std::size_t i, const Eigen::Vector3d& p, double r, Eigen::Vector3d& nearest,
                            double below = std::numeric_limits<double>::infinity()) const;

        /** \brief Whether the ball of radius \e r about \e p touches shape \e i (ballDistance() <= 0). */
        bool touches(std::size_t i, const Eigen::Vector3d& p, double r) const;

      private:
        /** \brief Distance from \e p to primitive \e i (not a mesh): 0 inside; \e nearest receives the
            nearest point of the shape (p itself inside). */
        double distance(std::size_t i, const Eigen::Vector3d& p, Eigen::Vector3d& nearest) const;
        /** \brief ballDistance() of a mesh. */
        double meshDistance(const Shape& s, const Eigen::Vector3d& p, double r, Eigen::Vector3d& nearest,
                            double below) const;

        std::vector<Shape> shapes_;
    };
}  // namespace ompl_hnt
