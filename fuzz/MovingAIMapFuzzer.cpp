// Moving AI .map files (header, then rows of cells).
#include "FuzzInput.h"
#include "ompl_hnt/scene/SceneLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_hnt::fuzz::parseFile(data, size, ".map",
                                     [](const std::string& path) { ompl_hnt::loadScene(path); });
}
