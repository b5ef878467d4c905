#include "ompl_hnt/ompl/SpaceInformationScene.h"

#include "ompl/SpaceInformationRobot.h"
#include "ompl_hnt/geometry/CollisionWorld.h"
#include "ompl_hnt/ompl/SceneSpace.h"

namespace ompl_hnt
{
    std::shared_ptr<const Scene> makeScene(const ompl::base::SpaceInformationPtr& si)
    {
        auto robot = std::make_shared<const SpaceInformationRobot>(si);
        Scene scene(kSpaceInformationSceneName, realVectorBounds(*si->getStateSpace(), "makeScene"),
                    std::make_shared<const CollisionWorld>(3, std::vector<Obstacle>{}), robot);
        return scene.withMotionCheck(MotionCheck::discrete(si->getStateValidityCheckingResolution()));
    }

    TrainedField trainTimeField(const ompl::base::SpaceInformationPtr& si, PipelineOptions options)
    {
        return trainTimeField(makeScene(si), std::move(options));
    }
}  // namespace ompl_hnt
