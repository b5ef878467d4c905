#include <ompl_hnt/geometry/SceneLoader.h>
#include <ompl_hnt/ompl/FMMPlanner.h>
#include <ompl_hnt/ompl/SceneSpace.h>

#include <iostream>

int main()
{
    auto scene = ompl_hnt::loadScene("gen:rooms2d?rows=2&cols=2&seed=1");
    auto si = ompl_hnt::makeSpaceInformation(scene);
    ompl_hnt::FMMPlanner planner(si, std::make_shared<ompl_hnt::SpeedField>(scene), 64);
    planner.setup();
    std::cout << "consumer: " << scene->dimension() << "D scene, planner " << planner.getName() << "\n";
    return scene->dimension() == 2 ? 0 : 1;
}
