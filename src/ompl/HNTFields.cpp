#include "ompl_hnt/ompl/HNTFields.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/SceneValidityChecker.h"

namespace ompl_hnt
{
    namespace ob = ompl::base;
    namespace og = ompl::geometric;

    HNTFields::HNTFields(const ob::SpaceInformationPtr& si) : ob::Planner(si, "HNTFields")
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
    }

    void HNTFields::declareParams()
    {
        specs_.approximateSolutions = true;
        specs_.multithreaded = false;
        specs_.optimizingPaths = false;
        declareParam<std::string>("inference", this, &HNTFields::setInference, &HNTFields::getInference);
        declareParam<unsigned>("samples", this, &HNTFields::setSamples, &HNTFields::getSamples, "2:1:4096");
        declareParam<unsigned>("horizon", this, &HNTFields::setHorizon, &HNTFields::getHorizon, "1:1:64");
        declareParam<double>("step", this, &HNTFields::setStep, &HNTFields::getStep, "0.:0.001:1000.");
        declareParam<double>("noise", this, &HNTFields::setNoise, &HNTFields::getNoise, "0.01:0.01:10.");
        declareParam<double>("temperature", this, &HNTFields::setTemperature, &HNTFields::getTemperature,
                             "0.001:0.01:100.");
        declareParam<unsigned>("patience", this, &HNTFields::setPatience, &HNTFields::getPatience,
                               "1:1:1000");
        declareParam<unsigned>("max_steps", this, &HNTFields::setMaxSteps, &HNTFields::getMaxSteps,
                               "1:1:100000");
        declareParam<bool>("shortcut", this, &HNTFields::setShortcut, &HNTFields::getShortcut, "0,1");
        declareParam<unsigned>("seed", this, &HNTFields::setSeed, &HNTFields::getSeed);
        declareParam<std::string>("model_path", this, &HNTFields::setModelPath, &HNTFields::getModelPath);
        declareParam<std::string>("roadmap_path", this, &HNTFields::setRoadmapPath,
                                  &HNTFields::getRoadmapPath);
    }

    std::string HNTFields::roadmapPathFor(const std::string& modelPath)
    {
        const std::string ext = ".hnt";
        const bool hnt = modelPath.size() >= ext.size() &&
                         modelPath.compare(modelPath.size() - ext.size(), ext.size(), ext) == 0;
        return hnt ? modelPath + "r" : modelPath + ".hntr";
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

    void HNTFields::loadFiles()
    {
        if (!field_ && !modelPath_.empty())
            field_ = TimeField::load(modelPath_);
        if (!field_)
            throw ArgumentError("HNTFields: no time field (set model_path or pass one to the constructor)");
        if (roadmap_ || options_.inference != Inference::Guided)
            return;
        std::string path = roadmapPath_;
        if (path.empty() && !modelPath_.empty())
            path = roadmapPathFor(modelPath_);
        if (path.empty())
            throw ArgumentError("HNTFields: guided inference needs a roadmap (set roadmap_path or pass one)");
        const auto* checker = dynamic_cast<const SceneValidityChecker*>(si_->getStateValidityChecker().get());
        if (!checker)
            throw ArgumentError(
                "HNTFields: loading roadmap_path needs a SceneValidityChecker (see makeSpaceInformation); "
                "otherwise pass the roadmap to the constructor");
        const TimeFieldModel& m = field_->model();
        auto speed = std::make_shared<const SpeedField>(
            std::shared_ptr<const Scene>(si_->getStateValidityChecker(), &checker->scene()), m.dMin, m.dMax);
        roadmap_ = SphereRoadmap::load(path, speed);
    }

    void HNTFields::checkModelMatchesSpace() const
    {
        const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(si_->getStateSpace().get());
        if (!space)
            throw ArgumentError("HNTFields: the state space must be a RealVectorStateSpace");
        const Bounds& b = field_->model().bounds;
        if (space->getDimension() != b.dimension())
            throw ArgumentError("HNTFields: the space is " + std::to_string(space->getDimension()) +
                                "-D but the model is " + std::to_string(b.dimension()) + "-D");
        const double tolerance = 1e-9 * b.maxExtent();
        const ob::RealVectorBounds& sb = space->getBounds();
        for (unsigned i = 0; i < space->getDimension(); ++i)
        {
            const auto k = static_cast<Eigen::Index>(i);
            if (std::abs(sb.low[i] - b.lo()[k]) > tolerance || std::abs(sb.high[i] - b.hi()[k]) > tolerance)
                throw ArgumentError("HNTFields: the space's bounds differ from the model's in coordinate " +
                                    std::to_string(i) + " (was the model trained on another scene?)");
        }
        if (roadmap_ && roadmap_->dimension() != b.dimension())
            throw ArgumentError("HNTFields: the roadmap's dimension differs from the model's");
    }

    void HNTFields::setup()
    {
        ob::Planner::setup();
        options_.check();
        loadFiles();
        checkModelMatchesSpace();
        if (!from_)
        {
            from_ = si_->allocState();
            to_ = si_->allocState();
        }
    }

    void HNTFields::clear()
    {
        ob::Planner::clear();
        lastPath_.reset();
        lastResult_ = {};
    }

    bool HNTFields::motionValid(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const
    {
        vectorToState(a, from_);
        vectorToState(b, to_);
        return si_->checkMotion(from_, to_);
    }

    std::vector<InferenceResult> HNTFields::planBatch(const std::vector<FieldInference::Query>& queries,
                                                      const ob::PlannerTerminationCondition& ptc) const
    {
        if (!setup_)
            throw ArgumentError("HNTFields: call setup() before planBatch()");
        // With a scene the free C-space ball (inside the bounds) certifies short motions at once.
        FieldInference::Clearance clearance;
        if (const auto* checker =
                dynamic_cast<const SceneValidityChecker*>(si_->getStateValidityChecker().get()))
            clearance = [scene = &checker->scene()](const Eigen::VectorXd& q)
            {
                const Bounds& b = scene->bounds();
                const double inside = std::min((q - b.lo()).minCoeff(), (b.hi() - q).minCoeff());
                return std::min(inside, scene->robot().freeRadius(scene->clearance(q)));
            };
        const FieldInference inference(
            field_, roadmap_,
            [this](const Eigen::VectorXd& a, const Eigen::VectorXd& b) { return motionValid(a, b); },
            options_, clearance);
        return inference.plan(queries, [&] { return ptc(); });
    }

    std::shared_ptr<og::PathGeometric> HNTFields::validPrefix(const std::vector<Eigen::VectorXd>& path,
                                                              bool* complete) const
    {
        auto out = std::make_shared<og::PathGeometric>(si_);
        *complete = true;
        for (std::size_t i = 0; i < path.size(); ++i)
        {
            vectorToState(path[i], to_);
            if (!si_->isValid(to_) || (i > 0 && !motionValid(path[i - 1], path[i])))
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
        checkValidity();
        pis_.restart();  // every solve plans afresh from all starts
        auto* goal = dynamic_cast<ob::GoalSampleableRegion*>(pdef_->getGoal().get());
        if (!goal)
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        if (auto* single = dynamic_cast<ob::GoalState*>(goal); single && !si_->isValid(single->getState()))
            return ob::PlannerStatus::INVALID_GOAL;
        const std::size_t d = si_->getStateDimension();
        std::vector<FieldInference::Query> queries;
        while (const ob::State* s = pis_.nextStart())
            queries.push_back({stateToVector(s, d), Eigen::VectorXd()});
        if (queries.empty())
            return ob::PlannerStatus::INVALID_START;
        const ob::State* goalState = pis_.nextGoal(ptc);
        if (!goalState)
            return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::INVALID_GOAL;
        for (auto& q : queries)
            q.goal = stateToVector(goalState, d);

        std::vector<InferenceResult> results = planBatch(queries, ptc);
        // The shortest path that reached the goal, else the one that ends nearest it.
        auto score = [&](const InferenceResult& r)
        {
            double length = 0;
            for (std::size_t i = 1; i < r.path.size(); ++i)
                length += (r.path[i] - r.path[i - 1]).norm();
            return r.reached ? length : 1e300 + (r.path.back() - queries.front().goal).norm();
        };
        lastResult_ = *std::min_element(results.begin(), results.end(),
                                        [&](const auto& a, const auto& b) { return score(a) < score(b); });
        bool complete = false;
        lastPath_ = validPrefix(lastResult_.path, &complete);
        if (!complete)
            OMPL_WARN("%s: the path failed re-validation; keeping its valid prefix", getName().c_str());
        if (lastPath_->getStateCount() < 2 && !(lastResult_.reached && complete))
            return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
        return addSolution(*this, lastPath_, lastResult_.reached && complete);
    }

    void HNTFields::getPlannerData(ob::PlannerData& data) const
    {
        ob::Planner::getPlannerData(data);
        data.properties["mpc steps INTEGER"] = std::to_string(lastResult_.steps);
        data.properties["fallbacks INTEGER"] = std::to_string(lastResult_.fallbacks);
        data.properties["rejected rollouts INTEGER"] = std::to_string(lastResult_.rejected);
        if (lastPath_)
            addPathToPlannerData(*lastPath_, data);
    }
}  // namespace ompl_hnt
