#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ompl_hnt/geometry/Obstacle.h"
#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief The collision geometry of an SDFormat file (SDFormat 12: a world, or a model file), in the
        world frame, as Gazebo places it. */
    struct SdfObstacles
    {
        std::vector<Obstacle> obstacles;  ///< boxes, spheres, cylinders and meshes (DAE, STL, OBJ via assimp)
        std::size_t planes = 0;           ///< plane collisions (ground planes), which are not obstacles
    };

    /** \brief Reads every model of \e path (nested models, every link's collisions; poses composed up to the
        world), static or not: the scene is what the file holds. Mesh URIs `model://NAME/...` are resolved
        against the file's folder and its ancestors, then the folders in GZ_SIM_RESOURCE_PATH and SDF_PATH;
        relative URIs against the file's folder; `<include>`d models the same way. Throws FileError naming
        the file (and line, where SDFormat says) for malformed SDF, the element for an unsupported geometry
        (capsule, ellipsoid, heightmap, a submesh), a mesh that cannot be found or read, or a file without
        any collision. */
    SdfObstacles loadSdfObstacles(const std::string& path);

    /** \brief An SDF world or model as a 3D scene for a point robot of radius \e robotRadius: its obstacles,
        within their bounding box (from the floor z = 0 where everything stands above it), whose heights the
        robot's centre keeps \e robotRadius away from (it flies between floor and wall tops). Throws
        ArgumentError when the robot does not fit in that height. */
    std::shared_ptr<const Scene> loadSdfScene(const std::string& path, double robotRadius = 0.0);
}  // namespace ompl_hnt
