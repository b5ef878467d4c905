// HNTFields' planner data: its last path, its MPC statistics and the roadmap it planned with, as OMPL's
// planners export their trees.
#include <cstdio>

#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"

namespace ompl_hnt
{
    namespace ob = ompl::base;

    void HNTFields::getPlannerData(ob::PlannerData& data) const
    {
        ob::Planner::getPlannerData(data);
        data.properties["mpc steps INTEGER"] = std::to_string(lastResult_.steps);
        data.properties["fallbacks INTEGER"] = std::to_string(lastResult_.fallbacks);
        data.properties["rescues INTEGER"] = std::to_string(lastResult_.rescues);
        data.properties["sampled INTEGER"] = std::to_string(sampled_ ? 1 : 0);
        data.properties["apart INTEGER"] = std::to_string(apart_ ? 1 : 0);
        data.properties["rejected rollouts INTEGER"] = std::to_string(lastResult_.rejected);
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.9g", lastSolveSeconds_);
        data.properties["own time REAL"] = seconds;
        if (lastPath_)
            addPathToPlannerData(*lastPath_, data);
        addRoadmapToPlannerData(data);
    }

    void HNTFields::addRoadmapToPlannerData(ob::PlannerData& data) const
    {
        if (!roadmap_)
            return;
        if (statesOfRoadmap_.lock() != roadmap_)  // the node states live until the roadmap changes
        {
            freeRoadmapStates();
            for (std::size_t i = 0; i < roadmap_->size(); ++i)
            {
                roadmapStates_.push_back(si_->allocState());
                vectorToState(*si_->getStateSpace(), roadmap_->centers().col(static_cast<Eigen::Index>(i)),
                              roadmapStates_.back());
            }
            statesOfRoadmap_ = roadmap_;
        }
        std::vector<unsigned> index(roadmapStates_.size());
        for (std::size_t i = 0; i < index.size(); ++i)
            index[i] = data.addVertex(ob::PlannerDataVertex(roadmapStates_[i], kRoadmapVertexTag));
        for (const SphereRoadmap::Edge& e : roadmap_->edges())
            data.addEdge(index[e.a], index[e.b], ob::PlannerDataEdge(), ob::Cost(e.time));
    }

    void HNTFields::freeRoadmapStates() const
    {
        for (ob::State* s : roadmapStates_)
            si_->freeState(s);
        roadmapStates_.clear();
        statesOfRoadmap_.reset();
    }
}  // namespace ompl_hnt
