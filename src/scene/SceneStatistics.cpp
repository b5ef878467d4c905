#include "ompl_hnt/scene/SceneStatistics.h"

#include <algorithm>

#include "ompl_hnt/geometry/Components.h"
#include "ompl_hnt/geometry/RegularGrid.h"
#include "ompl_hnt/util/Random.h"

namespace ompl_hnt
{
    namespace
    {
        bool isPlainMap(const Scene& scene)
        {
            const auto* point = dynamic_cast<const PointRobot*>(&scene.robot());
            return scene.occupancyGrid() && point && point->radius() == 0.0;
        }

        // Above three dimensions a grid is too big: the free share from uniform draws, components unknown.
        SceneStatistics sampledStatistics(const Scene& scene)
        {
            constexpr std::ptrdiff_t kDraws = 20000;
            std::vector<std::uint8_t> free(kDraws);
#pragma omp parallel for schedule(dynamic, 64)
            for (std::ptrdiff_t i = 0; i < kDraws; ++i)
            {
                SplitMix64 rng(1, static_cast<std::uint64_t>(i));
                Eigen::VectorXd q(scene.bounds().lo().size());
                for (Eigen::Index a = 0; a < q.size(); ++a)
                    q[a] = rng.uniform(scene.bounds().lo()[a], scene.bounds().hi()[a]);
                free[static_cast<std::size_t>(i)] = scene.isValid(q);
            }
            const auto count = std::count(free.begin(), free.end(), std::uint8_t{1});
            return {static_cast<double>(count) / kDraws, -1, 0, static_cast<int>(kDraws)};
        }
    }  // namespace

    SceneStatistics computeSceneStatistics(const Scene& scene, int resolution)
    {
        if (scene.dimension() > 3)
            return sampledStatistics(scene);
        if (isPlainMap(scene) && resolution == 0)
        {
            const OccupancyGrid& map = *scene.occupancyGrid();
            return {map.freeFraction(), map.countFreeComponents(), 0};
        }
        if (resolution == 0)
            resolution = scene.dimension() == 2 ? 512 : 96;
        const RegularGrid grid(scene.bounds(), resolution);
        std::vector<std::uint8_t> free(grid.size());
        const auto n = static_cast<std::ptrdiff_t>(grid.size());
#pragma omp parallel for schedule(dynamic, 1024)
        for (std::ptrdiff_t i = 0; i < n; ++i)
            free[static_cast<std::size_t>(i)] = scene.isValid(grid.position(static_cast<std::size_t>(i)));
        const auto count = std::count(free.begin(), free.end(), std::uint8_t{1});
        return {static_cast<double>(count) / static_cast<double>(grid.size()),
                countConnectedComponents(grid.counts(), free), resolution};
    }
}  // namespace ompl_hnt
