#include "ompl_hnt/scene/SceneLoader.h"

#include <cmath>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/Generators.h"
#include "ompl_hnt/scene/PlanningSceneFile.h"
#include "ompl_hnt/scene/SdfWorld.h"

namespace ompl_hnt
{
    namespace
    {
        bool endsWith(const std::string& s, const std::string& suffix)
        {
            return s.size() >= suffix.size() &&
                   s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
        }

        /** The robot's joint limits, a planar base's x and y narrowed to the obstacles' box. */
        Bounds armBounds(const UrdfRobot& robot, const CollisionWorld& world)
        {
            if (!robot.hasPlanarBase() || world.obstacles().empty())
                return robot.jointBounds();
            Eigen::Vector3d lo, hi;
            world.boundingBox(lo, hi);
            Eigen::VectorXd boundsLo = robot.jointBounds().lo(), boundsHi = robot.jointBounds().hi();
            boundsLo.head<2>() = boundsLo.head<2>().cwiseMax(lo.head<2>());
            boundsHi.head<2>() = boundsHi.head<2>().cwiseMin(hi.head<2>());
            return Bounds(boundsLo, boundsHi);
        }
    }  // namespace

    std::shared_ptr<const Scene> loadScene(const std::string& spec, double robotRadius)
    {
        if (!std::isfinite(robotRadius) || robotRadius < 0)
            throw ArgumentError("scene '" + spec + "': the robot radius must be finite and >= 0");
        const bool generated = spec.rfind("gen:", 0) == 0;
        if (robotRadius > 0 && (generated || endsWith(spec, ".json")))
            throw ArgumentError("scene '" + spec + "': " +
                                (generated ? "a generator takes its robot radius as radius=..."
                                           : "a JSON scene gives its robot radius in \"robot\"") +
                                ", not as a separate value");
        if (generated)
            return generateScene(spec);
        if (endsWith(spec, ".map"))
            return loadMovingAIMap(spec, robotRadius);
        if (endsWith(spec, ".json"))
            return loadSceneFile(spec);
        if (endsWith(spec, ".sdf") || endsWith(spec, ".world"))
            return loadSdfScene(spec, robotRadius);
        throw ArgumentError("scene '" + spec +
                            "': expected a .map, .json, .sdf or .world file, or a gen:... generator string");
    }

    std::shared_ptr<const Scene> loadArmScene(std::shared_ptr<const UrdfRobot> robot,
                                              const std::string& obstacles)
    {
        if (!robot)
            throw ArgumentError("arm scene: no robot");
        std::vector<Obstacle> world;
        if (endsWith(obstacles, ".yaml") || endsWith(obstacles, ".yml"))
            world = loadPlanningScene(obstacles);
        else if (endsWith(obstacles, ".json"))
        {
            const auto scene = loadSceneFile(obstacles);
            if (scene->world().dimension() != 3)
                throw ArgumentError("arm scene '" + obstacles + "': the JSON scene must be 3D");
            world = scene->world().obstacles();
        }
        else if (endsWith(obstacles, ".sdf") || endsWith(obstacles, ".world"))
            world = loadSdfObstacles(obstacles).obstacles;
        else if (!obstacles.empty())
            throw ArgumentError("arm scene '" + obstacles +
                                "': expected a planning-scene .yaml, a 3D .json or an SDF .sdf/.world file");
        const std::string name =
            (obstacles.empty() ? std::string("empty") : obstacles) + " + " + robot->name();
        auto collisionWorld = std::make_shared<CollisionWorld>(3, std::move(world));
        return std::make_shared<Scene>(name, armBounds(*robot, *collisionWorld), collisionWorld, robot);
    }
}  // namespace ompl_hnt
