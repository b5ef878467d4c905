// The roadmap-sphere sampler in an OMPL planner: PRM drawing its states from the free spheres of the
// H-NTFields roadmap instead of the whole bounding box. Usage: sphere_sampler [SCENE]
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/util/Console.h>

#include <iostream>

#include "Demo.h"
#include "ompl_hnt/ompl/RoadmapSphereSampler.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/scene/SceneLoader.h"

int main(int argc, char** argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    auto scene = ompl_hnt::loadScene(argc > 1 ? argv[1] : "gen:rooms2d?rows=3&cols=3&seed=1");
    auto roadmap = ompl_hnt::SphereRoadmap::build(std::make_shared<ompl_hnt::SpeedField>(scene));
    auto si = ompl_hnt::makeSpaceInformation(scene);
    si->setValidStateSamplerAllocator(ompl_hnt::roadmapValidStateSamplerAllocator(roadmap));

    ompl::geometric::SimpleSetup ss(si);
    ss.setPlanner(std::make_shared<ompl::geometric::PRM>(si));
    demo::setCornerQuery(ss, *scene);
    const ompl::base::PlannerStatus status = ss.solve(1.0);
    std::cout << "PRM with the sphere sampler (" << roadmap->size() << " spheres): " << status.asString()
              << ", length " << (ss.haveSolutionPath() ? ss.getSolutionPath().length() : 0.0) << "\n";
    return status == ompl::base::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
