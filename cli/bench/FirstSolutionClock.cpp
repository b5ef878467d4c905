#include "FirstSolutionClock.h"

#include "Measures.h"

namespace ompl_hnt::cli
{
    FirstSolutionClock::FirstSolutionClock(const ompl::base::ProblemDefinitionPtr& pdef) : pdef_(pdef)
    {
        pdef_->setIntermediateSolutionCallback([this](const ompl::base::Planner*,
                                                      const std::vector<const ompl::base::State*>&,
                                                      const ompl::base::Cost&) { record(); });
    }

    FirstSolutionClock::~FirstSolutionClock()
    {
        stop();
        pdef_->setIntermediateSolutionCallback(nullptr);
    }

    void FirstSolutionClock::start()
    {
        stop();
        first_ = -1;
        running_ = true;
        start_ = std::chrono::steady_clock::now();
        poller_ = std::thread(
            [this]
            {
                for (; running_; std::this_thread::sleep_for(std::chrono::milliseconds(1)))
                    if (pdef_->hasExactSolution())
                        record();
            });
    }

    double FirstSolutionClock::stop()
    {
        running_ = false;
        if (poller_.joinable())
            poller_.join();
        return first_;
    }

    void FirstSolutionClock::record()
    {
        double none = -1;
        first_.compare_exchange_strong(none, secondsSince(start_));
    }
}  // namespace ompl_hnt::cli
