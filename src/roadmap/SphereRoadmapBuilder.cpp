#include "ompl_hnt/roadmap/SphereRoadmap.h"

// OMPL 1.5's GNAT header uses std::cout without including <iostream>.
#include <iostream>

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>

#include "SphereRoadmapGraph.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/scene/FreeSpaceComponents.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/util/Progress.h"
#include "ompl_hnt/util/UnionFind.h"

// How a SphereRoadmap is built: sphere packing, connection, the bridge phase, the graph.
namespace ompl_hnt
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();

        // Free draws are scored in parallel batches, then accepted in draw order, so the roadmap depends
        // only on the seed, never on the thread count.
        constexpr std::size_t kBatch = 1024;

        using Adjacency = std::vector<std::vector<std::pair<std::uint32_t, double>>>;

        // Graph travel time from a to b when at most \e bound (Dijkstra cut off there), else +inf.
        double boundedTime(const Adjacency& adjacency, std::uint32_t a, std::uint32_t b, double bound)
        {
            std::unordered_map<std::uint32_t, double> best{{a, 0.0}};
            using Item = std::pair<double, std::uint32_t>;
            std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
            open.push({0.0, a});
            while (!open.empty())
            {
                const auto [time, u] = open.top();
                open.pop();
                if (u == b)
                    return time;
                if (time > best[u])
                    continue;
                for (const auto& [v, t] : adjacency[u])
                {
                    const auto it = best.find(v);
                    if (time + t <= bound && (it == best.end() || time + t < it->second))
                    {
                        best[v] = time + t;
                        open.push({time + t, v});
                    }
                }
            }
            return kInf;
        }
    }  // namespace

    std::shared_ptr<const SphereRoadmap> SphereRoadmap::build(std::shared_ptr<const SpeedField> field,
                                                              const SphereRoadmapOptions& options,
                                                              Progress* progress)
    {
        if (!(options.growSeconds >= 0) || !std::isfinite(options.growSeconds))
            throw ArgumentError("roadmap: the growth time must be finite and >= 0 seconds");
        if (!(options.joinSearchFactor >= 0) || !std::isfinite(options.joinSearchFactor))
            throw ArgumentError("roadmap: the join search factor must be finite and >= 0");
        const auto start = std::chrono::steady_clock::now();
        auto elapsed = [&]
        { return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(); };
        std::shared_ptr<SphereRoadmap> roadmap = buildOnce(field, options, progress);
        const int pieces = options.growSeconds > 0 ? roadmap->freeSpacePiecesIfStopped() : -1;
        SphereRoadmapOptions grown = options;
        std::size_t rounds = 0;
        bool stillJoining = pieces >= 0 && roadmap->componentCount() > pieces;
        while (stillJoining && grown.maxNodes < SphereRoadmapOptions::kGrowthLimit * options.maxNodes &&
               elapsed() < options.growSeconds)
        {
            grown.maxNodes *= 2;
            std::shared_ptr<SphereRoadmap> next = buildOnce(field, grown, nullptr);
            ++rounds;
            const bool joined = next->componentCount() < roadmap->componentCount();
            roadmap = std::move(next);
            stillJoining = joined && roadmap->componentCount() > pieces && roadmap->stoppedByABudget();
        }
        BuildStats& stats = roadmap->stats_;
        stats.growthRounds = rounds;
        stats.growthBudgetReached = stillJoining;
        stats.freeSpacePieces = pieces;
        if (options.joinSearchFactor > 0 && roadmap->componentsMayJoin())
            roadmap->joinComponents(options, std::max(0.0, options.growSeconds - elapsed()), stats);
        stats.seconds = elapsed();
        return roadmap;
    }

    bool SphereRoadmap::stoppedByABudget() const
    {
        return stats_.budgetReached || stats_.bridgeBudgetReached;
    }

    int SphereRoadmap::freeSpacePiecesIfStopped() const
    {
        return componentCount() > 1 && stoppedByABudget() && FreeSpaceComponents::cheapFor(field_->scene())
                   ? FreeSpaceComponents(field_->scene()).count()
                   : -1;
    }

    bool SphereRoadmap::componentsMayJoin() const
    {
        if (componentCount_ <= 1)
            return false;
        if (stats_.freeSpacePieces >= 0)
            return componentCount_ > stats_.freeSpacePieces;
        if (stats_.joinSearches > 0)
            return stats_.joinBudgetReached;
        return stoppedByABudget();
    }

    std::shared_ptr<SphereRoadmap> SphereRoadmap::buildOnce(std::shared_ptr<const SpeedField> field,
                                                            const SphereRoadmapOptions& options,
                                                            Progress* progress)
    {
        if (!field)
            throw ArgumentError("roadmap: no speed field");
        if (options.maxNodes == 0)
            throw ArgumentError("roadmap: the node budget must be at least 1");
        if (!(options.bridgeSampleFactor >= 0) || !std::isfinite(options.bridgeSampleFactor))
            throw ArgumentError("roadmap: the bridge sample factor must be finite and >= 0");
        if (!(options.bridgeDetour >= 1) || !std::isfinite(options.bridgeDetour))
            throw ArgumentError("roadmap: the bridge detour factor must be finite and >= 1");
        const auto start = std::chrono::steady_clock::now();
        const Scene& scene = field->scene();
        const double minRadius = options.minRadiusRelative * scene.bounds().maxExtent();
        FreeStateSampler draws(field->scenePtr(), options.seed);
        SphereIndex index(scene.bounds(), sphereIndexCells(scene.dimension()));
        std::vector<Eigen::VectorXd> centers;
        std::vector<double> radii;
        BuildStats stats;
        packSpheres(
            scene, options, [&] { return draws.uniform(); }, index, centers, radii, stats, progress);
        if (radii.empty())
            throw ArgumentError("roadmap: scene '" + scene.name() +
                                "' has no free space with clearance above " + std::to_string(minRadius) +
                                " (" + std::to_string(stats.samples) + " samples)");
        std::shared_ptr<SphereRoadmap> roadmap = fromNodes(field, centers, radii);
        roadmap->connect(options.neighbours);
        roadmap->bridge(draws, options, minRadius, stats);
        roadmap->finish();
        stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        roadmap->stats_ = stats;
        return roadmap;
    }

    void SphereRoadmap::connect(std::size_t neighbours, const std::vector<bool>& seeking)
    {
        const std::size_t n = size();
        // Where only some nodes seek (a repair), an overlap with a larger node that does not is found from
        // the seeker's side, as far as the largest radius reaches; the edges already there are not tried
        // again.
        const double largest = radii_.size() ? radii_.maxCoeff() : 0.0;
        std::vector<std::uint32_t> ids(n);
        std::iota(ids.begin(), ids.end(), 0u);
        std::vector<std::vector<std::uint32_t>> candidates(n);
#pragma omp parallel
        {
            // GNAT queries mutate scratch queues, so every thread gets its own tree.
            ompl::NearestNeighborsGNATNoThreadSafety<std::uint32_t> nn;
            nn.setDistanceFunction([this](std::uint32_t a, std::uint32_t b)
                                   { return (centers_.col(a) - centers_.col(b)).norm(); });
            nn.add(ids);
            std::vector<std::uint32_t> found;
#pragma omp for schedule(dynamic, 64)
            for (std::size_t i = 0; i < n; ++i)
            {
                if (!seeking.empty() && !seeking[i])
                    continue;
                const auto self = static_cast<std::uint32_t>(i);
                auto& mine = candidates[i];
                nn.nearestK(self, neighbours + 1, found);
                for (std::uint32_t j : found)
                    if (j != self)
                        mine.push_back(j);
                // Overlaps, found from the larger sphere: r_j <= r_i and |c_i - c_j| < r_i + r_j <= 2 r_i.
                const bool bothSides = !seeking.empty();
                nn.nearestR(self, bothSides ? radii_[self] + largest : 2.0 * radii_[self], found);
                for (std::uint32_t j : found)
                    if (j != self && (bothSides || radii_[j] <= radii_[self]) &&
                        (centers_.col(self) - centers_.col(j)).norm() < radii_[self] + radii_[j])
                        mine.push_back(j);
            }
        }
        // An edge is tried when either end has the other among its nearest; each pair once.
        std::vector<Edge> pairs;
        for (std::size_t i = 0; i < candidates.size(); ++i)
            for (std::uint32_t j : candidates[i])
                pairs.push_back({std::min(static_cast<std::uint32_t>(i), j),
                                 std::max(static_cast<std::uint32_t>(i), j), kInf});
        std::sort(pairs.begin(), pairs.end(),
                  [](const Edge& x, const Edge& y) { return std::tie(x.a, x.b) < std::tie(y.a, y.b); });
        pairs.erase(std::unique(pairs.begin(), pairs.end(),
                                [](const Edge& x, const Edge& y) { return x.a == y.a && x.b == y.b; }),
                    pairs.end());
        if (!edges_.empty())
        {
            std::vector<std::pair<std::uint32_t, std::uint32_t>> known;
            for (const Edge& e : edges_)
                known.emplace_back(std::min(e.a, e.b), std::max(e.a, e.b));
            std::sort(known.begin(), known.end());
            pairs.erase(std::remove_if(pairs.begin(), pairs.end(),
                                       [&](const Edge& e) {
                                           return std::binary_search(known.begin(), known.end(),
                                                                     std::make_pair(e.a, e.b));
                                       }),
                        pairs.end());
        }
        addFreeEdges(pairs);
    }

    void SphereRoadmap::addFreeEdges(std::vector<Edge>& pairs)
    {
        const auto m = static_cast<std::ptrdiff_t>(pairs.size());
#pragma omp parallel for schedule(dynamic, 32)
        for (std::ptrdiff_t e = 0; e < m; ++e)
        {
            Edge& edge = pairs[static_cast<std::size_t>(e)];
            const auto a = centers_.col(edge.a), b = centers_.col(edge.b);
            // The segment between the centres of overlapping balls lies in their union.
            const bool overlap = (a - b).norm() < radii_[edge.a] + radii_[edge.b];
            edge.time = overlap ? field_->segmentTime(a, b) : field_->freeSegmentTime(a, b);
        }
        for (const Edge& edge : pairs)
            if (std::isfinite(edge.time))
                edges_.push_back(edge);
    }

    void SphereRoadmap::addNode(const Eigen::VectorXd& center, double radius)
    {
        const Eigen::Index n = centers_.cols();
        centers_.conservativeResize(Eigen::NoChange, n + 1);
        centers_.col(n) = center;
        radii_.conservativeResize(n + 1);
        radii_[n] = radius;
        index_.insert(static_cast<std::uint32_t>(n), center, radius);
    }

    void SphereRoadmap::bridge(FreeStateSampler& draws, const SphereRoadmapOptions& options, double minRadius,
                               BuildStats& stats)
    {
        // Only where the main phase left several components: then the scene has passages narrower than
        // the minimum radius, and every one of them matters (a route through the one door found so far may
        // be a long detour). Scenes the main phase connected keep their roadmap as it is.
        constexpr std::size_t kMaxBridges = 100000;
        UnionFind sets(size() + kMaxBridges);
        for (const Edge& e : edges_)
            sets.join(e.a, e.b);
        std::size_t components = 0;
        for (std::size_t i = 0; i < size(); ++i)
            components += sets.find(i) == i;
        if (components <= 1)
            return;
        Adjacency adjacency(size());
        for (const Edge& e : edges_)
        {
            adjacency[e.a].emplace_back(e.b, e.time);
            adjacency[e.b].emplace_back(e.a, e.time);
        }
        const Scene& scene = field_->scene();
        const auto budget =
            static_cast<std::size_t>(options.bridgeSampleFactor * static_cast<double>(stats.samples));
        // A draw in a door sees each room only within a cone, past the small nodes that hug the wall
        // beside it: with 2 x neighbours nearest some doors were never bridged.
        const std::size_t k = std::min<std::size_t>(4 * options.neighbours, size());
        std::vector<Eigen::VectorXd> batch(kBatch);
        std::vector<double> clearance(kBatch);
        std::vector<std::uint32_t> near;
        // Exact checks cost up to hundreds of clearance queries each; in a fragmented scene (thousands of
        // components, most draws narrow) they would run for minutes, so there are at most as many as the main
        // phase had draws.
        std::size_t traces = 0;
        auto visible = [&](const Eigen::VectorXd& q, const std::function<bool(std::uint32_t)>& wanted)
        {
            for (const std::uint32_t j : near)
            {
                const Eigen::VectorXd c = centers_.col(j);
                const bool tried = wanted(j) && !scene.blockedInside(q, c);
                traces += tried;
                const double t = tried ? field_->freeSegmentTime(q, c) : kInf;
                if (std::isfinite(t))
                    return std::optional<std::pair<std::uint32_t, double>>({j, t});
            }
            return std::optional<std::pair<std::uint32_t, double>>();
        };
        while (stats.bridgeSamples < budget && stats.bridges < kMaxBridges && !stats.bridgeBudgetReached)
        {
            for (auto& q : batch)
                q = draws.uniform();
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < kBatch; ++i)
                clearance[i] = scene.clearance(batch[i]);
            for (std::size_t i = 0; i < kBatch; ++i)
            {
                if (traces >= stats.samples)
                {
                    stats.bridgeBudgetReached = true;
                    break;
                }
                ++stats.bridgeSamples;
                const Eigen::VectorXd& q = batch[i];
                // Wide free draws were the main phase's business; narrow ones inside a sphere are joined.
                if (!(clearance[i] > 0) || scene.robot().freeRadius(clearance[i]) >= minRadius ||
                    index_.contains(q))
                    continue;
                near = nearest(q, k);
                // The nearest node in sight, then the nearest in sight of another component or else on q's
                // other side: q may be a passage between them.
                const auto a = visible(q, [](std::uint32_t) { return true; });
                if (!a)
                    continue;
                const Eigen::VectorXd toA = centers_.col(a->first) - q;
                auto b = visible(q, [&](std::uint32_t j) { return sets.find(j) != sets.find(a->first); });
                if (!b)
                    b = visible(q, [&](std::uint32_t j) { return (centers_.col(j) - q).dot(toA) < 0; });
                if (!b)
                    continue;
                // Keep it when it joins components, or when the graph's way between them is a detour.
                const bool joins = sets.find(a->first) != sets.find(b->first);
                if (!joins && std::isfinite(boundedTime(adjacency, a->first, b->first,
                                                        options.bridgeDetour * (a->second + b->second))))
                    continue;
                const auto node = static_cast<std::uint32_t>(size());
                addNode(q, scene.robot().freeRadius(clearance[i]));
                adjacency.emplace_back();
                for (const auto& [j, t] : {*a, *b})
                {
                    edges_.push_back({j, node, t});
                    adjacency[j].emplace_back(node, t);
                    adjacency[node].emplace_back(j, t);
                    sets.join(j, node);
                }
                components -= joins;
                ++stats.bridges;
            }
        }
    }

    void SphereRoadmap::finish()
    {
        std::vector<std::pair<std::uint32_t, std::uint32_t>> arcs;
        std::vector<Graph::Weight> weights;
        for (const Edge& e : edges_)
        {
            arcs.emplace_back(e.a, e.b);
            arcs.emplace_back(e.b, e.a);
            weights.push_back({e.time});
            weights.push_back({e.time});
        }
        auto graph = std::make_shared<Graph>();
        graph->csr = Graph::Csr(boost::edges_are_unsorted_multi_pass, arcs.begin(), arcs.end(),
                                weights.begin(), size());
        graph_ = graph;
        adjacency_.assign(size(), {});
        UnionFind sets(size());
        for (const Edge& e : edges_)
        {
            adjacency_[e.a].emplace_back(e.b, e.time);
            adjacency_[e.b].emplace_back(e.a, e.time);
            sets.join(e.a, e.b);
        }
        components_.assign(size(), -1);
        std::vector<int> label(size(), -1);
        componentCount_ = 0;
        for (std::size_t i = 0; i < size(); ++i)
        {
            const std::size_t root = sets.find(i);
            if (label[root] < 0)
                label[root] = componentCount_++;
            components_[i] = label[root];
        }
        placeLandmarks();
    }

    void SphereRoadmap::placeLandmarks()
    {
        landmarks_ = std::min(kLandmarks, size());
        landmarkTimes_.assign(size() * landmarks_, kInf);
        std::vector<double> nearestLandmark(size(), kInf);  // the least time from a landmark placed so far
        std::uint32_t next = 0;
        for (std::size_t l = 0; l < landmarks_; ++l)
        {
            const std::vector<double> times = shortestTimes(next);
            for (std::size_t v = 0; v < size(); ++v)
            {
                landmarkTimes_[v * landmarks_ + l] = times[v];
                nearestLandmark[v] = std::min(nearestLandmark[v], times[v]);
            }
            // Unreached nodes (another component) count as the slowest.
            next = static_cast<std::uint32_t>(
                std::max_element(nearestLandmark.begin(), nearestLandmark.end()) - nearestLandmark.begin());
        }
    }
}  // namespace ompl_hnt
