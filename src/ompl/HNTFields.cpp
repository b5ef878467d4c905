#include "ompl_hnt/ompl/HNTFields.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include "AnytimeImprovement.h"
#include "MotionMemo.h"
#include "SamplingFallback.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/SceneValidityChecker.h"
#include "ompl_hnt/scene/SceneLoader.h"

namespace ompl_hnt
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    namespace
    {
        /** Whether the objective's costs add up along a path and the lower is the better (length, travel
           time, any state cost integral, mechanical work): what shortcuts, the relaxation and the choice of
           path compare. Maximin (clearance) and minimax objectives combine otherwise. */
        bool costsAddUp(const ob::OptimizationObjective& objective)
        {
            const ob::Cost one(1.0), two(2.0);
            return objective.isCostBetterThan(one, two) &&
                   std::abs(objective.combineCosts(one, two).value() - 3.0) < 1e-12;
        }
    }  // namespace

    HNTFields::HNTFields(const ob::SpaceInformationPtr& si)
        : ob::Planner(si, "HNTFields"), motions_(std::make_unique<MotionMemo>())
    {
        declareParams();
    }

    HNTFields::HNTFields(const ob::SpaceInformationPtr& si, std::shared_ptr<const TimeField> field,
                         std::shared_ptr<const SphereRoadmap> roadmap)
        : HNTFields(si)
    {
        if (!field)
            throw ArgumentError("HNTFields: no time field");
        field_ = std::move(field);
        roadmap_ = std::move(roadmap);
    }

    HNTFields::~HNTFields()
    {
        if (from_)
            si_->freeState(from_);
        if (to_)
            si_->freeState(to_);
        freeRoadmapStates();
    }

    void HNTFields::declareParams()
    {
        specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
        specs_.approximateSolutions = true;
        specs_.multithreaded = false;
        specs_.optimizingPaths = false;
        declareParam<std::string>("inference", this, &HNTFields::setInference, &HNTFields::getInference);
        auto range = [](const char* name) { return inferenceParameter(name).range(); };
        declareParam<unsigned>("samples", this, &HNTFields::setSamples, &HNTFields::getSamples,
                               range("samples"));
        declareParam<unsigned>("horizon", this, &HNTFields::setHorizon, &HNTFields::getHorizon,
                               range("horizon"));
        declareParam<double>("step", this, &HNTFields::setStep, &HNTFields::getStep, range("step"));
        declareParam<double>("noise", this, &HNTFields::setNoise, &HNTFields::getNoise, range("noise"));
        declareParam<double>("temperature", this, &HNTFields::setTemperature, &HNTFields::getTemperature,
                             range("temperature"));
        declareParam<unsigned>("patience", this, &HNTFields::setPatience, &HNTFields::getPatience,
                               range("patience"));
        declareParam<unsigned>("rescue_patience", this, &HNTFields::setRescuePatience,
                               &HNTFields::getRescuePatience, range("rescue_patience"));
        declareParam<unsigned>("max_steps", this, &HNTFields::setMaxSteps, &HNTFields::getMaxSteps,
                               range("max_steps"));
        declareParam<bool>("shortcut", this, &HNTFields::setShortcut, &HNTFields::getShortcut,
                           range("shortcut"));
        declareParam<unsigned>("relax_sweeps", this, &HNTFields::setRelaxSweeps, &HNTFields::getRelaxSweeps,
                               range("relax_sweeps"));
        declareParam<unsigned>("seed", this, &HNTFields::setSeed, &HNTFields::getSeed);
        declareParam<std::string>("model_path", this, &HNTFields::setModelPath, &HNTFields::getModelPath);
        declareParam<std::string>("roadmap_path", this, &HNTFields::setRoadmapPath,
                                  &HNTFields::getRoadmapPath);
        declareParam<bool>("allow_other_scene", this, &HNTFields::setAllowOtherScene,
                           &HNTFields::getAllowOtherScene, "0,1");
        declareParam<bool>("anytime", this, &HNTFields::setAnytime, &HNTFields::getAnytime, "0,1");
        declareParam<bool>("fallback", this, &HNTFields::setFallback, &HNTFields::getFallback, "0,1");
        declareParam<bool>("remember_fallbacks", this, &HNTFields::setRememberFallbacks,
                           &HNTFields::getRememberFallbacks, "0,1");
    }

    void HNTFields::setInference(const std::string& name)
    {
        options_.inference = parseInference(name);
        setup_ = false;
    }

    void HNTFields::setModelPath(const std::string& path)
    {
        modelPath_ = path;
        field_.reset();
        setup_ = false;
    }

    void HNTFields::setRoadmapPath(const std::string& path)
    {
        roadmapPath_ = path;
        roadmap_.reset();
        setup_ = false;
    }

    void HNTFields::setAllowOtherScene(bool allow)
    {
        allowOtherScene_ = allow;
        setup_ = false;
    }

    void HNTFields::clear()
    {
        ob::Planner::clear();
        lastPath_.reset();
        lastResult_ = {};
    }

    bool HNTFields::motionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
    {
        if (const std::optional<bool> known = motions_->find(a, b))
            return *known;
        const ob::StateSpace& space = *si_->getStateSpace();
        vectorToState(space, a, from_);
        vectorToState(space, b, to_);
        // The user's checker never sees a state outside the bounds (a grid checker would read past its
        // grid): a rollout or a gradient step that leaves them is refused here. Motions between states inside
        // the box of the bounds stay inside it.
        const bool valid =
            space.satisfiesBounds(from_) && space.satisfiesBounds(to_) && si_->checkMotion(from_, to_);
        motions_->add(a, b, valid);
        return valid;
    }

    std::vector<InferenceResult> HNTFields::planBatch(const std::vector<Query>& queries,
                                                      const ob::PlannerTerminationCondition& ptc) const
    {
        return planQueries(queries, ptc, true);
    }

    std::vector<InferenceResult> HNTFields::planQueries(const std::vector<Query>& queries,
                                                        const ob::PlannerTerminationCondition& ptc,
                                                        bool mpcWithoutRoute) const
    {
        if (!setup_)
            throw ArgumentError(getName() + ": call setup() before planBatch()");
        if (!setupError_.empty())
            throw ArgumentError(getName() + ": setup() failed: " + setupError_);
        motions_->clear(field_->dimension());  // the validator may have changed since the last call
        std::vector<InferenceResult> results = infer(
            queries, ptc,
            [this](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return motionValid(a, b); },
            mpcWithoutRoute);
        certify(queries, ptc, mpcWithoutRoute, results);
        return results;
    }

    std::vector<InferenceResult> HNTFields::infer(const std::vector<Query>& queries,
                                                  const ob::PlannerTerminationCondition& ptc,
                                                  FieldInference::MotionCheck check,
                                                  bool mpcWithoutRoute) const
    {
        // With a scene the free C-space ball (inside the bounds) certifies short motions at once.
        FieldInference::Clearance clearance;
        if (const Scene* s = scene())
            clearance = [s](const Eigen::VectorXd& q) { return s->freeBall(q); };
        InferenceOptions options = options_;
        options.mpcWithoutRoute = mpcWithoutRoute;
        const FieldInference inference(field_, roadmap_, std::move(check), options, clearance, motionCost());
        return inference.plan(queries, [&] { return ptc(); });
    }

    void HNTFields::certify(const std::vector<Query>& queries, const ob::PlannerTerminationCondition& ptc,
                            bool mpcWithoutRoute, std::vector<InferenceResult>& results) const
    {
        const Scene* s = scene();
        if (!s || !s->motionCheck().isDiscrete())
            return;
        const auto exact = s->withMotionCheck(MotionCheck::exact());
        const auto certified = [&](const std::vector<Eigen::VectorXd>& path)
        {
            for (std::size_t i = 0; i + 1 < path.size(); ++i)
                if (!exact->isSegmentValid(path[i], path[i + 1]))
                    return false;
            return true;
        };
        std::vector<Query> again;
        std::vector<std::size_t> which;
        for (std::size_t i = 0; i < results.size(); ++i)
            if (results[i].reached && !certified(results[i].path))
            {
                again.push_back(queries[i]);
                which.push_back(i);
            }
        if (again.empty())
            return;
        const std::vector<InferenceResult> replanned = infer(
            again, ptc,
            [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b)
            { return motionValid(a, b) && exact->isSegmentValid(a, b); },
            mpcWithoutRoute);
        for (std::size_t k = 0; k < again.size(); ++k)
            if (replanned[k].reached)  // else the discrete check's path stands
            {
                results[which[k]] = replanned[k];
                results[which[k]].note =
                    "planned again under the exact check: the discrete check's path grazed an obstacle";
            }
    }

    FieldInference::MotionCost HNTFields::motionCost() const
    {
        // Path length is what the planner shortens anyway (MoveIt sets it on every request); an objective
        // whose costs do not add up is not one a shortcut or a move can be judged by, so length stands in.
        if (!pdef_ || !pdef_->hasOptimizationObjective() ||
            dynamic_cast<const ob::PathLengthOptimizationObjective*>(
                pdef_->getOptimizationObjective().get()) ||
            !costsAddUp(*pdef_->getOptimizationObjective()))
            return nullptr;
        return [this, objective = pdef_->getOptimizationObjective()](const Eigen::VectorXd& a,
                                                                     const Eigen::VectorXd& b)
        {
            const ob::StateSpace& space = *si_->getStateSpace();
            vectorToState(space, a, from_);
            vectorToState(space, b, to_);
            return objective->motionCost(from_, to_).value();
        };
    }

    double HNTFields::pathCost(const std::vector<Eigen::VectorXd>& path) const
    {
        const FieldInference::MotionCost cost = motionCost();
        double total = 0;
        for (std::size_t k = 1; k < path.size(); ++k)
            total += cost ? cost(path[k - 1], path[k]) : (path[k] - path[k - 1]).norm();
        return total;
    }

    std::shared_ptr<og::PathGeometric> HNTFields::validPrefix(const std::vector<Eigen::VectorXd>& path,
                                                              bool* complete) const
    {
        auto out = std::make_shared<og::PathGeometric>(si_);
        *complete = true;
        for (std::size_t i = 0; i < path.size(); ++i)
        {
            if (i > 0 && path[i] == path[i - 1])
                continue;  // a front that stood still leaves no repeated states
            vectorToState(*si_->getStateSpace(), path[i], to_);
            if (!si_->satisfiesBounds(to_) || !si_->isValid(to_) ||
                (i > 0 && !motionValid(path[i - 1], path[i])))
            {
                *complete = false;
                break;
            }
            out->append(to_);
        }
        return out;
    }

    ob::PlannerStatus HNTFields::solve(const ob::PlannerTerminationCondition& ptc)
    {
        const auto start = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = plan(ptc);
        lastSolveSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return status;
    }

    ob::PlannerStatus HNTFields::plan(const ob::PlannerTerminationCondition& ptc)
    {
        sampled_ = apart_ = false;
        checkValidity();
        if (!setupError_.empty())
        {
            OMPL_ERROR("%s: cannot plan, setup failed: %s", getName().c_str(), setupError_.c_str());
            return ob::PlannerStatus::ABORT;
        }
        if (!dynamic_cast<const ob::GoalSampleableRegion*>(pdef_->getGoal().get()))
        {
            OMPL_ERROR(
                "%s: the goal must be a GoalSampleableRegion (GoalState, GoalStates, ...): HNTFields "
                "plans toward goal states",
                getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        pis_.restart();  // every solve plans afresh from all starts toward all goals
        ob::PlannerStatus status = ob::PlannerStatus::UNKNOWN;
        const std::vector<Query> queries = queriesOfProblem(ptc, &status);
        if (queries.empty())
            return status;
        apart_ = provenApart(queries);
        if (apart_)
        {
            // OMPL 1.5 has no INFEASIBLE status: searching would only run out of time.
            OMPL_INFORM("%s: no path exists: the start and the goal lie in separate pieces of the free space",
                        getName().c_str());
            return ob::PlannerStatus::ABORT;
        }

        const bool guidedOrField =
            options_.inference == Inference::Guided || options_.inference == Inference::Field;
        bool exact = walk(queries, ptc);
        if (!exact && fallback_ && guidedOrField && !ptc)
        {
            if (auto path = sampleFallbackPath(si_, *pdef_, ptc))
            {
                lastPath_ = path;
                exact = sampled_ = true;
                if (rememberFallbacks_)
                    remember(*path);
            }
        }
        // An approximate solution only where it ends nearer the goal than its start is.
        if (!exact && (lastPath_->getStateCount() < 2 || !endsNearerTheGoal(*lastPath_)))
            return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
        const ob::PlannerStatus solved = addSolution(*this, lastPath_, exact);
        // Anytime: shortcuts shorten what adds up along a path; maximin and minimax objectives are left
        // alone.
        const auto& objective = pdef_->getOptimizationObjective();
        if (solved == ob::PlannerStatus::EXACT_SOLUTION && anytime_ && objective && costsAddUp(*objective))
            lastPath_ = improveSolution(*this, lastPath_, ptc);
        return solved;
    }

    bool HNTFields::walk(const std::vector<Query>& queries, const ob::PlannerTerminationCondition& ptc)
    {
        // With the sampling fallback after it, a query without a roadmap route leaves the search to it.
        const std::vector<InferenceResult> results = planQueries(queries, ptc, !fallback_);
        // The cheapest path (in the objective, else length) that reached its goal, else the one that ends
        // nearest its goal.
        std::vector<double> score(results.size());
        for (std::size_t i = 0; i < results.size(); ++i)
            score[i] = results[i].reached ? pathCost(results[i].path)
                                          : 1e300 + (results[i].path.back() - queries[i].goal).norm();
        const auto best =
            static_cast<std::size_t>(std::min_element(score.begin(), score.end()) - score.begin());
        lastResult_ = results[best];
        bool complete = false;
        lastPath_ = validPrefix(lastResult_.path, &complete);
        if (!complete)
            OMPL_WARN("%s: the path failed re-validation; keeping its valid prefix", getName().c_str());
        return lastResult_.reached && complete;
    }

    void HNTFields::remember(const og::PathGeometric& path)
    {
        if (!roadmap_)
            return;
        const ob::StateSpace& space = *si_->getStateSpace();
        const Scene& scene = roadmap_->field().scene();
        std::vector<Eigen::VectorXd> states;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
        {
            states.push_back(stateToVector(space, path.getState(static_cast<unsigned>(i))));
            // The user's checker passed it; the roadmap's scene may see it otherwise (a scene made from a
            // SpaceInformation estimates clearance): then the roadmap stays as it is.
            if (!scene.isValid(states.back()))
                return;
        }
        roadmap_ = roadmap_->withPath(states);
    }

    bool HNTFields::endsNearerTheGoal(const og::PathGeometric& path) const
    {
        double start = 0, end = 0;
        const ob::Goal& goal = *pdef_->getGoal();
        goal.isSatisfied(path.getState(0), &start);
        goal.isSatisfied(path.getState(path.getStateCount() - 1), &end);
        return end < start;
    }

    ob::PlannerAllocator hntFieldsAllocator(const std::string& modelPath, const std::string& roadmapPath)
    {
        return [modelPath, roadmapPath](const ob::SpaceInformationPtr& si)
        {
            auto planner = std::make_shared<HNTFields>(si);
            planner->setModelPath(modelPath);
            if (!roadmapPath.empty())
                planner->setRoadmapPath(roadmapPath);
            return ob::PlannerPtr(planner);
        };
    }
}  // namespace ompl_hnt
