#include "ompl_hnt/scene/SceneStatistics.h"

#include <algorithm>

#include "ompl_hnt/scene/FreeSpaceComponents.h"
#include "ompl_hnt/util/Random.h"

namespace ompl_hnt
{
    namespace
    {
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
        const FreeSpaceComponents pieces(scene, resolution);
        return {pieces.freeFraction(), pieces.count(), pieces.resolution()};
    }
}  // namespace ompl_hnt
