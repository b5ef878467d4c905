// MoveIt motion-plan-request YAML (start_state and goal_constraints), read for the planar3 arm.
#include <memory>

#include "FuzzInput.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/PlanningSceneFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const auto robot = []
    {
        ompl_hnt::UrdfRobotOptions options;
        options.urdf = OMPL_HNT_ROBOTS_DIR "/planar3.urdf";
        return std::make_shared<ompl_hnt::UrdfRobot>(options);
    }();
    return ompl_hnt::fuzz::parseFile(
        data, size, ".yaml", [](const std::string& path) { ompl_hnt::loadMotionPlanRequest(path, *robot); });
}
