#pragma once

// Library-internal: FCL geometry shared by CollisionWorld and UrdfRobot (FCL stays out of public headers).

#include <fcl/fcl.h>

#include <memory>
#include <vector>

#include "ompl_hnt/geometry/CollisionWorld.h"
#include "ompl_hnt/geometry/Obstacle.h"

namespace ompl_hnt
{
    /** \brief The FCL shape of an obstacle in its own frame; 2D shapes are prisms extruded far along z.
        Throws ArgumentError on a degenerate shape or a mesh in 2D. */
    std::shared_ptr<fcl::CollisionGeometryd> makeFclGeometry(int dimension, const Obstacle& obstacle);

    /** \brief Where makeFclGeometry()'s shape sits: centre and rotation (identity for meshes, whose vertices
        are already placed; no rotation in 2D). */
    fcl::Transform3d fclPose(int dimension, const Obstacle& obstacle);

    struct CollisionWorld::Fcl
    {
        std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
        fcl::DynamicAABBTreeCollisionManagerd manager;
    };
}  // namespace ompl_hnt
