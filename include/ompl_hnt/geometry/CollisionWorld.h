#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ompl_hnt/geometry/Obstacle.h"

namespace ompl_hnt
{
    class PrimitiveDistance;

    /** \brief The obstacles of a scene: in closed form behind a box hierarchy, for point distances and the
        library's sphere robots, and as FCL geometry in a dynamic AABB tree, for robots checked with FCL. 2D
        scenes live in the z = 0 plane (FCL's obstacles extruded far along z, so that its 3D distances equal
        the planar ones). Immutable once built; all queries are const and thread-safe. */
    class CollisionWorld
    {
      public:
        /** \brief Builds the FCL objects. \e dimension is the workspace dimension, 2 or 3. Throws
            ArgumentError on a mesh in 2D or a degenerate shape. */
        CollisionWorld(int dimension, std::vector<Obstacle> obstacles);
        ~CollisionWorld();
        CollisionWorld(const CollisionWorld&) = delete;
        CollisionWorld& operator=(const CollisionWorld&) = delete;

        int dimension() const { return dimension_; }
        const std::vector<Obstacle>& obstacles() const { return obstacles_; }

        /** \brief Distance from point \e p (z ignored in 2D) to the nearest obstacle: 0 inside a solid
            obstacle, +inf in an empty world. When \e nearest is given it receives the nearest obstacle
            point (p itself when inside). */
        double distance(const Eigen::Vector3d& p, Eigen::Vector3d* nearest = nullptr) const;

        /** \brief The smallest axis-aligned box around every obstacle (a rotated box's or cylinder's own box,
           a mesh's vertices); lo > hi in an empty world. In 2D only x and y mean anything. */
        void boundingBox(Eigen::Vector3d& lo, Eigen::Vector3d& hi) const;

        /** \brief FCL's side of the world, defined in the library-internal src/geometry/FclGeometry.h, for
           the library's own robots. */
        struct Fcl;
        const Fcl& fcl() const { return *fcl_; }

        /** \brief The obstacles in closed form (src/geometry/PrimitiveDistance.h), behind distance() and the
            library's sphere robots. */
        const PrimitiveDistance* primitives() const { return primitives_.get(); }

      private:
        /** \brief \e p with z = 0 in 2D, where every query lives in the plane. */
        Eigen::Vector3d planar(const Eigen::Vector3d& p) const;

        int dimension_;
        std::vector<Obstacle> obstacles_;
        std::unique_ptr<Fcl> fcl_;
        std::unique_ptr<const PrimitiveDistance> primitives_;
    };
}  // namespace ompl_hnt
