#pragma once

#include <ompl/base/ProblemDefinition.h>

#include <atomic>
#include <chrono>
#include <thread>

namespace ompl_hnt::cli
{
    /** \brief When a run first has a solution: an anytime planner's first report through the
        intermediate-solution callback (BIT*, RRT*), or the first exact solution its problem definition holds,
        polled each millisecond (AIT* of OMPL 1.5.2 reports none but stores each). */
    class FirstSolutionClock
    {
      public:
        explicit FirstSolutionClock(const ompl::base::ProblemDefinitionPtr& pdef);
        ~FirstSolutionClock();
        FirstSolutionClock(const FirstSolutionClock&) = delete;
        FirstSolutionClock& operator=(const FirstSolutionClock&) = delete;

        /** \brief Starts timing a run (and the poller). */
        void start();

        /** \brief Seconds from start() to the first solution, or -1. */
        double stop();

      private:
        void record();

        ompl::base::ProblemDefinitionPtr pdef_;
        std::chrono::steady_clock::time_point start_;
        std::atomic<double> first_{-1};
        std::atomic<bool> running_{false};
        std::thread poller_;
    };
}  // namespace ompl_hnt::cli
