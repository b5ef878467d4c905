#pragma once

#include <memory>
#include <string>

#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief Loads a scene from a spec: a Moving AI map ("*.map"), a JSON scene file ("*.json"), an SDFormat
        world or model ("*.sdf", "*.world": loadSdfScene()), or a generator string
       ("gen:rooms2d?rows=3&cols=3&seed=1", see Generators.h). \e robotRadius is the point robot's radius
       for maps and SDF files; a JSON scene gives it in its "robot" and a generator as radius=..., so a
       nonzero value for those is an ArgumentError. Throws FileError for unreadable or malformed files and
       ArgumentError for bad values. */
    std::shared_ptr<const Scene> loadScene(const std::string& spec, double robotRadius = 0.0);

    /** \brief A Moving AI octile map: '.', 'G' and 'S' are free, any other character blocks its unit
        cell. Bounds are [0, width] x [0, height]; the robot is a point of radius \e robotRadius. */
    std::shared_ptr<const Scene> loadMovingAIMap(const std::string& path, double robotRadius = 0.0);

    /** \brief A JSON scene: {"dimension": 2|3, "bounds": [[lo,hi],...], "robot": {"type": "point",
        "radius": r}, "obstacles": [{"type": "box"|"sphere"|"cylinder"|"mesh", ...}]}. Mesh paths are
        relative to the scene file. Errors name the file, line or field. */
    std::shared_ptr<const Scene> loadSceneFile(const std::string& path);

    /** \brief The JSON scene file of \e scene, which loadSceneFile() reads back into a scene of the same
        fingerprint: how a generated scene or a Moving AI map (its merged rectangles) is edited as text. Only
        a point robot among boxes, spheres and cylinders that are not rotated; anything else is an
        ArgumentError naming it. */
    std::string sceneFileText(const Scene& scene);

    /** \brief sceneFileText() written to \e path atomically (FileError when it cannot be written). */
    void saveSceneFile(const Scene& scene, const std::string& path);

    class UrdfRobot;

    /** \brief A robot arm among obstacles: the configuration space is the robot's active joints with their
        limits, the obstacles come from \e obstacles: a MoveIt planning-scene YAML (".yaml"/".yml", see
        loadPlanningScene()), a 3D JSON scene (its obstacles; its robot is ignored), an SDF world or model
        (loadSdfObstacles()), or "" for none.
        A planar base (UrdfRobot::hasPlanarBase()) moves within the obstacles' box in x and y. The scene is
        named "<obstacles> + <robot name>". */
    std::shared_ptr<const Scene> loadArmScene(std::shared_ptr<const UrdfRobot> robot,
                                              const std::string& obstacles);
}  // namespace ompl_hnt
