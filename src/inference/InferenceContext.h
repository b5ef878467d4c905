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

        /** A motion with both ends inside the free ball of radius \e ball about \e centre needs no further
            check (the ball is convex); one free ball serves a whole rollout. */
        bool certainlyValid(const Eigen::VectorXd& centre, double ball, const Eigen::VectorXd& a,
                            const Eigen::VectorXd& b) const
        {
            return ((a - centre).norm() < ball && (b - centre).norm() < ball) || valid(a, b);
        }
    };
}  // namespace ompl_hnt
