#include "BenchQueries.h"

#include <ompl/base/ScopedState.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <optional>

#include "QueryDetour.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/scene/FreeSpaceComponents.h"
#include "ompl_hnt/scene/FreeStateSampler.h"

namespace ompl_hnt::cli
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        ModelLoadOptions roadmapOf(const BenchOptions& o)
        {
            ModelLoadOptions load;
            load.roadmapPath = o.sources.roadmap;
            return load;
        }

        /** Whether a path joins q's ends, by the free space's own pieces where they cost little (a point
            robot's scene: FreeSpaceComponents::cheapFor) and else by a sampling search: OMPL's RRT-Connect on
            the scene for up to 1 s. */
        class Connectivity
        {
          public:
            explicit Connectivity(const std::shared_ptr<const Scene>& scene)
            {
                if (FreeSpaceComponents::cheapFor(*scene))
                    pieces_.emplace(*scene);
                else
                    si_ = makeSpaceInformation(scene);
            }

            bool joins(const Query& q) const
            {
                if (pieces_)
                {
                    const int c = pieces_->componentOf(q.start);
                    return c >= 0 && c == pieces_->componentOf(q.goal);
                }
                og::SimpleSetup ss(si_);
                ss.setPlanner(std::make_shared<og::RRTConnect>(si_));
                ob::ScopedState<> start(si_), goal(si_);
                vectorToState(*si_->getStateSpace(), q.start, start.get());
                vectorToState(*si_->getStateSpace(), q.goal, goal.get());
                ss.setStartAndGoalStates(start, goal);
                return ss.solve(1.0) == ob::PlannerStatus::EXACT_SOLUTION;
            }

          private:
            std::optional<FreeSpaceComponents> pieces_;
            ob::SpaceInformationPtr si_;
        };

        /** \e count random queries whose ends a path joins (Connectivity) and whose detour is at least
            \e minDetour; pairs across pieces of the free space, which no planner can solve, are drawn again
            and counted in set.redrawnAcrossComponents, pairs too direct in set.tooDirect. The queries whose
            ends the roadmap does not join in one component are counted in set.roadmapSplit: every planner
            plans them too, HNTFields by its sampling fallback. */
        void addRandomQueries(const std::shared_ptr<const Scene>& scene, FreeStateSampler& sampler,
                              const SphereRoadmap& roadmap, std::size_t count, double minDetour,
                              QuerySet& set)
        {
            const Connectivity connectivity(scene);
            auto component = [&](const Eigen::VectorXd& q)
            {
                const auto node = roadmap.join(q);
                return node ? roadmap.components()[*node] : -1;
            };
            for (std::size_t added = 0; added < count;)
            {
                Query q{sampler.sample(), sampler.sample()};
                if (!connectivity.joins(q))
                {
                    if (++set.redrawnAcrossComponents > 100 * count)
                        throw ArgumentError("bench: in " + std::to_string(set.redrawnAcrossComponents) +
                                            " random start-goal pairs few had both ends in one piece of the "
                                            "free space; give --request files");
                }
                else if (minDetour > 1 && queryDetour(*scene, roadmap, q) < minDetour)
                {
                    if (++set.tooDirect > 1000 * count)
                        throw ArgumentError(
                            "bench: " + std::to_string(set.tooDirect) +
                            " random start-goal pairs, too few with a detour of --min-detour " +
                            std::to_string(minDetour) + "; lower it");
                }
                else
                {
                    const int c = component(q.start);
                    set.roadmapSplit += c < 0 || c != component(q.goal);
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
        them, made up) with random ones whose ends a path joins to --queries. */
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
            addRandomQueries(scene, sampler, *loadModel(scene, o.sources.model, roadmapOf(o)).roadmap,
                             wanted - set.queries.size(), o.minDetour, set);
        }
        if (set.queries.empty())
            throw ArgumentError("bench: none of the " + std::to_string(o.requests.size()) +
                                " --request files has a free start and goal in this scene");
        return set;
    }
}  // namespace ompl_hnt::cli
