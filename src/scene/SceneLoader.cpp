#include "ompl_hnt/scene/SceneLoader.h"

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
    }  // namespace

    std::shared_ptr<const Scene> loadScene(const std::string& spec)
    {
        if (spec.rfind("gen:", 0) == 0)
            return generateScene(spec);
        if (endsWith(spec, ".map"))
            return loadMovingAIMap(spec);
        if (endsWith(spec, ".json"))
            return loadSceneFile(spec);
        if (endsWith(spec, ".sdf") || endsWith(spec, ".world"))
            return loadSdfScene(spec);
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
        else if (!obstacles.empty())
            throw ArgumentError("arm scene '" + obstacles +
                                "': expected a planning-scene .yaml or a 3D .json file");
        const std::string name =
            (obstacles.empty() ? std::string("empty") : obstacles) + " + " + robot->name();
        return std::make_shared<Scene>(name, robot->jointBounds(),
                                       std::make_shared<CollisionWorld>(3, std::move(world)), robot);
    }
}  // namespace ompl_hnt
