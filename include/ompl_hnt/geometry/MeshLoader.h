#pragma once

#include <Eigen/Core>
#include <string>

#include "ompl_hnt/geometry/Obstacle.h"

namespace ompl_hnt
{
    /** \brief Whether \e scale can scale a mesh: finite and non-zero on every axis. The files that scale a
        mesh (URDF, JSON scene, SDF) check it first, so their errors name themselves, not only the mesh. */
    bool isMeshScale(const Eigen::Vector3d& scale);

    /** \brief Reads an STL, OBJ or DAE (anything assimp reads) as one triangle surface, node transforms
        applied, then scaled by \e scale and moved by \e position. Throws FileError naming the file when it
        cannot be read or holds no triangles, or the scale is zero or not finite on an axis. */
    TriangleMesh loadMesh(const std::string& path, const Eigen::Vector3d& scale,
                          const Eigen::Vector3d& position);
}  // namespace ompl_hnt
