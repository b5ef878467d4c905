#pragma once

#include <vector>

#include "InferenceContext.h"
#include "Mppi.h"

namespace ompl_hnt
{
    /** \brief One query's state machine (internal): either a guided walk along roadmap subgoals (one front)
        or two fronts that grow toward each other (mpc, gradient, and field, which turns into a guided walk
        between the fronts where they stall). Each iteration is request() (rollouts into the batch) then
        advance() (read it back); finish() gives the result. */
    class QueryRun
    {
      public:
        QueryRun(const InferenceContext& context, const Query& query, std::size_t index);

        bool done() const { return done_; }
        void request(RolloutBatch& batch);
        void advance(const RolloutBatch& batch);
        InferenceResult finish();

      private:
        /** Guided: the goal in sight of the start (and no cost but length) is the path; else the route. */
        void planGuided(const Query& query);
        void planRoute(const Query& query);
        /** Field: neither end's T to the other dropped by a quarter step for rescue_patience steps, or the
            steps ran out. */
        bool fieldStalled() const;
        /** Field: the roadmap's route between where the two ends stopped, walked as a guided query. */
        bool rescue();

        /** Moves the anchor to the furthest subgoal in sight from \e x, if the next one is. */
        void advanceAnchor(const Eigen::VectorXd& x);
        void requestGuided(RolloutBatch& batch);
        void advanceGuided(const RolloutBatch& batch);
        void requestBidirectional(RolloutBatch& batch);
        void advanceBidirectional(const RolloutBatch& batch);
        void succeed(std::vector<Eigen::VectorXd> path);

        const InferenceContext& context_;
        const InferenceOptions& o_;
        Eigen::VectorXd goal_;
        Inference mode_;
        std::vector<Front> fronts_;
        std::vector<Eigen::VectorXd> waypoints_;  // guided: start, route centres, goal
        std::vector<Eigen::VectorXd> tail_;       // field, rescued: the goal's end's path, after the walk
        bool rescuable_ = false;
        std::size_t anchor_ = 0;
        std::size_t stalled_ = 0;
        bool done_ = false;
        InferenceResult result_;
    };
}  // namespace ompl_hnt
