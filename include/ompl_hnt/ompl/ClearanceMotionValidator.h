#pragma once

#include <ompl/base/MotionValidator.h>
#include <memory>

#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief Motion validation by the scene's MotionCheck (Scene::isSegmentValid,
        Scene::segmentValidFraction). Exact, by sphere tracing: unlike a discrete check it cannot step over a
        thin wall or a corner, and a point whose free step falls below \e tolerance counts as a collision
        (conservative). Discrete: the states OMPL's DiscreteMotionValidator checks at the resolution, in
        batches (a sphere-model arm checks a SIMD vector of them at once). */
    class ClearanceMotionValidator : public ompl::base::MotionValidator
    {
      public:
        ClearanceMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                 std::shared_ptr<const Scene> scene, double tolerance);

        bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
        bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                         std::pair<ompl::base::State*, double>& lastValid) const override;

      private:
        std::shared_ptr<const Scene> scene_;
        double tolerance_;
    };
}  // namespace ompl_hnt
