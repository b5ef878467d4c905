#pragma once

#include "ompl_hnt/inference/FieldInference.h"

namespace ompl_hnt
{
    /** \brief What every query of one FieldInference::plan() call shares: the options, the roadmap, the
        caller's motion check, free radius and cost, and the step (internal to the inference layer). */
    struct InferenceContext
    {
        const InferenceOptions& options;
        const SphereRoadmap* roadmap;  ///< null: no rescue, no guided walk
        const FieldInference::MotionCheck& motionValid;
        const FieldInference::Clearance& clearance;  ///< null: every motion is asked of motionValid
        const FieldInference::MotionCost& cost;      ///< null: length
        double step;                                 ///< the longest action

        bool valid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const { return motionValid(a, b); }

        /** A motion inside the free ball around its start needs no further check. */
        bool certainlyValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
        {
            return (clearance && (b - a).norm() < clearance(a)) || valid(a, b);
        }
    };
}  // namespace ompl_hnt
