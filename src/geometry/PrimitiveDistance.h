#pragma once

// Library-internal: closed-form distances from points to the solid primitives of a 3-D world, for the
// sphere-model fast path of UrdfRobot (FCL stays the reference, and the path for meshes).

#include <Eigen/Core>
#include <memory>
#include <vector>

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
        };

        /** \brief The world's obstacles in closed form, or null when the world is 2-D or holds a mesh. */
        static std::unique_ptr<const PrimitiveDistance> of(int dimension,
                                                           const std::vector<Obstacle>& obstacles);

        std::size_t size() const { return shapes_.size(); }
        const Shape& shape(std::size_t i) const { return shapes_[i]; }

        /** \brief Distance from \e p to shape \e i: 0 inside; \e nearest receives the nearest point of the
            shape (p itself inside). */
        double distance(std::size_t i, const Eigen::Vector3d& p, Eigen::Vector3d& nearest) const;

        /** \brief Whether the ball of radius \e r about \e p touches shape \e i (distance(i, p) <= r). */
        bool touches(std::size_t i, const Eigen::Vector3d& p, double r) const;

      private:
        std::vector<Shape> shapes_;
    };
}  // namespace ompl_hnt
