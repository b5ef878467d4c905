#include "BenchQueries.h"

#include "QueryDetour.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/scene/FreeStateSampler.h"

namespace ompl_hnt::cli
{
    namespace
    {
        ModelLoadOptions roadmapOf(const BenchOptions& o)
        {
            ModelLoadOptions load;
            load.roadmapPath = o.sources.roadmap;
            return load;
        }

        /** \e count random queries whose ends lie in one component of free space (as the model's roadmap
            sees it: both join nodes of one component) and whose detour is at least \e minDetour; pairs across
            components, which no planner can solve, are drawn again and counted in
           set.redrawnAcrossComponents, pairs too direct in set.tooDirect. */
        void addRandomQueries(const Scene& scene, FreeStateSampler& sampler, const SphereRoadmap& roadmap,
                              std::size_t count, double minDetour, QuerySet& set)
        {
            auto component = [&](const Eigen::VectorXd& q)
            {
                const auto node = roadmap.join(q);
                return node ? roadmap.components()[*node] : -1;
            };
            for (std::size_t added = 0; added < count;)
            {
                Query q{sampler.sample(), sampler.sample()};
                const int c = component(q.start);
                if (c < 0 || c != component(q.goal))
                {
                    if (++set.redrawnAcrossComponents > 100 * count)
                        throw ArgumentError("bench: in " + std::to_string(set.redrawnAcrossComponents) +
                                            " random start-goal pairs the roadmap joined few ends in one "
                                            "component; is the model's roadmap for this scene?");
                }
                else if (minDetour > 1 && queryDetour(scene, roadmap, q) < minDetour)
                {
                    if (++set.tooDirect > 1000 * count)
                        throw ArgumentError(
                            "bench: " + std::to_string(set.tooDirect) +
                            " random start-goal pairs, too few with a detour of --min-detour " +
                            std::to_string(minDetour) + "; lower it");
                }
                else
                {
                    set.queries.push_back(std::move(q));
                    ++added;
                }
            }
        }

        /** The request files' queries; an invalid one is an error naming it, or, with
            --skip-invalid-requests, left out and counted. */
        void addRequests(const BenchOptions& o, const Scene& scene, QuerySet& set)
        {
            for (const auto& path : o.requests)
            {
                Query q = loadRequest(scene, path);
                try
                {
                    scene.checkFreeState(q.start, path + ": start");
                    scene.checkFreeState(q.goal, path + ": goal");
                }
                catch (const ArgumentError&)
                {
                    if (!o.skipInvalidRequests)
                        throw;
                    ++set.invalidRequests;
                    continue;
                }
                set.queries.push_back(std::move(q));
            }
            set.requests = set.validRequests = set.queries.size();
        }
    }  // namespace

    /** The queries: the --request files (with --queries the first of them), topped up (or, without
        them, made up) with random ones inside one roadmap component to --queries. */
    QuerySet benchQueries(const BenchOptions& o, const std::shared_ptr<const Scene>& scene)
    {
        QuerySet set;
        addRequests(o, *scene, set);
        const std::size_t wanted =
            o.requests.empty() || o.topUp ? static_cast<std::size_t>(o.queries) : set.queries.size();
        if (set.queries.size() > wanted)
        {
            set.queries.resize(wanted);
            set.requests = wanted;
        }
        if (set.queries.size() < wanted)
        {
            FreeStateSampler sampler(scene, o.seed, SpeedField(scene).dMin());
            addRandomQueries(*scene, sampler, *loadModel(scene, o.sources.model, roadmapOf(o)).roadmap,
                             wanted - set.queries.size(), o.minDetour, set);
        }
        if (set.queries.empty())
            throw ArgumentError("bench: none of the " + std::to_string(o.requests.size()) +
                                " --request files has a free start and goal in this scene");
        return set;
    }
}  // namespace ompl_hnt::cli
