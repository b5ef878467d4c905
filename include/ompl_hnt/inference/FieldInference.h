#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"

namespace ompl_hnt
{
    /** \brief How a path is read from a time field.
        - \c Guided (default): the straight motion when the goal is in sight of the start and the cost is
          length; else the roadmap's quickest route as a chain of sphere subgoals. The walk goes
          straight toward the last subgoal in sight (that segment is known free) until within the MPC's
          reach of it, then MPC on T steers toward the first subgoal not yet in sight while the one in
          sight stays visible; when T stops improving it falls back to that subgoal, so the route itself
          is the worst case.
        - \c Field: the field carries the plan: MPC on T from both ends toward each other, as \c Mpc; where it
          stalls (neither end's T to the other improved for \c rescuePatience steps, or the steps ran out)
          the roadmap rescues it, its route joining the two ends where they stopped, walked as \c Guided.
        - \c Mpc: the paper's inference, MPC on T from both ends toward each other (no roadmap).
        - \c Gradient: bidirectional descent along -S^2 grad T, as in NTFields (no roadmap). */
    enum class Inference
    {
        Guided,
        Field,
        Mpc,
        Gradient
    };

    /** \brief "guided", "field", "mpc" or "gradient"; throws ArgumentError otherwise. */
    Inference parseInference(const std::string& name);
    std::string inferenceName(Inference inference);

    /** \brief Knobs of FieldInference (the planner's parameters). Lengths are in world units. */
    struct InferenceOptions
    {
        Inference inference = Inference::Guided;
        std::size_t samples = 8;   ///< K sampled action sequences per MPC step
        std::size_t horizon = 3;   ///< H actions per sequence
        double step = 0;           ///< longest action; 0: 1.5% of the scene's longest side
        double noise = 0.6;        ///< std-dev of action noise, times step
        double temperature = 0.3;  ///< softmax temperature, in units of step (T is in length units)
        std::size_t patience = 2;  ///< MPC steps without a better T before falling back
        /// field: steps in which neither end's T to the other dropped by a quarter step, before the rescue
        std::size_t rescuePatience = 10;
        /// MPC (or gradient) steps per query and front before the query fails; fronts on big maps need
        /// thousands (experiments/: mpc_steps)
        std::size_t maxSteps = 5000;
        bool shortcut = true;  ///< greedy straight-line shortcutting of the final path
        /// passes of the elastic band that lowers a reached path's cost under an objective other than length
        /// (relaxPath; 0: off)
        std::size_t relaxSweeps = 40;
        std::uint64_t seed = 1;

        /** \brief Throws ArgumentError on a value out of range. */
        void check() const;
    };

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
        std::string note;           ///< why a guided query ran without its roadmap, or empty
    };

    /** \brief Sampling-based MPC (MPPI-style) and gradient descent on a learned time field, for many
        queries at once: every iteration evaluates the rollout ends of all active queries in one batched
        network call. Motions are checked with \e motionValid (the OMPL planner passes the space's motion
        validator), so every path it returns is valid by construction. Not thread-safe; cheap to build. */
    class FieldInference
    {
      public:
        using MotionCheck = std::function<bool(const Eigen::VectorXd&, const Eigen::VectorXd&)>;
        using Clearance = std::function<double(const Eigen::VectorXd&)>;
        using Stop = std::function<bool()>;
        /// The cost of the straight motion a -> b in the problem's objective (length when not given).
        using MotionCost = std::function<double(const Eigen::VectorXd&, const Eigen::VectorXd&)>;

        /** \brief \e roadmap may be null except for Inference::Guided (ArgumentError); Inference::Field
           without one never rescues. \e clearance, when given, must be a lower bound of the distance to the
           nearest obstacle (0 in collision): a motion shorter than the clearance at its start is then free
           without asking \e motionValid, and MPC steps grow to half the clearance where that is more than the
           step (open space is crossed in a few steps). \e cost, when given, is what shortcuts must not
           increase (a straight shortcut always shortens, but under travel time it may cross slow space). */
        FieldInference(std::shared_ptr<const TimeField> field, std::shared_ptr<const SphereRoadmap> roadmap,
                       MotionCheck motionValid, InferenceOptions options, Clearance clearance = nullptr,
                       MotionCost cost = nullptr);

        struct Query
        {
            Eigen::VectorXd start, goal;
        };

        /** \brief Plans every query until each is done or \e stop() returns true. */
        std::vector<InferenceResult> plan(const std::vector<Query>& queries, const Stop& stop) const;

        const InferenceOptions& options() const { return options_; }

      private:
        struct Front;
        class Run;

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
