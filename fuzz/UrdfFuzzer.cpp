// URDF robots: links, joints, limits and collision geometry (urdfdom, then the robot's own checks).
#include "FuzzInput.h"
#include "ompl_hnt/robot/UrdfRobot.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    return ompl_hnt::fuzz::parseFile(data, size, ".urdf",
                                     [](const std::string& path)
                                     {
                                         ompl_hnt::UrdfRobotOptions options;
                                         options.urdf = path;
                                         ompl_hnt::UrdfRobot robot(options);
                                     });
}
