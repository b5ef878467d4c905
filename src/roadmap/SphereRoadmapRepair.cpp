#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "BallSampling.h"
#include "SphereRoadmapGraph.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/scene/FreeStateSampler.h"

// How a roadmap built in one scene is repaired for an edited one: its spheres and edges checked again in the
// new scene, those the edit touched dropped, and the free space they left (or that a removed obstacle opened)
// packed and connected anew.
namespace ompl_hnt
{
    namespace
    {
        constexpr std::int64_t kDropped = -1;
        constexpr int kEditDrawAttempts = 100;             // draws in the edit's balls tried per kept one
        constexpr std::uint64_t kEditDrawStream = 0xED17;  // the edit's draws' stream of the seed
    }                                                      // namespace

    std::shared_ptr<const SphereRoadmap> SphereRoadmap::repair(const SphereRoadmap& old,
                                                               std::shared_ptr<const SpeedField> field,
                                                               const SphereRoadmapOptions& options,
                                                               Progress* progress)
    {
        if (!field)
            throw ArgumentError("roadmap: no speed field");
        const Scene& scene = field->scene();
        if (old.dimension() != scene.dimension() ||
            scene.bounds().firstDifferingAxis(old.field().scene().bounds()) >= 0)
            throw ArgumentError(
                "roadmap: a roadmap is repaired only for a scene of the same dimension and bounds");
        const auto start = std::chrono::steady_clock::now();
        const double minRadius = options.minRadiusRelative * scene.bounds().maxExtent();
        const double maxRadius = scene.bounds().extents().norm();
        // Each node's sphere again from its clearance in the new scene; a node the edit left too near an
        // obstacle (or inside one) goes. A bridge's small node stays while it is free.
        const auto n = static_cast<std::ptrdiff_t>(old.size());
        std::vector<double> radius(old.size());
#pragma omp parallel for schedule(static)
        for (std::ptrdiff_t i = 0; i < n; ++i)
        {
            const double c = scene.clearance(old.centers_.col(i));
            radius[static_cast<std::size_t>(i)] =
                c > 0 ? std::min(scene.robot().freeRadius(c), maxRadius) : 0.0;
        }
        std::vector<std::int64_t> renumbered(old.size(), kDropped);
        std::vector<Eigen::VectorXd> centers;
        std::vector<double> radii;
        SphereIndex index(scene.bounds(), sphereIndexCells(scene.dimension()));
        // The draws go on from the old build's (they bound the bridge phase's checks).
        BuildStats stats;
        stats.samples = old.stats_.samples;
        stats.free = old.stats_.free;
        for (std::size_t i = 0; i < old.size(); ++i)
        {
            const double r = radius[i];
            if (!(r > 0) || (r < minRadius && old.radii_[static_cast<Eigen::Index>(i)] >= minRadius))
                continue;
            renumbered[i] = static_cast<std::int64_t>(radii.size());
            index.insert(static_cast<std::uint32_t>(radii.size()),
                         old.centers_.col(static_cast<Eigen::Index>(i)), r);
            centers.push_back(old.centers_.col(static_cast<Eigen::Index>(i)));
            radii.push_back(r);
        }
        stats.keptNodes = radii.size();
        stats.droppedNodes = old.size() - radii.size();
        // Where the edit is: the old spheres of the nodes it dropped or resized (an obstacle added or moved
        // in narrows them, one removed or moved away widens them), twice as wide. There first, then
        // everywhere.
        SphereIndex edited(scene.bounds(), sphereIndexCells(scene.dimension()));
        std::vector<Eigen::VectorXd> editCenters;
        std::vector<double> editRadii;
        std::vector<bool> resized(old.size(), false);
        for (std::size_t i = 0; i < old.size(); ++i)
        {
            const double was = old.radii_[static_cast<Eigen::Index>(i)];
            resized[i] = std::abs(radius[i] - was) > 1e-9 * maxRadius;
            if (!resized[i])
                continue;
            editCenters.push_back(old.centers_.col(static_cast<Eigen::Index>(i)));
            editRadii.push_back(2 * std::max(was, radius[i]));
            edited.insert(static_cast<std::uint32_t>(editRadii.size() - 1), editCenters.back(),
                          editRadii.back());
        }
        const auto editedCount = editRadii.size();
        stats.resizedNodes = editedCount - stats.droppedNodes;
        // The free space the dropped spheres leave, or a removed obstacle opens, is packed anew: as many new
        // nodes as were dropped, a tenth of the budget, or up to the budget, whichever is most.
        SphereRoadmapOptions packing = options;
        packing.maxNodes =
            std::max(options.maxNodes, radii.size() + std::max(stats.droppedNodes, options.maxNodes / 10));
        FreeStateSampler draws(field->scenePtr(), options.seed);
        if (editedCount > 0)
        {
            // Uniform in the union of the edit's balls, so the spheres there are packed as densely as a fresh
            // build packs them: a ball drawn, a point uniform in it, kept with probability one over the
            // number of balls that hold it (an overlap is drawn no more often than the rest). Drawn in the
            // balls, not by rejection from the bounds: in an arm's joint space the edit is a tiny share of
            // them.
            SplitMix64 rng(options.seed, kEditDrawStream);
            const auto nearTheEdit = [&]
            {
                for (int attempt = 0; attempt < kEditDrawAttempts; ++attempt)
                {
                    const auto k = static_cast<std::size_t>(rng.uniform() * static_cast<double>(editedCount));
                    Eigen::VectorXd q = sampleBall(editCenters[k], editRadii[k], scene.bounds(), rng);
                    if (rng.uniform() * edited.countContaining(q) < 1)
                        return q;
                }
                return draws.uniform();
            };
            packSpheres(scene, packing, nearTheEdit, index, centers, radii, stats, progress);
            stats.repackedNodes = radii.size() - stats.keptNodes;
        }
        packSpheres(
            scene, packing, [&] { return draws.uniform(); }, index, centers, radii, stats, progress);
        if (radii.empty())
            throw ArgumentError("roadmap: the edited scene '" + scene.name() + "' has no free space left");
        std::shared_ptr<SphereRoadmap> roadmap = fromNodes(field, centers, radii);
        roadmap->keepEdges(old, renumbered, stats);
        // The new nodes and the kept ones the edit resized look for edges.
        std::vector<bool> seeking(roadmap->size(), true);
        for (std::size_t i = 0; i < old.size(); ++i)
            if (renumbered[i] != kDropped)
                seeking[static_cast<std::size_t>(renumbered[i])] = resized[i];
        for (std::uint32_t i = 0; i < roadmap->size(); ++i)
            if (seeking[i])
                roadmap->editedNodes_.push_back(i);
        roadmap->connect(options.neighbours, seeking);
        roadmap->bridge(draws, options, minRadius, stats);
        roadmap->finish();
        roadmap->stats_ = stats;
        if (options.joinSearchFactor > 0 && roadmap->componentsMayJoin())
            roadmap->joinComponents(options, options.growSeconds, roadmap->stats_);
        roadmap->stats_.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return roadmap;
    }

    void SphereRoadmap::keepEdges(const SphereRoadmap& old, const std::vector<std::int64_t>& renumbered,
                                  BuildStats& stats)
    {
        // An edge between two kept nodes stays if the new scene's check passes it; its time is taken again,
        // under the new speed.
        std::vector<Edge> kept;
        for (const Edge& e : old.edges_)
            if (renumbered[e.a] != kDropped && renumbered[e.b] != kDropped)
                kept.push_back({static_cast<std::uint32_t>(renumbered[e.a]),
                                static_cast<std::uint32_t>(renumbered[e.b]), 0.0});
        addFreeEdges(kept);
        stats.keptEdges = edges_.size();
        stats.droppedEdges = old.edges_.size() - edges_.size();
    }
}  // namespace ompl_hnt
