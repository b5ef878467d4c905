// JSON scene files (bounds, robot, boxes, spheres, cylinders, meshes).
#include "FuzzInput.h"
#include "ompl_hnt/scene/SceneLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_hnt::fuzz::parseFile(data, size, ".json",
                                     [](const std::string& path) { ompl_hnt::loadScene(path); });
}
