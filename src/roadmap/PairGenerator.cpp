#include "ompl_hnt/roadmap/PairGenerator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "BallSampling.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/Progress.h"
#include "ompl_hnt/util/Random.h"

namespace ompl_hnt
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();

        // The paper's weak bound: the graph time less the joins at both ends (with d_G shrunk by the
        // roadmap's stretch), never below the straight line.
        double lowerBound(double straight, double dG, double joins, const PairOptions& o)
        {
            return std::max(straight, dG / o.lowerStretch - o.lowerSlack * joins);
        }

        // Nodes of one component with cumulative weights, for weighted draws by bisection.
        struct WeightedNodes
        {
            std::vector<std::uint32_t> nodes;
            std::vector<double> cumulative;

            std::uint32_t draw(SplitMix64& rng) const
            {
                const double u = rng.uniform() * cumulative.back();
                const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u);
                return nodes[std::min<std::size_t>(static_cast<std::size_t>(it - cumulative.begin()),
                                                   nodes.size() - 1)];
            }
        };

        std::vector<WeightedNodes> weightedComponents(const SphereRoadmap& roadmap, NodeWeighting weighting)
        {
            std::vector<WeightedNodes> byComponent(static_cast<std::size_t>(roadmap.componentCount()));
            const double d = static_cast<double>(roadmap.dimension());
            double volume = 0;
            for (std::uint32_t i = 0; i < roadmap.size(); ++i)
                volume += std::pow(roadmap.radii()[i], d);
            // Shares of one draw: a node's share of the count, of the volume, or the mean of both.
            const double byCount = weighting == NodeWeighting::Volume  ? 0.0
                                   : weighting == NodeWeighting::Mixed ? 0.5
                                                                       : 1.0;
            for (std::uint32_t i = 0; i < roadmap.size(); ++i)
            {
                auto& c = byComponent[static_cast<std::size_t>(roadmap.components()[i])];
                const double w = byCount / static_cast<double>(roadmap.size()) +
                                 (1 - byCount) * std::pow(roadmap.radii()[i], d) / volume;
                c.nodes.push_back(i);
                c.cumulative.push_back((c.cumulative.empty() ? 0.0 : c.cumulative.back()) + w);
            }
            return byComponent;
        }

        Eigen::VectorXd uniformPoint(const Bounds& box, SplitMix64& rng)
        {
            Eigen::VectorXd q(box.lo().size());
            for (Eigen::Index a = 0; a < q.size(); ++a)
                q[a] = rng.uniform(box.lo()[a], box.hi()[a]);
            return q;
        }

        std::size_t freePairCount(const PairOptions& o)
        {
            return static_cast<std::size_t>(std::llround(o.freeShare * static_cast<double>(o.pairs)));
        }

        // Draws that estimate the free share of the bounds, and the most the free ends may cost in all.
        constexpr int kShareDraws = 20000;
        constexpr double kFreeEndDraws = 1e7;

        // Uniform over the states with at least plan.clearance, or uniform in a random node's free sphere
        // where plan.insideSpheres says uniform draws would cost too much (or if 100000 found none).
        Eigen::VectorXd uniformFree(const SphereRoadmap& rm, const PairGenerator::FreeEnds& plan,
                                    SplitMix64& rng)
        {
            const SpeedField& field = rm.field();
            for (int attempt = 0; attempt < 100000 && !plan.insideSpheres; ++attempt)
            {
                const Eigen::VectorXd q = uniformPoint(field.scene().bounds(), rng);
                if (field.scene().clearance(q) >= plan.clearance)
                    return q;
            }
            const auto node = static_cast<Eigen::Index>(rng.uniform() * static_cast<double>(rm.size()));
            return sampleBall(rm.centers().col(node), rm.radii()[node], field.scene().bounds(), rng);
        }

        // One end-to-end query joined to the roadmap: the nodes reached by straight segments and their times.
        struct Joined
        {
            Eigen::VectorXd start, goal;
            std::optional<std::uint32_t> ns, ng;
            double ts = 0, tg = 0;

            bool routed(const SphereRoadmap& rm) const
            {
                return ns && ng && rm.components()[*ns] == rm.components()[*ng];
            }

            PairBounds bounds(double dG, const PairOptions& o) const
            {
                const double straight = (start - goal).norm();
                if (!std::isfinite(dG))
                    return {kInf, straight};
                const double upper = ts + dG + tg;
                return {upper, std::min(upper, lowerBound(straight, dG, ts + tg, o))};
            }
        };

        Joined joinBoth(const SphereRoadmap& rm, const Eigen::VectorXd& start, const Eigen::VectorXd& goal)
        {
            Joined j{start, goal, {}, {}, 0, 0};
            j.ns = rm.join(start, &j.ts);
            j.ng = rm.join(goal, &j.tg);
            return j;
        }

        void fillEnds(PairDataset& data, Eigen::Index i, const SpeedField& field,
                      const Eigen::VectorXd& start, const Eigen::VectorXd& goal, const PairBounds& bounds)
        {
            Eigen::VectorXd gs, gg;
            data.speedStart[i] = static_cast<float>(field.speed(start, &gs));
            data.speedGoal[i] = static_cast<float>(field.speed(goal, &gg));
            data.start.col(i) = start.cast<float>();
            data.goal.col(i) = goal.cast<float>();
            data.gradientStart.col(i) = gs.cast<float>();
            data.gradientGoal.col(i) = gg.cast<float>();
            data.upper[i] = static_cast<float>(bounds.upper);
            data.lower[i] = static_cast<float>(bounds.lower);
        }

        // Columns offset, offset + 1, ... of data from joined pairs, with one Dijkstra per distinct start
        // node, not per pair.
        void fillJoined(PairDataset& data, Eigen::Index offset, const SphereRoadmap& rm,
                        const std::vector<Joined>& joined, const PairOptions& o, Progress* progress)
        {
            std::vector<std::vector<std::size_t>> byNode(rm.size());
            for (std::size_t i = 0; i < joined.size(); ++i)
            {
                if (joined[i].routed(rm))
                    byNode[*joined[i].ns].push_back(i);
                else
                {
                    fillEnds(data, offset + static_cast<Eigen::Index>(i), rm.field(), joined[i].start,
                             joined[i].goal, joined[i].bounds(kInf, o));
                    if (progress)
                        progress->add();
                }
            }
            const auto nodes = static_cast<std::ptrdiff_t>(rm.size());
#pragma omp parallel for schedule(dynamic, 4)
            for (std::ptrdiff_t node = 0; node < nodes; ++node)
            {
                const auto& members = byNode[static_cast<std::size_t>(node)];
                if (members.empty())
                    continue;
                const std::vector<double> times = rm.shortestTimes(static_cast<std::uint32_t>(node));
                for (std::size_t i : members)
                {
                    fillEnds(data, offset + static_cast<Eigen::Index>(i), rm.field(), joined[i].start,
                             joined[i].goal, joined[i].bounds(times[*joined[i].ng], o));
                    if (progress)
                        progress->add();
                }
            }
        }

        // The source nodes' graph times and their nearest nodes, one Dijkstra per source.
        struct Sources
        {
            std::vector<std::uint32_t> nodes;
            std::vector<std::vector<double>> times;
            std::vector<std::vector<std::uint32_t>> nearest;
        };

        Sources runSources(const SphereRoadmap& roadmap, const std::vector<WeightedNodes>& components,
                           const PairOptions& o)
        {
            Sources s;
            SplitMix64 rng(o.seed, 0xC0FFEE);
            WeightedNodes all;
            for (const auto& c : components)
                for (std::size_t k = 0; k < c.nodes.size(); ++k)
                {
                    all.nodes.push_back(c.nodes[k]);
                    const double w = c.cumulative[k] - (k ? c.cumulative[k - 1] : 0.0);
                    all.cumulative.push_back((all.cumulative.empty() ? 0.0 : all.cumulative.back()) + w);
                }
            const std::size_t count = std::min(o.sources, roadmap.size());
            const auto focused =
                o.focusNodes.empty() || count == roadmap.size()
                    ? std::size_t{0}
                    : static_cast<std::size_t>(std::lround(o.focusShare * static_cast<double>(count)));
            for (std::size_t k = 0; k < count; ++k)
                s.nodes.push_back(
                    k < focused ? o.focusNodes[static_cast<std::size_t>(rng.uniform() * o.focusNodes.size())]
                    : count == roadmap.size() ? static_cast<std::uint32_t>(k)
                                              : all.draw(rng));
            s.times.resize(count);
            s.nearest.resize(count);
#pragma omp parallel for schedule(dynamic, 4)
            for (std::size_t k = 0; k < count; ++k)
            {
                s.times[k] = roadmap.shortestTimes(s.nodes[k]);
                std::vector<std::uint32_t> order;
                for (std::uint32_t j = 0; j < roadmap.size(); ++j)
                    if (std::isfinite(s.times[k][j]))
                        order.push_back(j);
                const std::size_t near = std::min(o.nearNodes, order.size());
                std::partial_sort(
                    order.begin(), order.begin() + static_cast<std::ptrdiff_t>(near), order.end(),
                    [&](std::uint32_t a, std::uint32_t b) { return s.times[k][a] < s.times[k][b]; });
                order.resize(near);
                s.nearest[k] = std::move(order);
            }
            return s;
        }
    }  // namespace

    PairGenerator::PairGenerator(std::shared_ptr<const SphereRoadmap> roadmap) : roadmap_(std::move(roadmap))
    {
        if (!roadmap_)
            throw ArgumentError("pair generator: no roadmap");
    }

    PairDataset PairGenerator::generate(const PairOptions& o, Progress* progress) const
    {
        if (o.pairs == 0)
            throw ArgumentError("pair generator: the number of pairs must be at least 1");
        if (!(o.nearShare >= 0 && o.nearShare <= 1) || !(o.freeShare >= 0 && o.freeShare <= 1) ||
            !(o.lowerSlack >= 0) || o.sources == 0 || !(o.lowerStretch >= 1) ||
            !std::isfinite(o.lowerSlack + o.lowerStretch) || !(o.focusShare >= 0 && o.focusShare <= 1))
            throw ArgumentError(
                "pair generator: nearShare, freeShare and focusShare must be in [0, 1], lowerSlack finite "
                "and "
                ">= 0, lowerStretch finite and >= 1, sources >= 1");
        for (const std::uint32_t node : o.focusNodes)
            if (node >= roadmap_->size())
                throw ArgumentError("pair generator: focus node " + std::to_string(node) +
                                    " of a roadmap of " + std::to_string(roadmap_->size()) + " nodes");
        const SphereRoadmap& rm = *roadmap_;
        const SpeedField& field = rm.field();
        const Bounds& box = field.scene().bounds();
        const auto components = weightedComponents(rm, o.weighting);
        const Sources sources = runSources(rm, components, o);

        const std::size_t freePairs = freePairCount(o);
        PairDataset data;
        data.resize(rm.dimension(), o.pairs);
        const auto n = static_cast<std::ptrdiff_t>(o.pairs - freePairs);
#pragma omp parallel for schedule(dynamic, 64)
        for (std::ptrdiff_t i = 0; i < n; ++i)
        {
            SplitMix64 rng(o.seed, static_cast<std::uint64_t>(i));
            const std::size_t k = static_cast<std::size_t>(i) % sources.nodes.size();
            const std::uint32_t ns = sources.nodes[k];
            const bool near = rng.uniform() < o.nearShare;
            const std::uint32_t ng =
                near ? sources.nearest[k][static_cast<std::size_t>(rng.uniform() * sources.nearest[k].size())]
                     : components[static_cast<std::size_t>(rm.components()[ns])].draw(rng);
            const Eigen::VectorXd cs = rm.centers().col(ns), cg = rm.centers().col(ng);
            const Eigen::VectorXd qs = sampleBall(cs, rm.radii()[ns], box, rng);
            const Eigen::VectorXd qg = sampleBall(cg, rm.radii()[ng], box, rng);
            const double ts = field.segmentTime(qs, cs), tg = field.segmentTime(cg, qg);
            const double dG = sources.times[k][ng];
            PairBounds b{ts + dG + tg, lowerBound((qs - qg).norm(), dG, ts + tg, o)};
            if (ns == ng)  // both ends in one free ball: the straight segment is a path too
                b.upper = std::min(b.upper, field.segmentTime(qs, qg));
            b.lower = std::min(b.lower, b.upper);
            fillEnds(data, i, field, qs, qg, b);
            if (progress)
                progress->add();
        }
        std::vector<Joined> joined(freePairs);
        const FreeEnds plan = freePairs > 0 ? freeEnds(o) : FreeEnds{};
#pragma omp parallel for schedule(dynamic, 64)
        for (std::ptrdiff_t i = 0; i < static_cast<std::ptrdiff_t>(freePairs); ++i)
        {
            SplitMix64 rng(o.seed, static_cast<std::uint64_t>(n + i));
            const Eigen::VectorXd qs = uniformFree(rm, plan, rng);
            joined[static_cast<std::size_t>(i)] = joinBoth(rm, qs, uniformFree(rm, plan, rng));
        }
        fillJoined(data, n, rm, joined, o, progress);
        return data;
    }

    PairGenerator::FreeEnds PairGenerator::freeEnds(const PairOptions& options) const
    {
        const std::size_t ends = 2 * freePairCount(options);
        const SpeedField& field = roadmap_->field();
        SplitMix64 rng(12345, 0);
        int far = 0, free = 0;  // draws at least d_min from contact, and free draws
        for (int attempt = 0; attempt < kShareDraws; ++attempt)
        {
            const double c = field.scene().clearance(uniformPoint(field.scene().bounds(), rng));
            far += c >= field.dMin();
            free += c > 0;
        }
        FreeEnds plan;
        plan.clearance = far > 0 ? field.dMin() : 1e-12;
        plan.freeShare = static_cast<double>(free) / kShareDraws;
        const int hits = far > 0 ? far : free;
        plan.insideSpheres = hits == 0 || static_cast<double>(ends) * kShareDraws / hits > kFreeEndDraws;
        return plan;
    }

    PairBounds PairGenerator::bounds(const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                                     const PairOptions& options) const
    {
        const Joined j = joinBoth(*roadmap_, start, goal);
        return j.bounds(j.routed(*roadmap_) ? roadmap_->shortestTimes(*j.ns)[*j.ng] : kInf, options);
    }

    PairDataset PairGenerator::distanceUniform(std::size_t pairs, std::uint64_t seed,
                                               double maxDistanceRelative, Progress* progress) const
    {
        if (pairs == 0)
            throw ArgumentError("pair generator: the number of pairs must be at least 1");
        if (!(maxDistanceRelative > 0))
            throw ArgumentError("pair generator: the maximum distance must be > 0");
        const SphereRoadmap& rm = *roadmap_;
        const SpeedField& field = rm.field();
        const Scene& scene = field.scene();
        const Bounds& box = scene.bounds();
        const double maxDistance = maxDistanceRelative * box.maxExtent();
        std::vector<Joined> joined(pairs);
        const auto n = static_cast<std::ptrdiff_t>(pairs);
#pragma omp parallel for schedule(dynamic, 64)
        for (std::ptrdiff_t i = 0; i < n; ++i)
        {
            SplitMix64 rng(seed, static_cast<std::uint64_t>(i));
            Eigen::VectorXd qs = uniformPoint(box, rng), qg;
            for (int attempt = 0; attempt < 100000; ++attempt)
            {
                qs = uniformPoint(box, rng);
                if (scene.isValid(qs) && (field.speed(qs) < 1.0 || rng.uniform() < 0.25))
                    break;
            }
            qg = qs;
            for (int attempt = 0; attempt < 1000; ++attempt)
            {
                Eigen::VectorXd dir(qs.size());
                for (Eigen::Index a = 0; a < dir.size(); ++a)
                    dir[a] = rng.normal();
                const Eigen::VectorXd candidate = qs + dir.normalized() * rng.uniform(0.0, maxDistance);
                if (scene.isValid(candidate))
                {
                    qg = candidate;
                    break;
                }
            }
            joined[static_cast<std::size_t>(i)] = joinBoth(rm, qs, qg);
        }
        PairDataset data;
        data.resize(scene.dimension(), pairs);
        fillJoined(data, 0, rm, joined, PairOptions{}, progress);
        return data;
    }
}  // namespace ompl_hnt
