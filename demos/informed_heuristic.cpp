// The learned time field as the heuristic of OMPL's informed planners on one query across rooms. Informed
// RRT* prunes with costToGo(), so TimeFieldObjective's learned cost-to-go steers it directly ("learned edges"
// adds the field as motionCostHeuristic() too). BIT* and AIT* never call costToGo(): they build their
// heuristics from motionCostHeuristic() and need it to bound every edge's cost from below, which the inflated
// field does not; with it BIT* of OMPL 1.5.2 lost solutions or crashed, so their learned rows keep Euclidean
// edges (ompl_hnt::TravelTimeObjective gives them the field on travel time: `benchmarks/informed.sh`). Prints
// the time to the first solution (n/a: the planner does not report it) and the cost after the limit
// (-1: none).
// Usage: informed_heuristic [SCENE [MODEL.hnt [SECONDS]]]
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/util/Time.h>

#include <ompl/util/Console.h>

#include <cstdio>

#include "Demo.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/TimeFieldObjective.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

int main(int argc, char** argv)
{
    const demo::Model model = demo::loadOrTrain(std::min(argc, 3), argv);
    const double limit = argc > 3 ? std::stod(argv[3]) : 1.0;
    auto si = ompl_hnt::makeSpaceInformation(model.scene);

    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    std::printf("%-16s %-14s %14s %12s\n", "planner", "heuristic", "first sol. [s]", "final cost");
    bool allSolved = true;
    enum Heuristic
    {
        Euclidean,
        LearnedCostToGo,
        LearnedEdges
    };
    const char* labels[] = {"euclidean", "learned", "learned edges"};
    for (const std::string name : {"InformedRRTstar", "BITstar", "AITstar"})
        for (const Heuristic heuristic : {Euclidean, LearnedCostToGo, LearnedEdges})
        {
            if (heuristic == LearnedEdges && name != "InformedRRTstar")
                continue;  // unsafe for BIT* and AIT* (see above)
            og::SimpleSetup ss(si);
            demo::setCornerQuery(ss, *model.scene);
            if (heuristic == Euclidean)
                ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
            else
                ss.setOptimizationObjective(std::make_shared<ompl_hnt::TimeFieldObjective>(
                    si, model.field, 1.0, heuristic == LearnedEdges));
            ob::PlannerPtr planner;
            if (name == "BITstar")
                planner = std::make_shared<og::BITstar>(si);
            else if (name == "AITstar")
                planner = std::make_shared<og::AITstar>(si);
            else
                planner = std::make_shared<og::InformedRRTstar>(si);
            ss.setPlanner(planner);
            ss.setup();
            // Anytime planners report each better solution; the first report is the time to a solution.
            double firstTime = -1;
            const auto t0 = ompl::time::now();
            ss.getProblemDefinition()->setIntermediateSolutionCallback(
                [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost&)
                {
                    if (firstTime < 0)
                        firstTime = ompl::time::seconds(ompl::time::now() - t0);
                });
            ss.solve(limit);
            const bool solved = ss.haveExactSolutionPath();
            allSolved = allSolved && solved;
            const std::string first = firstTime < 0 ? "n/a" : std::to_string(firstTime).substr(0, 6);
            std::printf("%-16s %-14s %14s %12.3f\n", name.c_str(), labels[heuristic], first.c_str(),
                        solved ? ss.getSolutionPath().length() : -1.0);
        }
    return allSolved ? 0 : 1;
}
