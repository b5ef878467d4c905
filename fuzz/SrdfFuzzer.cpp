// SRDF files: the disable_collisions pairs and the virtual joints.
#include "FuzzInput.h"
#include "ompl_hnt/robot/UrdfRobot.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_hnt::fuzz::parseFile(data, size, ".srdf",
                                     [](const std::string& path)
                                     {
                                         ompl_hnt::loadDisabledCollisions(path);
                                         ompl_hnt::loadVirtualJoints(path);
                                     });
}
