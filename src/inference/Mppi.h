#pragma once

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <optional>
#include <vector>

#include "InferenceContext.h"
#include "ompl_hnt/util/Random.h"

// The sampler of the inference modes (internal): MPPI-style rollouts on the time field and gradient steps,
// for the fronts that move toward their targets, with every rollout's end evaluated in one batch.
namespace ompl_hnt
{
    /** \brief One end of a query that moves: its position, the path behind it and its MPC state. */
    struct Front
    {
        Eigen::VectorXd x;
        std::vector<Eigen::VectorXd> path;
        Eigen::MatrixXd mean;  ///< d x H, the receding-horizon action plan
        double step = 0;       ///< this iteration's action length
        double ball = 0;       ///< this iteration's free ball about x: motions inside it need no check
        double best = std::numeric_limits<double>::infinity();  ///< lowest T to the target since the reset
        std::size_t sinceBetter = 0;
        /// field: the lowest T that beat the one before by a quarter step
        double progress = std::numeric_limits<double>::infinity();
        std::size_t sinceProgress = 0;
        SplitMix64 random;
        // This iteration's rollouts: action sequences, whether each stayed free, and where the batch
        // holds their end times.
        std::vector<Eigen::MatrixXd> sequences;
        std::vector<bool> free;
        std::size_t offset = 0;

        Front(const Eigen::VectorXd& start, std::size_t horizon, SplitMix64 rng);

        /** Forgets the plan and the best T (a new target, or a fallback). */
        void reset();
        void moveTo(const Eigen::VectorXd& q);
    };

    /** \brief The rollout ends (or positions) of every active query, evaluated in one network call. */
    struct RolloutBatch
    {
        std::vector<Eigen::VectorXd> a, b;
        Eigen::VectorXd times;
        Eigen::MatrixXd gradients;  ///< d/da, for gradient descent

        std::size_t add(const Eigen::VectorXd& from, const Eigen::VectorXd& to);
        void evaluate(const TimeField& field, bool withGradients);
    };

    /** \brief K action sequences around the front's plan (the plan itself and a straight run at the target
        among them), rolled out with every motion checked; the ends of the free ones go to the batch, and
        \e rejected counts those that left free space. */
    void propose(Front& f, const Eigen::VectorXd& target, RolloutBatch& batch,
                 const InferenceContext& context, std::size_t& rejected);

    /** \brief The softmax-weighted plan's first action (or the best rollout's, when that is not free or not
        \e acceptable); nothing when no rollout stayed free. Updates the plan and the progress counts. */
    std::optional<Eigen::VectorXd> choose(Front& f, const RolloutBatch& batch,
                                          const InferenceContext& context,
                                          const std::function<bool(const Eigen::VectorXd&)>& acceptable);

    /** \brief One step down -S^2 grad T (the direction; the length is the step); nothing when the gradient
        vanishes or the step leaves free space (counted in \e rejected). */
    std::optional<Eigen::VectorXd> descend(const Front& f, const RolloutBatch& batch,
                                           const InferenceContext& context, std::size_t& rejected);
}  // namespace ompl_hnt
