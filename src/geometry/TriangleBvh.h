#pragma once

// Library-internal: exact distances from points to a triangle surface, through a bounding-volume hierarchy of
// axis-aligned boxes, for the sphere model's meshes. A query that gives a bound visits only the boxes nearer
// than it. (FCL's sphere-to-mesh distance leaves its result unset in some configurations far from contact.)

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <limits>
#include <vector>

#include "geometry/BoxHierarchy.h"
#include "ompl_hnt/geometry/Obstacle.h"

namespace ompl_hnt
{
    class TriangleBvh
    {
      public:
        /** \brief The hierarchy of \e mesh's triangles (degenerate ones included: they are segments or
            points). */
        explicit TriangleBvh(const TriangleMesh& mesh);

        /** \brief Distance from \e p to the nearest triangle, \e nearest its nearest point; when no triangle
            is nearer than \e below, returns \e below and leaves \e nearest unset. */
        double distance(const Eigen::Vector3d& p, Eigen::Vector3d& nearest,
                        double below = std::numeric_limits<double>::infinity()) const;

        /** \brief The box that holds every triangle (empty for a mesh without triangles). */
        const Eigen::AlignedBox3d& box() const { return hierarchy_.box(); }

      private:
        using Triangle = std::array<Eigen::Vector3d, 3>;

        std::vector<Triangle> triangles_;
        BoxHierarchy hierarchy_;
    };
}  // namespace ompl_hnt
