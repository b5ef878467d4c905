#include "SamplingFallback.h"

#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

namespace ompl_hnt
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    std::shared_ptr<og::PathGeometric> sampleFallbackPath(const ob::SpaceInformationPtr& si,
                                                          const ob::ProblemDefinition& problem,
                                                          const ob::PlannerTerminationCondition& ptc)
    {
        auto own = std::make_shared<ob::ProblemDefinition>(si);
        for (unsigned i = 0; i < problem.getStartStateCount(); ++i)
            own->addStartState(problem.getStartState(i));
        own->setGoal(problem.getGoal());
        og::RRTConnect rrt(si);
        rrt.setProblemDefinition(own);
        rrt.setup();
        if (rrt.solve(ptc) != ob::PlannerStatus::EXACT_SOLUTION)
            return nullptr;
        auto path = std::make_shared<og::PathGeometric>(*own->getSolutionPath()->as<og::PathGeometric>());
        // Vertex to vertex only: a piece of a motion that a discrete validator passed need not pass it again.
        og::PathSimplifier(si, problem.getGoal()).reduceVertices(*path);
        return path;
    }
}  // namespace ompl_hnt
