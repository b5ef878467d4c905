#include <Eigen/Core>
#include <algorithm>
#include <vector>

#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/util/Progress.h"

// The sphere packing of a roadmap's main phase, and a roadmap made of its nodes (build() and repair()).
namespace ompl_hnt
{
    namespace
    {
        // Free draws are scored in parallel batches, then accepted in draw order, so the roadmap depends
        // only on the seed, never on the thread count.
        constexpr std::size_t kBatch = 1024;
    }  // namespace

    void SphereRoadmap::packSpheres(const Scene& scene, const SphereRoadmapOptions& options,
                                    const std::function<Eigen::VectorXd()>& draw, SphereIndex& index,
                                    std::vector<Eigen::VectorXd>& centers, std::vector<double>& radii,
                                    BuildStats& stats, Progress* progress)
    {
        const double minRadius = options.minRadiusRelative * scene.bounds().maxExtent();
        // A ball as wide as the bounds' diagonal already holds all of them: in open space (no obstacle near,
        // clearance infinite) one node covers everything instead of every draw becoming an unindexable node.
        const double maxRadius = scene.bounds().extents().norm();
        std::size_t run = 0;
        const std::size_t maxSamples = std::max<std::size_t>(2000000, 400 * options.maxNodes);
        std::vector<Eigen::VectorXd> batch(kBatch);
        std::vector<double> clearance(kBatch);
        bool done = radii.size() >= options.maxNodes;
        stats.budgetReached = done;
        while (!done && stats.samples < maxSamples)
        {
            for (auto& q : batch)
                q = draw();
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < kBatch; ++i)
                clearance[i] = scene.clearance(batch[i]);
            for (std::size_t i = 0; i < kBatch && !done; ++i)
            {
                ++stats.samples;
                if (!(clearance[i] > 0))
                    continue;
                ++stats.free;
                const double r = std::min(scene.robot().freeRadius(clearance[i]), maxRadius);
                if (index.contains(batch[i]))
                    ++stats.covered, ++run;
                else if (r < minRadius)
                    ++stats.tooClose, ++run;
                else
                {
                    index.insert(static_cast<std::uint32_t>(radii.size()), batch[i], r);
                    centers.push_back(batch[i]);
                    radii.push_back(r);
                    run = 0;
                    if (progress)
                        progress->add();
                }
                stats.budgetReached = radii.size() >= options.maxNodes;
                done = stats.budgetReached || run >= options.rejectionRun;
            }
            if (stats.free == 0 && stats.samples >= 100000)
                break;
        }
        stats.sampleBudgetReached = !done && stats.samples >= maxSamples;
    }

    std::shared_ptr<SphereRoadmap> SphereRoadmap::fromNodes(std::shared_ptr<const SpeedField> field,
                                                            const std::vector<Eigen::VectorXd>& centers,
                                                            std::vector<double> radii)
    {
        Eigen::MatrixXd c(static_cast<Eigen::Index>(field->scene().dimension()),
                          static_cast<Eigen::Index>(centers.size()));
        for (std::size_t i = 0; i < centers.size(); ++i)
            c.col(static_cast<Eigen::Index>(i)) = centers[i];
        return std::shared_ptr<SphereRoadmap>(new SphereRoadmap(
            std::move(field), std::move(c),
            Eigen::Map<Eigen::VectorXd>(radii.data(), static_cast<Eigen::Index>(radii.size()))));
    }
}  // namespace ompl_hnt
