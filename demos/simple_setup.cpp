// HNTFields in OMPL's SimpleSetup: plan across a multi-room building with the learned time field, guided by
// its sphere roadmap. Usage: simple_setup [SCENE [MODEL.hnt]]
#include <ompl/geometric/SimpleSetup.h>

#include <ompl/util/Console.h>

#include "Demo.h"
#include "ompl_hnt/ompl/SceneSpace.h"

int main(int argc, char** argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const demo::Model model = demo::loadOrTrain(argc, argv);
    auto si =
        ompl_hnt::makeSpaceInformation(model.scene);  // bounds, validity checker, exact motion validator

    ompl::geometric::SimpleSetup ss(si);
    auto planner = std::make_shared<ompl_hnt::HNTFields>(si, model.field, model.roadmap);
    planner->params().setParam("inference", "guided");  // the default; "mpc" and "gradient" use T alone
    ss.setPlanner(planner);

    demo::setCornerQuery(ss, *model.scene);

    const ompl::base::PlannerStatus status = ss.solve(5.0);
    std::cout << "HNTFields: " << status.asString() << " in " << ss.getLastPlanComputationTime() << " s, "
              << ss.getSolutionPath().getStateCount() << " states, length " << ss.getSolutionPath().length()
              << "\n";
    return status == ompl::base::PlannerStatus::EXACT_SOLUTION && ss.getSolutionPath().check() ? 0 : 1;
}
