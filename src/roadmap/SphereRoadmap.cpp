#include "ompl_hnt/roadmap/SphereRoadmap.h"

#include <algorithm>
#include <boost/graph/astar_search.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cmath>
#include <limits>
#include <numeric>

#include "SphereRoadmapGraph.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/util/Fingerprint.h"

namespace ompl_hnt
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
    }  // namespace

    SphereRoadmap::SphereRoadmap(std::shared_ptr<const SpeedField> field, Eigen::MatrixXd centers,
                                 Eigen::VectorXd radii)
        : field_(std::move(field)),
          centers_(std::move(centers)),
          radii_(std::move(radii)),
          index_(field_->scene().bounds(), sphereIndexCells(field_->scene().dimension())),
          sceneFingerprint_(field_->scene().fingerprint())
    {
        for (Eigen::Index i = 0; i < radii_.size(); ++i)
            index_.insert(static_cast<std::uint32_t>(i), centers_.col(i), radii_[i]);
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

    namespace
    {
        /// The nearest nodes that join() and entry() try to join a state to.
        constexpr std::size_t kJoinCandidates = 64;
    }  // namespace

    std::vector<std::uint32_t> SphereRoadmap::nearest(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                      std::size_t k) const
    {
        // Every centre's squared distance in one vectorised pass, then the k smallest in order.
        thread_local Eigen::RowVectorXd squared;
        squared = (centers_.colwise() - q).colwise().squaredNorm();
        std::vector<std::uint32_t> ids(size());
        std::iota(ids.begin(), ids.end(), 0u);
        k = std::min(k, ids.size());
        const auto closer = [&](std::uint32_t a, std::uint32_t b)
        { return squared[a] < squared[b] || (squared[a] == squared[b] && a < b); };
        std::nth_element(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(k), ids.end(), closer);
        ids.resize(k);
        std::sort(ids.begin(), ids.end(), closer);
        return ids;
    }

    std::optional<std::uint32_t> SphereRoadmap::quickestHolding(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                                double* time) const
    {
        // q and the centre of a ball holding it are joined inside that ball: no check.
        std::optional<std::uint32_t> best;
        *time = kInf;
        index_.forEachContaining(q,
                                 [&](std::uint32_t i)
                                 {
                                     if ((q - centers_.col(i)).norm() >= *time)
                                         return;
                                     const double t = field_->segmentTime(q, centers_.col(i));
                                     if (t < *time)
                                     {
                                         *time = t;
                                         best = i;
                                     }
                                 });
        return best;
    }

    std::optional<std::uint32_t> SphereRoadmap::entry(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        double time = kInf;
        if (const auto holding = quickestHolding(q, &time))
            return holding;
        const Scene& scene = field_->scene();
        if (!scene.bounds().contains(q))
            return std::nullopt;
        for (const std::uint32_t i : nearest(q, kJoinCandidates))
            if (scene.isSegmentValid(q, centers_.col(i)))
                return i;
        return std::nullopt;
    }

    std::optional<std::uint32_t> SphereRoadmap::join(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                     double* time) const
    {
        double bestTime = kInf;
        std::optional<std::uint32_t> best = quickestHolding(q, &bestTime);
        if (!best)
        {
            // The 16 nearest first; a query in a narrow passage (an arm's goal inside a box) may need more,
            // so widen by 16 at a time up to 64 while none is reachable. S* <= 1, so a segment takes at
            // least its length: one no shorter than the best time is skipped, and a walk stops once it is
            // slower.
            const std::vector<std::uint32_t> near = nearest(q, kJoinCandidates);
            for (std::size_t m = 0; m < near.size() && !(best && m % 16 == 0); ++m)
            {
                const auto c = centers_.col(near[m]);
                if ((q - c).norm() >= bestTime)
                    continue;
                const double t = field_->freeSegmentTime(q, c, bestTime);
                if (t < bestTime)
                {
                    bestTime = t;
                    best = near[m];
                }
            }
        }
        if (time)
            *time = bestTime;
        return best;
    }

    namespace
    {
        /** The A* search's stop: thrown when the goal leaves the queue, its time final. */
        struct GoalReached
        {
        };

        struct StopAtGoal : boost::default_astar_visitor
        {
            std::size_t goal;
            template <typename Graph>
            void examine_vertex(std::size_t v, const Graph&) const
            {
                if (v == goal)
                    throw GoalReached{};
            }
        };
    }  // namespace

    std::vector<std::uint32_t> SphereRoadmap::quickestPredecessors(std::uint32_t from, std::uint32_t to) const
    {
        // A* stops once the goal is settled.
        const auto lowerBound = [&](std::size_t v) { return timeBound(v, to); };
        std::vector<std::uint32_t> previous(size());
        std::vector<double> times(size(), kInf), estimates(size(), kInf);
        const auto index = boost::get(boost::vertex_index, graph_->csr);
        try
        {
            boost::astar_search(
                graph_->csr, from, lowerBound,
                boost::weight_map(boost::get(&Graph::Weight::time, graph_->csr))
                    .predecessor_map(boost::make_iterator_property_map(previous.begin(), index))
                    .distance_map(boost::make_iterator_property_map(times.begin(), index))
                    .rank_map(boost::make_iterator_property_map(estimates.begin(), index))
                    .visitor(StopAtGoal{{}, to})
                    .distance_inf(kInf));
        }
        catch (const GoalReached&)
        {
        }
        return previous;
    }

    double SphereRoadmap::timeBound(std::size_t v, std::size_t goal) const
    {
        // S* <= 1, so an edge takes at least its length: the straight distance never overestimates; nor
        // does a landmark's difference of times (both a little less, for the rounding of sums and
        // quadrature).
        double bound =
            (centers_.col(static_cast<Eigen::Index>(v)) - centers_.col(static_cast<Eigen::Index>(goal)))
                .norm();
        const double *tv = landmarkTimes_.data() + v * landmarks_,
                     *tg = landmarkTimes_.data() + goal * landmarks_;
        for (std::size_t l = 0; l < landmarks_; ++l)
            if (tv[l] < kInf && tg[l] < kInf)
                bound = std::max(bound, std::abs(tv[l] - tg[l]));
        return (1.0 - 1e-9) * bound;
    }

    std::vector<std::uint32_t> SphereRoadmap::route(const Eigen::Ref<const Eigen::VectorXd>& start,
                                                    const Eigen::Ref<const Eigen::VectorXd>& goal) const
    {
        auto joined = [&](const Eigen::Ref<const Eigen::VectorXd>& q, const char* what)
        {
            const auto node = entry(q);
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
        const std::vector<std::uint32_t> previous = quickestPredecessors(from, to);
        std::vector<std::uint32_t> nodes{to};
        while (nodes.back() != from)
            nodes.push_back(previous[nodes.back()]);
        std::reverse(nodes.begin(), nodes.end());
        return nodes;
    }

    std::uint64_t SphereRoadmap::fingerprint() const
    {
        Fingerprint f;
        f.add<std::uint64_t>(dimension()).add<std::uint64_t>(size());
        f.addBytes(centers_.data(), sizeof(double) * static_cast<std::size_t>(centers_.size()));
        f.addBytes(radii_.data(), sizeof(double) * static_cast<std::size_t>(radii_.size()));
        for (const Edge& e : edges_)
            f.add(e.a).add(e.b).add(e.time);
        return f.value();
    }

    bool SphereRoadmap::fitsScene(const Scene& scene) const
    {
        return sceneFingerprint_ == 0 || sceneFingerprint_ == scene.fingerprint();
    }

    SphereRoadmap::Coverage SphereRoadmap::coverage(std::size_t samples, std::uint64_t seed) const
    {
        FreeStateSampler sampler(field_->scenePtr(), seed);
        const Scene& scene = field_->scene();
        Coverage c;
        std::size_t inside = 0;
        for (; c.free < samples && c.draws < kCoverageDrawsPerSample * samples; ++c.draws)
        {
            const Eigen::VectorXd q = sampler.uniform();
            if (scene.isValid(q))
                ++c.free, inside += index_.contains(q);
        }
        c.fraction = c.free ? static_cast<double>(inside) / static_cast<double>(c.free) : 0.0;
        return c;
    }
}  // namespace ompl_hnt
