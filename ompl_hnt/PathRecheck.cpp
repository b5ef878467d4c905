#include "PathRecheck.h"

#include <cmath>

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
        : reference_(referenceScene(scene, sceneArgument, robot)),
          ownScene_(reference_ == scene),
          step_(kResolution * scene->bounds().extents().norm())
    {
    }

    bool PathRecheck::collides(const std::vector<Eigen::VectorXd>& path) const
    {
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            const auto n = static_cast<std::size_t>(std::ceil((path[i + 1] - path[i]).norm() / step_));
            for (std::size_t k = 0; k <= n; ++k)
            {
                const double f = n > 0 ? static_cast<double>(k) / static_cast<double>(n) : 0.0;
                if (!reference_->isValid(path[i] + f * (path[i + 1] - path[i])))
                    return true;
            }
        }
        return false;
    }

    std::string PathRecheck::checker() const
    {
        return ownScene_ ? "the scene's (FCL)" : "FCL";
    }
}  // namespace ompl_hnt::cli
