#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>

#include <algorithm>

#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/scene/FreeSpaceComponents.h"

// The problem HNTFields is given, as queries: every start with the goal states it can sample, and whether any
// of them can have a path at all.
namespace ompl_hnt
{
    namespace ob = ompl::base;

    namespace
    {
        /** A GoalState or GoalStates with no valid state: no goal sample will ever come (nextGoal() would
           wait until the time is up). */
        bool everyGoalStateInvalid(const ob::Goal& goal, const ob::SpaceInformation& si)
        {
            // Bounds first: the user's checker never sees a state outside them.
            auto valid = [&](const ob::State* s) { return si.satisfiesBounds(s) && si.isValid(s); };
            if (const auto* single = dynamic_cast<const ob::GoalState*>(&goal))
                return !valid(single->getState());
            const auto* states = dynamic_cast<const ob::GoalStates*>(&goal);
            if (!states)
                return false;
            for (std::size_t i = 0; i < states->getStateCount(); ++i)
                if (valid(states->getState(i)))
                    return false;
            return true;
        }
    }  // namespace

    std::vector<Query> HNTFields::queriesOfProblem(const ob::PlannerTerminationCondition& ptc,
                                                   ob::PlannerStatus* status)
    {
        const ob::StateSpace& space = *si_->getStateSpace();
        std::vector<Eigen::VectorXd> starts, goals;
        while (const ob::State* s = pis_.nextStart())
            starts.push_back(stateToVector(space, s));
        if (starts.empty())
        {
            *status = ob::PlannerStatus::INVALID_START;
            return {};
        }
        if (everyGoalStateInvalid(*pdef_->getGoal(), *si_))
        {
            *status = ob::PlannerStatus::INVALID_GOAL;
            return {};
        }
        // The first goal may take a while (lazy goal samplers); the others are taken as they are available.
        // nextGoal() reuses one state, so each is copied before the next.
        const std::size_t maxGoals = std::max<std::size_t>(1, kMaxQueries / starts.size());
        if (const ob::State* first = pis_.nextGoal(ptc))
            goals.push_back(stateToVector(space, first));
        while (!goals.empty() && goals.size() < maxGoals && pis_.haveMoreGoalStates())
        {
            const ob::State* g = pis_.nextGoal();
            if (!g)
                break;
            goals.push_back(stateToVector(space, g));
        }
        if (goals.empty())
        {
            *status = ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::INVALID_GOAL;
            return {};
        }
        std::vector<Query> queries;
        for (std::size_t i = 0; i < starts.size() && queries.size() < kMaxQueries; ++i)
            for (const Eigen::VectorXd& goal : goals)
                queries.push_back({starts[i], goal});
        return queries;
    }

    bool HNTFields::provenApart(const std::vector<Query>& queries)
    {
        const Scene* s = scene();
        if (!s || !FreeSpaceComponents::exactFor(*s))
            return false;
        if (!pieces_ || piecesOfScene_ != s->fingerprint())
        {
            pieces_ = std::make_shared<const FreeSpaceComponents>(*s);
            piecesOfScene_ = s->fingerprint();
        }
        return std::all_of(queries.begin(), queries.end(),
                           [&](const Query& q)
                           {
                               const int a = pieces_->componentOf(q.start), b = pieces_->componentOf(q.goal);
                               return a >= 0 && b >= 0 && a != b;
                           });
    }
}  // namespace ompl_hnt
