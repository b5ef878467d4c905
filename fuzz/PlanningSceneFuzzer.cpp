// MoveIt planning-scene YAML (world.collision_objects with primitives and poses).
#include "FuzzInput.h"
#include "ompl_hnt/scene/PlanningSceneFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_hnt::fuzz::parseFile(data, size, ".yaml",
                                     [](const std::string& path) { ompl_hnt::loadPlanningScene(path); });
}
