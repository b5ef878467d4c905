#include "ompl_hnt/roadmap/SphereRoadmap.h"

// OMPL 1.5's GNAT header uses std::cout without including <iostream>.
#include <iostream>

#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>
#include <algorithm>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <numeric>
#include <queue>
#include <unordered_map>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/Components.h"
#include "ompl_hnt/geometry/FreeStateSampler.h"
#include "ompl_hnt/util/BinaryFile.h"
#include "ompl_hnt/util/Progress.h"

namespace ompl_hnt
{
    namespace
    {
        constexpr char kMagic[9] = "HNTRMAP1";
        constexpr std::uint32_t kVersion = 2;  // 2: statistics field by field, with the bridge phase's
        constexpr double kInf = std::numeric_limits<double>::infinity();

        int indexCells(std::size_t dimension)
        {
            return dimension == 2 ? 256 : 64;
        }

        // Free draws are scored in parallel batches, then accepted in draw order, so the roadmap depends
        // only on the seed, never on the thread count.
        constexpr std::size_t kBatch = 1024;

        SphereRoadmap::BuildStats readStats(BinaryReader& r)
        {
            SphereRoadmap::BuildStats s;
            s.samples = r.get<std::uint64_t>();
            s.covered = r.get<std::uint64_t>();
            s.tooClose = r.get<std::uint64_t>();
            s.budgetReached = r.get<std::uint8_t>() != 0;
            s.seconds = r.get<double>();
            s.bridgeSamples = r.get<std::uint64_t>();
            s.bridges = r.get<std::uint64_t>();
            return s;
        }

        // Format 1 stored the statistics as a raw struct without the bridge phase's counts.
        SphereRoadmap::BuildStats readFormat1Stats(BinaryReader& r)
        {
            struct Format1
            {
                std::size_t samples, covered, tooClose;
                bool budgetReached;
                double seconds;
            };
            const auto old = r.get<Format1>();
            SphereRoadmap::BuildStats s;
            s.samples = old.samples;
            s.covered = old.covered;
            s.tooClose = old.tooClose;
            s.budgetReached = old.budgetReached;
            s.seconds = old.seconds;
            return s;
        }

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

    struct SphereRoadmap::Graph
    {
        struct Weight
        {
            double time;
        };
        using Csr = boost::compressed_sparse_row_graph<boost::directedS, boost::no_property, Weight>;
        Csr csr;
    };

    SphereRoadmap::SphereRoadmap(std::shared_ptr<const SpeedField> field, Eigen::MatrixXd centers,
                                 Eigen::VectorXd radii)
        : field_(std::move(field)),
          centers_(std::move(centers)),
          radii_(std::move(radii)),
          index_(field_->scene().bounds(), indexCells(field_->scene().dimension()))
    {
        for (Eigen::Index i = 0; i < radii_.size(); ++i)
            index_.insert(static_cast<std::uint32_t>(i), centers_.col(i), radii_[i]);
    }

    std::shared_ptr<const SphereRoadmap> SphereRoadmap::build(std::shared_ptr<const SpeedField> field,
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
        SphereIndex index(scene.bounds(), indexCells(scene.dimension()));
        std::vector<Eigen::VectorXd> centers;
        std::vector<double> radii;
        BuildStats stats;
        std::size_t run = 0, free = 0;
        const std::size_t maxSamples = std::max<std::size_t>(2000000, 400 * options.maxNodes);
        std::vector<Eigen::VectorXd> batch(kBatch);
        std::vector<double> clearance(kBatch);
        bool done = false;
        while (!done && stats.samples < maxSamples)
        {
            for (auto& q : batch)
                q = draws.uniform();
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < kBatch; ++i)
                clearance[i] = scene.clearance(batch[i]);
            for (std::size_t i = 0; i < kBatch && !done; ++i)
            {
                ++stats.samples;
                if (!(clearance[i] > 0))
                    continue;
                ++free;
                const double r = scene.robot().freeRadius(clearance[i]);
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
            if (free == 0 && stats.samples >= 100000)
                break;
        }
        if (radii.empty())
            throw ArgumentError("roadmap: scene '" + scene.name() +
                                "' has no free space with clearance above " + std::to_string(minRadius) +
                                " (" + std::to_string(stats.samples) + " samples)");
        Eigen::MatrixXd c(static_cast<Eigen::Index>(scene.dimension()),
                          static_cast<Eigen::Index>(centers.size()));
        for (std::size_t i = 0; i < centers.size(); ++i)
            c.col(static_cast<Eigen::Index>(i)) = centers[i];
        std::shared_ptr<SphereRoadmap> roadmap(new SphereRoadmap(
            field, std::move(c),
            Eigen::Map<Eigen::VectorXd>(radii.data(), static_cast<Eigen::Index>(radii.size()))));
        roadmap->connect(options.neighbours);
        roadmap->bridge(draws, options, minRadius, stats);
        roadmap->finish();
        stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        roadmap->stats_ = stats;
        return roadmap;
    }

