// Roadmap files (.hntr): spheres and edges, read for the scene they were made for, then one route.
#include <memory>

#include "FuzzInput.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/scene/SceneLoader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    static const auto speed =
        std::make_shared<const ompl_hnt::SpeedField>(ompl_hnt::loadScene(OMPL_HNT_FUZZ_SCENE));
    return ompl_hnt::fuzz::parseFile(data, size, ".hntr",
                                     [](const std::string& path)
                                     {
                                         const auto roadmap = ompl_hnt::SphereRoadmap::load(path, speed);
                                         if (roadmap->size() == 0)
                                             return;
                                         roadmap->shortestTimes(0);
                                         roadmap->route(roadmap->centers().col(0),
                                                        roadmap->centers().rightCols(1));
                                     });
}
