// The FMM planner in OMPL's SimpleSetup on a generated multi-room building: the shortest route to copy.
#include <ompl/geometric/SimpleSetup.h>

#include <iostream>

#include "Demo.h"
#include "ompl_hnt/ompl/FMMPlanner.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/scene/SceneLoader.h"

int main(int argc, char** argv)
{
    const std::string spec = argc > 1 ? argv[1] : "gen:rooms2d?rows=3&cols=3&seed=1";
    auto scene = ompl_hnt::loadScene(spec);
    auto si = ompl_hnt::makeSpaceInformation(scene);  // bounds, validity checker, exact motion validator

    ompl::geometric::SimpleSetup ss(si);
    ss.setPlanner(std::make_shared<ompl_hnt::FMMPlanner>(si, std::make_shared<ompl_hnt::SpeedField>(scene)));

    demo::setCornerQuery(ss, *scene);

    const ompl::base::PlannerStatus status = ss.solve(5.0);
    std::cout << "FMM: " << status.asString() << ", " << ss.getSolutionPath().getStateCount()
              << " states, length " << ss.getSolutionPath().length() << "\n";
    return status == ompl::base::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
