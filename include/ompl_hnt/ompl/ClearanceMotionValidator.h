#pragma once

#include <ompl/base/MotionValidator.h>
#include <memory>

#include "ompl_hnt/geometry/Scene.h"

namespace ompl_hnt
{
    /** \brief Exact motion validation by sphere tracing: at each point of the segment the robot's free
        radius (from its clearance) is collision-free, so the check jumps ahead by that radius. Unlike
        a discrete check it cannot step over a thin wall or a corner. A point whose clearance falls below
        \e tolerance counts as a collision (conservative). */
    class ClearanceMotionValidator : public ompl::base::MotionValidator
    {
      public:
        ClearanceMotionValidator(const ompl::base::SpaceInformationPtr& si,
                                 std::shared_ptr<const Scene> scene, double tolerance);

        bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
        bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                         std::pair<ompl::base::State*, double>& lastValid) const override;

        /** \brief The segment a -> b in scene coordinates; returns the fraction of it that is valid (1 when
            all of it). */
        double validFraction(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

      private:
        std::shared_ptr<const Scene> scene_;
        double tolerance_;
    };
}  // namespace ompl_hnt
