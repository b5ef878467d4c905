#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ompl_hnt/inference/InferenceOptions.h"
#include "ompl_hnt/inference/PathShortcut.h"
#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/scene/Query.h"

namespace ompl_hnt
{
    /** \brief What one query produced: a path of states joined by valid straight motions, from the start to
        the goal when \c reached, else the start's valid prefix that ends nearest the goal. */
    struct InferenceResult
    {
        std::vector<Eigen::VectorXd> path;
        bool reached = false;
        std::size_t steps = 0;      ///< MPC or gradient steps taken (all fronts)
        std::size_t fallbacks = 0;  ///< guided: times a subgoal was taken straight instead of by MPC
        std::size_t rescues = 0;    ///< field: 1 when the roadmap's route finished what the field began
        Eigen::VectorXd rescuedAt;  ///< field: where the start's end stood when rescued (empty: never)
        Eigen::VectorXd rescuedTo;  ///< field: where the goal's end stood then (the route's other end)
        std::size_t rejected = 0;   ///< rollouts (or gradient steps) that left free space
        std::string note;  ///< what changed how it was planned (no roadmap route; planned again), or empty
    };

    /** \brief Sampling-based MPC (MPPI-style) and gradient descent on a learned time field, for many
        queries at once: every iteration evaluates the rollout ends of all active queries in one batched
        network call (the modes' state machine is src/inference/QueryRun.h, the sampler Mppi.h). Motions are
       checked with \e motionValid (the OMPL planner passes the space's motion validator), so every path it
       returns is valid by construction. Not thread-safe; cheap to build. */
    class FieldInference
    {
      public:
        using MotionCheck = MotionValidity;
        using Clearance = std::function<double(const Eigen::VectorXd&)>;
        using Stop = std::function<bool()>;
        /// The cost of the straight motion a -> b in the problem's objective (length when not given).
        using MotionCost = MotionCostFunction;

        /** \brief \e roadmap may be null except for Inference::Guided (ArgumentError); Inference::Field
           without one never rescues. \e clearance, when given, must be a lower bound of the distance to the
           nearest obstacle (0 in collision): a motion shorter than the clearance at its start is then free
           without asking \e motionValid, and MPC steps grow to half the clearance where that is more than the
           step (open space is crossed in a few steps). \e cost, when given, is what shortcuts must not
           increase (a straight shortcut always shortens, but under travel time it may cross slow space). */
        FieldInference(std::shared_ptr<const TimeField> field, std::shared_ptr<const SphereRoadmap> roadmap,
                       MotionCheck motionValid, InferenceOptions options, Clearance clearance = nullptr,
                       MotionCost cost = nullptr);

        /** \brief Plans every query until each is done or \e stop() returns true. */
        std::vector<InferenceResult> plan(const std::vector<Query>& queries, const Stop& stop) const;

        const InferenceOptions& options() const { return options_; }

      private:
        /** A reached path after relaxPath() in the objective, its moves as long as an MPC step. */
        std::vector<Eigen::VectorXd> relaxed(std::vector<Eigen::VectorXd> path, const Stop& stop) const;

        std::shared_ptr<const TimeField> field_;
        std::shared_ptr<const SphereRoadmap> roadmap_;
        MotionCheck motionValid_;
        Clearance clearance_;
        MotionCost cost_;
        InferenceOptions options_;
        double step_;
    };
}  // namespace ompl_hnt
