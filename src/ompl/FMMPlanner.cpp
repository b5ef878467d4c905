#include "ompl_hnt/ompl/FMMPlanner.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/SceneSpace.h"

namespace ompl_hnt
{
    namespace ob = ompl::base;

    FMMPlanner::FMMPlanner(const ob::SpaceInformationPtr& si, std::shared_ptr<const SpeedField> field,
                           int resolution)
        : ob::Planner(si, "FMM"), field_(std::move(field)), resolution_(resolution)
    {
        if (!field_)
            throw ArgumentError("FMM planner: no speed field");
        specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;  // it marches from a state the goal samples
        specs_.approximateSolutions = true;
        specs_.optimizingPaths = false;
        declareParam<int>("resolution", this, &FMMPlanner::setResolution, &FMMPlanner::getResolution,
                          "16:1:2048");
        setResolution(resolution);
    }

    FMMPlanner::~FMMPlanner() = default;

    void FMMPlanner::setResolution(int resolution)
    {
        if (resolution < 16 || resolution > 2048)
            throw ArgumentError("FMM planner: resolution must be in [16, 2048], got " +
                                std::to_string(resolution));
        if (resolution != resolution_)
            marching_.reset();
        resolution_ = resolution;
        times_.reset();
    }

    void FMMPlanner::setup()
    {
        ob::Planner::setup();
        checkSpaceMatchesScene(*si_, field_->scene(), "FMM planner");
        if (!marching_)
            marching_.emplace(*field_, resolution_);
    }

    void FMMPlanner::clear()
    {
        ob::Planner::clear();
        lastPath_.reset();
    }

    bool FMMPlanner::motionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
    {
        ob::ScopedState<> sa(si_), sb(si_);
        vectorToState(*si_->getStateSpace(), a, sa.get());
        vectorToState(*si_->getStateSpace(), b, sb.get());
        return si_->checkMotion(sa.get(), sb.get());
    }

    std::vector<Eigen::VectorXd> FMMPlanner::descend(const Eigen::VectorXd& start,
                                                     const Eigen::VectorXd& goal,
                                                     const ob::PlannerTerminationCondition& ptc) const
    {
        const TimeGrid& field = *times_;
        const RegularGrid& grid = field.grid();
        const double h = grid.spacing().minCoeff();
        std::vector<Eigen::VectorXd> path{start};
        Eigen::VectorXd x = start;
        double t = field.time(x);
        // T falls at every step, so this only bounds pathological fields.
        const std::size_t maxSteps = 4 * grid.size();
        for (std::size_t step = 0; step < maxSteps && !ptc; ++step)
        {
            if ((x - goal).norm() <= 2.0 * grid.spacing().maxCoeff() && motionValid(x, goal))
            {
                path.push_back(goal);
                return path;
            }
            // A half-cell step down the interpolated gradient ...
            const Eigen::VectorXd g = field.gradient(x);
            std::optional<Eigen::VectorXd> next;
            if (g.norm() > 0)
            {
                Eigen::VectorXd candidate = x - 0.5 * h * g.normalized();
                if (field.time(candidate) < t && motionValid(x, candidate))
                    next = candidate;
            }
            // ... or, where interpolation flattens out next to walls, the best neighbouring node.
            if (!next)
            {
                grid.forEachNeighbour(grid.nearestNode(x),
                                      [&](std::size_t j)
                                      {
                                          const double tj = field.times()[j];
                                          if (tj < t && motionValid(x, grid.position(j)))
                                          {
                                              t = tj;
                                              next = grid.position(j);
                                          }
                                      });
            }
            if (!next)
                break;
            x = *next;
            t = std::min(t, field.time(x));
            path.push_back(x);
        }
        return path;
    }

    ob::PlannerStatus FMMPlanner::solve(const ob::PlannerTerminationCondition& ptc)
    {
        checkValidity();
        pis_.restart();
        auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
        if (!goal)
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        if (auto* single = dynamic_cast<ob::GoalState*>(goal); single && !si_->isValid(single->getState()))
            return ob::PlannerStatus::INVALID_GOAL;
        const ob::State* goalState = pis_.nextGoal(ptc);
        if (!goalState)
            return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::INVALID_GOAL;
        std::vector<Eigen::VectorXd> starts;
        while (const ob::State* s = pis_.nextStart())
            starts.push_back(stateToVector(*si_->getStateSpace(), s));
        if (starts.empty())
            return ob::PlannerStatus::INVALID_START;

        const Eigen::VectorXd target = stateToVector(*si_->getStateSpace(), goalState);
        if (!times_ || !times_->source().isApprox(target, 0.0))
        {
            auto solved = marching_->solve(target, [&] { return ptc(); });
            if (!solved)
                return ob::PlannerStatus::TIMEOUT;
            times_ = std::move(solved);
        }

        // The start the field says is nearest in time goes first.
        std::sort(starts.begin(), starts.end(),
                  [&](const auto& a, const auto& b) { return times_->time(a) < times_->time(b); });
        if (!std::isfinite(times_->time(starts.front())))
        {
            OMPL_WARN("%s: no start is connected to the goal on the grid", getName().c_str());
            return ob::PlannerStatus::ABORT;
        }
        auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
        for (const auto& q : descend(starts.front(), target, ptc))
        {
            ob::ScopedState<> s(si_);
            vectorToState(*si_->getStateSpace(), q, s.get());
            path->append(s.get());
        }
        lastPath_ = path;
        if (path->getStateCount() < 2 && !goal->isSatisfied(path->getState(0)))
            return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
        return addSolution(*this, path);
    }

    void FMMPlanner::getPlannerData(ob::PlannerData& data) const
    {
        ob::Planner::getPlannerData(data);
        if (lastPath_)
            addPathToPlannerData(*lastPath_, data);
    }
}  // namespace ompl_hnt
