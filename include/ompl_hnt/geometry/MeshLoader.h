#pragma once

#include <Eigen/Core>
#include <string>

#include "ompl_hnt/geometry/Obstacle.h"

namespace ompl_hnt
{
    /** \brief Reads an STL, OBJ or DAE (anything assimp reads) as one triangle surface, node transforms
        applied, then scaled by \e scale and moved by \e position. Throws FileError naming the file when it
        cannot be read or holds no triangles, or the scale is zero or not finite on an axis. */
    TriangleMesh loadMesh(const std::string& path, const Eigen::Vector3d& scale,
                          const Eigen::Vector3d& position);
}  // namespace ompl_hnt
