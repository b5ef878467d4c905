#include "ompl_hnt/ompl/SceneSpace.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/ClearanceMotionValidator.h"
#include "ompl_hnt/ompl/SceneValidityChecker.h"

namespace ompl_hnt
{
    namespace ob = ompl::base;

    ob::SpaceInformationPtr makeSpaceInformation(std::shared_ptr<const Scene> scene)
    {
        const std::size_t d = scene->dimension();
        auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(d));
        ob::RealVectorBounds bounds(static_cast<unsigned>(d));
        for (std::size_t i = 0; i < d; ++i)
        {
            bounds.setLow(static_cast<unsigned>(i), scene->bounds().lo()[static_cast<Eigen::Index>(i)]);
            bounds.setHigh(static_cast<unsigned>(i), scene->bounds().hi()[static_cast<Eigen::Index>(i)]);
        }
        space->setBounds(bounds);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(std::make_shared<SceneValidityChecker>(si, scene));
        si->setMotionValidator(
            std::make_shared<ClearanceMotionValidator>(si, scene, scene->segmentTolerance()));
        si->setup();
        return si;
    }

    Eigen::VectorXd stateToVector(const ob::State* state, std::size_t dimension)
    {
        const double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
        return Eigen::Map<const Eigen::VectorXd>(values, static_cast<Eigen::Index>(dimension));
    }

    void vectorToState(const Eigen::Ref<const Eigen::VectorXd>& q, ob::State* state)
    {
        double* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
        Eigen::Map<Eigen::VectorXd>(values, q.size()) = q;
    }

    void checkSpaceMatchesScene(const ob::SpaceInformation& si, const Scene& scene, const std::string& who)
    {
        const auto* space = dynamic_cast<const ob::RealVectorStateSpace*>(si.getStateSpace().get());
        if (!space)
            throw ArgumentError(who + ": needs a RealVectorStateSpace, got " + si.getStateSpace()->getName());
        if (space->getDimension() != scene.dimension())
            throw ArgumentError(who + ": state space has dimension " + std::to_string(space->getDimension()) +
                                ", the scene has " + std::to_string(scene.dimension()));
        const double tol = 1e-9 * scene.bounds().maxExtent();
        const auto& b = space->getBounds();
        for (std::size_t i = 0; i < scene.dimension(); ++i)
        {
            const auto k = static_cast<Eigen::Index>(i);
            if (std::abs(b.low[i] - scene.bounds().lo()[k]) > tol ||
                std::abs(b.high[i] - scene.bounds().hi()[k]) > tol)
                throw ArgumentError(who + ": state-space bounds on axis " + std::to_string(i) +
                                    " differ from the scene's");
        }
    }

    void addPathToPlannerData(const ompl::geometric::PathGeometric& path, ob::PlannerData& data)
    {
        const std::size_t n = path.getStateCount();
        for (std::size_t i = 0; i < n; ++i)
        {
            const ob::PlannerDataVertex vertex(path.getState(i));
            if (i == 0)
                data.addStartVertex(vertex);
            else if (i + 1 == n)
                data.addGoalVertex(vertex);
            else
                data.addVertex(vertex);
            if (i > 0)
                data.addEdge(static_cast<unsigned>(i - 1), static_cast<unsigned>(i));
        }
    }

    ob::PlannerStatus addSolution(const ob::Planner& planner,
                                  const std::shared_ptr<ompl::geometric::PathGeometric>& path,
                                  bool mayBeExact)
    {
        const ob::ProblemDefinitionPtr& pdef = planner.getProblemDefinition();
        double distance = 0;
        const bool satisfied =
            pdef->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1), &distance);
        const bool exact = mayBeExact && satisfied;
        ob::PlannerSolution solution(path);
        solution.setPlannerName(planner.getName());
        if (!exact)
            solution.setApproximate(distance);
        pdef->addSolutionPath(solution);
        return exact ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
    }
}  // namespace ompl_hnt
