#pragma once

// Library-internal: closed-form distances from points to the solid primitives of a world, for the nearest
// obstacle of a point (CollisionWorld::distance, through a box hierarchy of the shapes) and the sphere-model
// fast path of UrdfRobot (FCL stays the reference); a mesh among them is searched through its own hierarchy
// of triangles (TriangleBvh).

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "geometry/BoxHierarchy.h"
#include "geometry/FlatObstacle.h"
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

        /** \brief The world's obstacles in closed form; in a 2-D world (\e dimension 2) flat shapes in the
            z = 0 plane, whose distances to points of that plane are the planar ones. */
        PrimitiveDistance(int dimension, const std::vector<Obstacle>& obstacles);

        /** \brief Distance from \e p to the nearest shape: 0 inside a solid one (a mesh is a surface), +inf
            without shapes; \e nearest, when given, receives the nearest point of that shape (p inside). */
        double pointDistance(const Eigen::Vector3d& p, Eigen::Vector3d* nearest = nullptr) const;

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
        /** \brief The shapes as plain floats, for the SIMD core of sphere robots; null in a 2-D world or
            when a mesh is among them (the core tests primitives only). */
        const std::vector<FlatObstacle>* flat() const { return hasFlat_ ? &flat_ : nullptr; }

      private:
        /** \brief Distance from \e p to primitive \e i (not a mesh): 0 inside; \e nearest receives the
            nearest point of the shape (p itself inside). */
        double distance(std::size_t i, const Eigen::Vector3d& p, Eigen::Vector3d& nearest) const;
        /** \brief ballDistance() of a mesh. */
        double meshDistance(const Shape& s, const Eigen::Vector3d& p, double r, Eigen::Vector3d& nearest,
                            double below) const;

        std::vector<Shape> shapes_;
        BoxHierarchy hierarchy_;  ///< over the shapes' boxes
        std::vector<FlatObstacle> flat_;
        bool hasFlat_ = false;
    };
}  // namespace ompl_hnt
