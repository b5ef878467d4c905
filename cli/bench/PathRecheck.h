#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "CommonOptions.h"
#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt::cli
{
    /** \brief bench's second look at every successful path: FCL's collision checks (an arm's sphere model
        checked with FCL's distances instead of the closed forms the planners used) at states
        kResolution of the space's extent apart, ten times finer than MoveIt's default; for an arm at least
        kArmStatesPerUnit per radian (32 times VAMP's resolution), where that is finer. */
    class PathRecheck
    {
      public:
        static constexpr double kResolution = 5e-4;
        static constexpr double kArmStatesPerUnit = 1024;

        /** \brief For paths planned in \e scene, loaded from \e sceneArgument with \e robot. */
        PathRecheck(const std::shared_ptr<const Scene>& scene, const std::string& sceneArgument,
                    const RobotArguments& robot);

        /** \brief Whether a state of \e path, taken at the recheck's resolution along it, is invalid. */
        bool collides(const std::vector<Eigen::VectorXd>& path) const;

        /** \brief What checks: "FCL", or "the scene's (FCL)" when the scene's own checks are FCL's. */
        std::string checker() const;

        /** \brief Its discrete check, as MotionCheck names it ("discrete:0.0005", "discrete/1024"). */
        std::string motionCheck() const { return reference_->motionCheck().name(); }

      private:
        std::shared_ptr<const Scene> reference_;  ///< checking motions discretely
        bool ownScene_;
    };
}  // namespace ompl_hnt::cli
