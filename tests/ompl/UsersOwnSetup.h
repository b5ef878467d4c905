#pragma once

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl/TrainedBuilding.h"

// A user's own OMPL setup of the trained building, as OMPL's planner tests write one.
namespace ompl_hnt::test
{
    /** A user's own checker, as OMPL's planner tests write one: inside the bounds the scene's verdict, but
        the band within 1 of the bounds free (a map without outer walls); a state outside the bounds is
       counted (a grid checker would read past its grid). */
    class BoundsWatchingChecker : public ob::StateValidityChecker
    {
      public:
        BoundsWatchingChecker(const ob::SpaceInformationPtr& si, std::shared_ptr<const Scene> scene)
            : ob::StateValidityChecker(si), scene_(std::move(scene))
        {
        }

        bool isValid(const ob::State* state) const override
        {
            if (!si_->satisfiesBounds(state))
            {
                ++outside;
                return false;
            }
            const auto* v = state->as<ob::RealVectorStateSpace::StateType>();
            const Eigen::Vector2d q(v->values[0], v->values[1]);
            const Bounds& b = scene_->bounds();
            const bool band = (q - b.lo()).minCoeff() < 1 || (b.hi() - q).minCoeff() < 1;
            return band || scene_->isValid(q);
        }

        mutable std::size_t outside = 0;

      private:
        std::shared_ptr<const Scene> scene_;
    };

    /** A user's own OMPL setup of the trained building: their RealVectorStateSpace, their checker and OMPL's
        discrete motion validator. */
    inline std::pair<ob::SpaceInformationPtr, std::shared_ptr<BoundsWatchingChecker>> usersOwnSetup()
    {
        const Trained& t = Trained::get();
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        ob::RealVectorBounds bounds(2);
        for (int i = 0; i < 2; ++i)
        {
            bounds.setLow(i, t.scene->bounds().lo()[i]);
            bounds.setHigh(i, t.scene->bounds().hi()[i]);
        }
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        auto checker = std::make_shared<BoundsWatchingChecker>(si, t.scene);
        si->setStateValidityChecker(checker);
        si->setup();
        return {si, checker};
    }
}  // namespace ompl_hnt::test
