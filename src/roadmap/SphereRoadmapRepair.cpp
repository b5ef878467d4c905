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

        /** Where an edit is: balls around the old nodes it dropped or resized, drawn from uniformly in their
            union (a ball drawn, a point uniform in it, kept with probability one over the number of balls
           that hold it, so an overlap is drawn no more often than the rest). Drawn in the balls, not by
           rejection from the bounds: in an arm's joint space the edit is a tiny share of them. */
        class EditRegion
        {
          public:
            EditRegion(const Bounds& bounds, std::uint64_t seed)
                : bounds_(bounds),
                  index_(bounds, sphereIndexCells(bounds.dimension())),
                  rng_(seed, kEditDrawStream)
            {
            }

            void add(const Eigen::VectorXd& center, double radius)
            {
                index_.insert(static_cast<std::uint32_t>(radii_.size()), center, radius);
                centers_.push_back(center);
                radii_.push_back(radius);
            }

            std::size_t size() const { return radii_.size(); }

            /** A draw where the edit is; where there is none, or a hundred draws were all turned down, one of
                \e elsewhere. */
            Eigen::VectorXd draw(FreeStateSampler& elsewhere)
            {
                for (int attempt = 0; attempt < kEditDrawAttempts && !radii_.empty(); ++attempt)
                {
                    const auto k =
                        static_cast<std::size_t>(rng_.uniform() * static_cast<double>(radii_.size()));
                    Eigen::VectorXd q = sampleBall(centers_[k], radii_[k], bounds_, rng_);
                    if (rng_.uniform() * index_.countContaining(q) < 1)
                        return q;
                }
                return elsewhere.uniform();
            }

          private:
            const Bounds& bounds_;
            SphereIndex index_;
            SplitMix64 rng_;
            std::vector<Eigen::VectorXd> centers_;
            std::vector<double> radii_;
        };
    }  // namespace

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
        EditRegion edit(scene.bounds(), options.seed);
        std::vector<bool> resized(old.size(), false);
        for (std::size_t i = 0; i < old.size(); ++i)
        {
            const double was = old.radii_[static_cast<Eigen::Index>(i)];
            resized[i] = std::abs(radius[i] - was) > 1e-9 * maxRadius;
            if (!resized[i])
                continue;
            edit.add(old.centers_.col(static_cast<Eigen::Index>(i)), 2 * std::max(was, radius[i]));
        }
        stats.resizedNodes = edit.size() - stats.droppedNodes;
        // The free space the dropped spheres leave, or a removed obstacle opens, is packed anew: as many new
        // nodes as were dropped, a tenth of the budget, or up to the budget, whichever is most.
        SphereRoadmapOptions packing = options;
        packing.maxNodes =
            std::max(options.maxNodes, radii.size() + std::max(stats.droppedNodes, options.maxNodes / 10));
        FreeStateSampler draws(field->scenePtr(), options.seed);
        if (edit.size() > 0)
        {
            packSpheres(
                scene, packing, [&] { return edit.draw(draws); }, index, centers, radii, stats, progress);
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
        // Uniform draws (where the edit is, most draws are narrow and each costs visibility traces).
        roadmap->bridge(draws, options, minRadius, stats);
        roadmap->finish();
        roadmap->stats_ = stats;
        // The packing's cap on new nodes is a budget: where it stopped the repair with several components,
        // the free space's pieces (where cheap to count) say whether they are apart before a join search.
        roadmap->stats_.freeSpacePieces = roadmap->freeSpacePiecesIfStopped();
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
