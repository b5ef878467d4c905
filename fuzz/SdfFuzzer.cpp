// SDFormat worlds and models: SDFormat's parser, then the poses, geometry and mesh URIs read into obstacles.
#include "FuzzInput.h"
#include "ompl_hnt/scene/SdfWorld.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_hnt::fuzz::parseFile(data, size, ".sdf",
                                     [](const std::string& path) { ompl_hnt::loadSdfObstacles(path); });
}