    void SphereRoadmap::connect(std::size_t neighbours)
    {
        const std::size_t n = size();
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
                const auto self = static_cast<std::uint32_t>(i);
                auto& mine = candidates[i];
                nn.nearestK(self, neighbours + 1, found);
                for (std::uint32_t j : found)
                    if (j != self)
                        mine.push_back(j);
                // Overlaps, found from the larger sphere: r_j <= r_i and |c_i - c_j| < r_i + r_j <= 2 r_i.
                nn.nearestR(self, 2.0 * radii_[self], found);
                for (std::uint32_t j : found)
                    if (j != self && radii_[j] <= radii_[self] &&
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
        auto visible = [&](const Eigen::VectorXd& q, const std::function<bool(std::uint32_t)>& wanted)
        {
            for (const std::uint32_t j : near)
            {
                const double t = wanted(j) ? field_->freeSegmentTime(q, centers_.col(j)) : kInf;
                if (std::isfinite(t))
                    return std::optional<std::pair<std::uint32_t, double>>({j, t});
            }
            return std::optional<std::pair<std::uint32_t, double>>();
        };
        while (stats.bridgeSamples < budget && stats.bridges < kMaxBridges)
        {
            for (auto& q : batch)
                q = draws.uniform();
#pragma omp parallel for schedule(static)
            for (std::size_t i = 0; i < kBatch; ++i)
                clearance[i] = scene.clearance(batch[i]);
            for (std::size_t i = 0; i < kBatch; ++i)
            {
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
    }

    std::vector<double> SphereRoadmap::shortestTimes(std::uint32_t source) const
    {
        if (source >= size())
            throw ArgumentError("roadmap: node " + std::to_string(source) + " does not exist");
        std::vector<double> times(size(), kInf);
        boost::dijkstra_shortest_paths(graph_->csr, source,
                                       boost::weight_map(boost::get(&Graph::Weight::time, graph_->csr))
                                           .distance_map(boost::make_iterator_property_map(
                                               times.begin(), boost::get(boost::vertex_index, graph_->csr)))
                                           .distance_inf(kInf));
        return times;
    }

    std::vector<std::uint32_t> SphereRoadmap::nearest(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                      std::size_t k) const
    {
        std::vector<std::pair<double, std::uint32_t>> byDistance;
        for (std::uint32_t i = 0; i < size(); ++i)
            byDistance.emplace_back((centers_.col(i) - q).squaredNorm(), i);
        k = std::min(k, byDistance.size());
        std::partial_sort(byDistance.begin(), byDistance.begin() + static_cast<std::ptrdiff_t>(k),
                          byDistance.end());
        std::vector<std::uint32_t> ids(k);
        for (std::size_t m = 0; m < k; ++m)
            ids[m] = byDistance[m].second;
        return ids;
    }

    std::optional<std::uint32_t> SphereRoadmap::join(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                     double* time) const
    {
        std::optional<std::uint32_t> best;
        double bestTime = kInf;
        auto consider = [&](std::uint32_t i, bool knownFree)
        {
            const double t = knownFree ? field_->segmentTime(q, centers_.col(i))
                                       : field_->freeSegmentTime(q, centers_.col(i));
            if (t < bestTime)
            {
                bestTime = t;
                best = i;
            }
        };
        // q and the centre of a ball holding it are joined inside that ball.
        index_.forEachContaining(q, [&](std::uint32_t i) { consider(i, true); });
        if (!best)
        {
            // The 16 nearest first; a query in a narrow passage (an arm's goal inside a box) may need more,
            // so widen by 16 at a time up to 64 while none is reachable.
            const std::vector<std::uint32_t> near = nearest(q, 64);
            for (std::size_t m = 0; m < near.size() && !(best && m % 16 == 0); ++m)
                consider(near[m], false);
        }
        if (time)
            *time = bestTime;
        return best;
    }

    std::vector<std::uint32_t> SphereRoadmap::route(const Eigen::Ref<const Eigen::VectorXd>& start,
                                                    const Eigen::Ref<const Eigen::VectorXd>& goal) const
    {
        auto joined = [&](const Eigen::Ref<const Eigen::VectorXd>& q, const char* what)
        {
            const auto node = join(q);
            if (!node)
                throw ArgumentError(
                    std::string(what) + " (" + formatPoint(q) +
                    ") is outside every roadmap component: no node is reachable by a straight "
                    "free segment");
            return *node;
        };
        const std::uint32_t from = joined(start, "start"), to = joined(goal, "goal");
        if (components_[from] != components_[to])
            throw ArgumentError("start (" + formatPoint(start) + ") and goal (" + formatPoint(goal) +
                                ") lie in different roadmap components");
        std::vector<std::uint32_t> previous(size());
        std::vector<double> times(size(), kInf);
        boost::dijkstra_shortest_paths(
            graph_->csr, from,
            boost::weight_map(boost::get(&Graph::Weight::time, graph_->csr))
                .predecessor_map(boost::make_iterator_property_map(
                    previous.begin(), boost::get(boost::vertex_index, graph_->csr)))
                .distance_map(boost::make_iterator_property_map(times.begin(),
                                                                boost::get(boost::vertex_index, graph_->csr)))
                .distance_inf(kInf));
        std::vector<std::uint32_t> nodes{to};
        while (nodes.back() != from)
            nodes.push_back(previous[nodes.back()]);
        std::reverse(nodes.begin(), nodes.end());
        return nodes;
    }

    double SphereRoadmap::coverage(std::size_t samples, std::uint64_t seed) const
    {
        FreeStateSampler sampler(field_->scenePtr(), seed);
        std::size_t inside = 0;
        for (std::size_t i = 0; i < samples; ++i)
            inside += index_.contains(sampler.sample());
        return samples ? static_cast<double>(inside) / static_cast<double>(samples) : 0.0;
    }

    void SphereRoadmap::save(const std::string& path) const
    {
        const Scene& scene = field_->scene();
        BinaryWriter w;
        w.putString(scene.name());
        w.put<std::uint32_t>(static_cast<std::uint32_t>(dimension()));
        w.putArray(scene.bounds().lo().data(), dimension());
        w.putArray(scene.bounds().hi().data(), dimension());
        w.put(field_->dMin());
        w.put(field_->dMax());
        w.putArray(centers_.data(), static_cast<std::size_t>(centers_.size()));
        w.putArray(radii_.data(), size());
        w.putArray(edges_.data(), edges_.size());
        w.put<std::uint64_t>(stats_.samples);
        w.put<std::uint64_t>(stats_.covered);
        w.put<std::uint64_t>(stats_.tooClose);
        w.put<std::uint8_t>(stats_.budgetReached);
        w.put(stats_.seconds);
        w.put<std::uint64_t>(stats_.bridgeSamples);
        w.put<std::uint64_t>(stats_.bridges);
        w.save(path, kMagic, kVersion);
    }

    std::shared_ptr<const SphereRoadmap> SphereRoadmap::load(const std::string& path,
                                                             std::shared_ptr<const SpeedField> field)
    {
        BinaryReader r(path, kMagic, kVersion, "roadmap", 1);
        const Scene& scene = field->scene();
        const std::string name = r.getString();
        const auto d = r.get<std::uint32_t>();
        if (d != scene.dimension())
            r.fail("built for a " + std::to_string(d) + "D scene ('" + name + "'), this scene is " +
                   std::to_string(scene.dimension()) + "D");
        auto lo = r.getArray<double>(d), hi = r.getArray<double>(d);
        if (lo.size() != d || hi.size() != d)
            r.fail("bounds of the wrong dimension");
        const bool sameBounds = [&]
        {
            try
            {
                const auto k = static_cast<Eigen::Index>(d);
                return scene.bounds().firstDifferingAxis(Bounds(Eigen::Map<Eigen::VectorXd>(lo.data(), k),
                                                                Eigen::Map<Eigen::VectorXd>(hi.data(), k))) <
                       0;
            }
            catch (const ArgumentError& e)
            {
                r.fail(e.what());
            }
        }();
        if (!sameBounds)
            r.fail("built for scene '" + name + "' whose bounds differ from this scene's");
        const double dMin = r.get<double>(), dMax = r.get<double>();
        if (std::abs(dMin - field->dMin()) > 1e-12 * dMax || std::abs(dMax - field->dMax()) > 1e-12 * dMax)
            r.fail("built with speed parameters d_min " + std::to_string(dMin) + ", d_max " +
                   std::to_string(dMax) + ", not this field's");
        auto centers = r.getArray<double>();
        auto radii = r.getArray<double>();
        auto edges = r.getArray<Edge>();
        const BuildStats stats = r.version() == 1 ? readFormat1Stats(r) : readStats(r);
        r.expectEnd();
        const std::size_t n = radii.size();
        if (centers.size() != n * d || n == 0)
            r.fail("node arrays disagree");
        for (const Edge& e : edges)
            if (e.a >= n || e.b >= n || !(e.time >= 0))
                r.fail("edge refers to a missing node or has a bad time");
        std::shared_ptr<SphereRoadmap> roadmap(new SphereRoadmap(
            std::move(field), Eigen::Map<Eigen::MatrixXd>(centers.data(), d, static_cast<Eigen::Index>(n)),
            Eigen::Map<Eigen::VectorXd>(radii.data(), static_cast<Eigen::Index>(n))));
        roadmap->edges_ = std::move(edges);
        roadmap->stats_ = stats;
        roadmap->finish();
        return roadmap;
    }
}  // namespace ompl_hnt
