#pragma once

#include <ompl/base/StateValidityChecker.h>
#include <memory>

#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief OMPL state validity for a Scene: inside the bounds and clearance > 0, with exact clearance
        (FCL distance) reported to planners that use it. */
    class SceneValidityChecker : public ompl::base::StateValidityChecker
    {
      public:
        SceneValidityChecker(const ompl::base::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene);

        bool isValid(const ompl::base::State* state) const override;
        bool isValid(const ompl::base::State* state, double& dist) const override;
        double clearance(const ompl::base::State* state) const override;

        const Scene& scene() const { return *scene_; }

      private:
        Eigen::VectorXd toVector(const ompl::base::State* state) const;

        std::shared_ptr<const Scene> scene_;
    };
}  // namespace ompl_hnt
