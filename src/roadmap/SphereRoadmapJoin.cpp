#include <Eigen/Core>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <vector>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/util/UnionFind.h"

// How a SphereRoadmap's components are joined: searches for connections between them (RRT-Connect whose two
// trees start from the roadmap's own nodes, one component's on one side and every other node on the other),
// and paths a planner found added afterwards.
namespace ompl_hnt
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();

        /** One tree of the search: its states as columns, each with the state it was grown from (-1 for a
            root) and, for a root, its roadmap node. */
        class SearchTree
        {
          public:
            void addRoot(const Eigen::VectorXd& q, std::uint32_t node) { add(q, -1, node); }
            void add(const Eigen::VectorXd& q, std::int64_t parent, std::int64_t node = -1)
            {
                if (size_ == points_.cols())
                    points_.conservativeResize(q.size(), std::max<Eigen::Index>(64, 2 * points_.cols()));
                points_.col(size_++) = q;
                parent_.push_back(parent);
                node_.push_back(node);
            }
            Eigen::Index size() const { return size_; }
            Eigen::Index nearest(const Eigen::VectorXd& q) const
            {
                Eigen::Index best = 0;
                (points_.leftCols(size_).colwise() - q).colwise().squaredNorm().minCoeff(&best);
                return best;
            }
            Eigen::VectorXd point(Eigen::Index i) const { return points_.col(i); }
            std::int64_t parent(Eigen::Index i) const { return parent_[static_cast<std::size_t>(i)]; }
            std::int64_t node(Eigen::Index i) const { return node_[static_cast<std::size_t>(i)]; }

          private:
            Eigen::MatrixXd points_;
            Eigen::Index size_ = 0;
            std::vector<std::int64_t> parent_, node_;
        };

        enum class Growth
        {
            Trapped,
            Advanced,
            Reached
        };

        /** The states from tree state \e i back to its root, root last. */
        std::vector<Eigen::Index> branch(const SearchTree& tree, Eigen::Index i)
        {
            std::vector<Eigen::Index> states;
            for (std::int64_t s = i; s >= 0; s = tree.parent(static_cast<Eigen::Index>(s)))
                states.push_back(static_cast<Eigen::Index>(s));
            return states;
        }
    }  // namespace

    std::optional<SphereRoadmap::Connection> SphereRoadmap::connectionSearch(
        const std::vector<std::uint32_t>& from, const std::vector<std::uint32_t>& to, FreeStateSampler& draws,
        std::size_t extensions, const std::function<bool()>& stop) const
    {
        const Scene& scene = field_->scene();
        // A twentieth of the diagonal: on the arms' split roadmaps (UR5 and Panda cage, Panda box and
        // bookshelves) as sure as OMPL's default, a fifth, and in half the worst time.
        const double range = 0.05 * scene.bounds().extents().norm();
        SearchTree trees[2];
        for (std::uint32_t i : from)
            trees[0].addRoot(centers_.col(i), i);
        for (std::uint32_t i : to)
            trees[1].addRoot(centers_.col(i), i);
        const auto grow = [&](SearchTree& tree, const Eigen::VectorXd& target)
        {
            const Eigen::Index near = tree.nearest(target);
            const Eigen::VectorXd q = tree.point(near);
            const double distance = (target - q).norm();
            const bool reaches = distance <= range;
            const Eigen::VectorXd next =
                reaches ? target : Eigen::VectorXd(q + (target - q) * (range / distance));
            if (!scene.isValid(next) || !scene.isSegmentValid(q, next))
                return Growth::Trapped;
            tree.add(next, near);
            return reaches ? Growth::Reached : Growth::Advanced;
        };
        for (std::size_t k = 0; k < extensions && !stop(); ++k)
        {
            SearchTree& a = trees[k % 2];
            SearchTree& b = trees[1 - k % 2];
            if (grow(a, draws.uniform()) == Growth::Trapped)
                continue;
            const Eigen::VectorXd target = a.point(a.size() - 1);
            Growth growth = Growth::Advanced;
            while (growth == Growth::Advanced)
                growth = grow(b, target);
            if (growth != Growth::Reached)
                continue;
            // From a root of the first tree to a root of the second, the meeting state once.
            std::vector<Eigen::Index> first = branch(trees[0], trees[0].size() - 1);
            const std::vector<Eigen::Index> second = branch(trees[1], trees[1].size() - 1);
            Connection connection;
            connection.from = static_cast<std::uint32_t>(trees[0].node(first.back()));
            connection.to = static_cast<std::uint32_t>(trees[1].node(second.back()));
            std::reverse(first.begin(), first.end());
            for (std::size_t s = 1; s < first.size(); ++s)
                connection.states.push_back(trees[0].point(first[s]));
            for (std::size_t s = 1; s + 1 < second.size(); ++s)
                connection.states.push_back(trees[1].point(second[s]));
            return connection;
        }
        return std::nullopt;
    }

    void SphereRoadmap::joinComponents(const SphereRoadmapOptions& options, double seconds, BuildStats& stats)
    {
        const auto start = std::chrono::steady_clock::now();
        const auto stop = [&] {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >= seconds;
        };
        FreeStateSampler draws(field_->scenePtr(), options.seed ^ 0x6a6f696e73ULL);
        const auto extensions =
            static_cast<std::size_t>(options.joinSearchFactor * static_cast<double>(options.maxNodes));
        // The components largest first; each but the largest is searched from once, against all the others.
        std::vector<std::size_t> sizes(static_cast<std::size_t>(componentCount_), 0);
        for (int c : components_)
            ++sizes[static_cast<std::size_t>(c)];
        std::vector<std::size_t> order(sizes.size());
        std::iota(order.begin(), order.end(), 0u);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t x, std::size_t y) { return sizes[x] > sizes[y]; });
        UnionFind joined(sizes.size());
        for (std::size_t r = 1; r < order.size(); ++r)
        {
            const std::size_t c = order[r];
            if (joined.find(c) == joined.find(order[0]))
                continue;
            if (stop())
            {
                stats.joinBudgetReached = true;
                break;
            }
            std::vector<std::uint32_t> mine, others;
            for (std::uint32_t i = 0; i < size(); ++i)
                (joined.find(static_cast<std::size_t>(components_[i])) == joined.find(c) ? mine : others)
                    .push_back(i);
            ++stats.joinSearches;
            const std::optional<Connection> found = connectionSearch(mine, others, draws, extensions, stop);
            if (!found && stop())  // the time, not the search's extensions, ran out
            {
                stats.joinBudgetReached = true;
                break;
            }
            if (!found)
                continue;
            addConnection(*found, stats);
            joined.join(static_cast<std::size_t>(components_[found->from]),
                        static_cast<std::size_t>(components_[found->to]));
            ++stats.joins;
        }
        finish();
    }

    void SphereRoadmap::addConnection(const Connection& connection, BuildStats& stats)
    {
        // Each inner state a node in the component of the path's start; consecutive states joined by edges.
        const Scene& scene = field_->scene();
        std::uint32_t previous = connection.from;
        for (const Eigen::VectorXd& q : connection.states)
        {
            const auto node = static_cast<std::uint32_t>(size());
            addNode(q, scene.robot().freeRadius(scene.clearance(q)));
            components_.push_back(components_[connection.from]);
            edges_.push_back({previous, node, field_->segmentTime(centers_.col(previous), q)});
            previous = node;
            ++stats.joinNodes;
        }
        edges_.push_back({previous, connection.to,
                          field_->segmentTime(centers_.col(previous), centers_.col(connection.to))});
    }

    std::shared_ptr<const SphereRoadmap> SphereRoadmap::withPath(
        const std::vector<Eigen::VectorXd>& path) const
    {
        std::vector<std::optional<std::uint32_t>> entries;
        for (const Eigen::VectorXd& q : path)
        {
            if (static_cast<std::size_t>(q.size()) != dimension() || !field_->scene().isValid(q))
                throw ArgumentError("roadmap: a path to add has a state of another dimension or not free");
            entries.push_back(entry(q));
        }
        std::shared_ptr<SphereRoadmap> grown(new SphereRoadmap(*this));
        const Scene& scene = field_->scene();
        const auto first = static_cast<std::uint32_t>(size());
        for (std::size_t s = 0; s < path.size(); ++s)
        {
            const auto node = static_cast<std::uint32_t>(first + s);
            grown->addNode(path[s], std::max(0.0, scene.robot().freeRadius(scene.clearance(path[s]))));
            if (entries[s])  // entry() checked the segment
                grown->edges_.push_back(
                    {*entries[s], node, field_->segmentTime(centers_.col(*entries[s]), path[s])});
            // The planner's validator passed the segment; the roadmap keeps it only if its own check does.
            const double time = s ? field_->freeSegmentTime(path[s - 1], path[s]) : kInf;
            if (std::isfinite(time))
                grown->edges_.push_back({node - 1, node, time});
        }
        grown->finish();
        return grown;
    }
}  // namespace ompl_hnt
