#include "PathRecheck.h"

#include "ompl_hnt/robot/UrdfRobot.h"

namespace ompl_hnt::cli
{
    namespace
    {
        std::shared_ptr<const Scene> referenceScene(const std::shared_ptr<const Scene>& scene,
                                                    const std::string& sceneArgument,
                                                    const RobotArguments& robot)
        {
            const auto* arm = dynamic_cast<const UrdfRobot*>(&scene->robot());
            if (!arm || !arm->isSphereModel())
                return scene;
            RobotArguments fcl = robot;
            fcl.sphereModel = false;
            return loadCliScene(sceneArgument, fcl);
        }
    }  // namespace

    PathRecheck::PathRecheck(const std::shared_ptr<const Scene>& scene, const std::string& sceneArgument,
                             const RobotArguments& robot)
    {
        const auto reference = referenceScene(scene, sceneArgument, robot);
        ownScene_ = reference == scene;
        const double extent = scene->bounds().extents().norm();
        const bool arm = dynamic_cast<const UrdfRobot*>(&scene->robot()) != nullptr;
        reference_ = reference->withMotionCheck(arm && kResolution * extent > 1.0 / kArmStatesPerUnit
                                                    ? MotionCheck::statesPerUnit(kArmStatesPerUnit)
                                                    : MotionCheck::discrete(kResolution));
    }

    bool PathRecheck::collides(const std::vector<Eigen::VectorXd>& path) const
    {
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
            if (!reference_->isSegmentValid(path[i], path[i + 1]))
                return true;
        return false;
    }

    std::string PathRecheck::checker() const
    {
        return ownScene_ ? "the scene's (FCL)" : "FCL";
    }
}  // namespace ompl_hnt::cli
