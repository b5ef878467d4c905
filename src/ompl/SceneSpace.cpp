#include "ompl_hnt/ompl/SceneSpace.h"

#include <ompl/base/OptimizationObjective.h>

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
        if (scene->motionCheck().isDiscrete())  // what planners that read it see
            si->setStateValidityCheckingResolution(
                scene->motionCheck().resolution(space->getMaximumExtent()));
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

    Eigen::VectorXd stateToVector(const ob::StateSpace& space, const ob::State* state)
    {
        Eigen::VectorXd q(space.getDimension());
        for (unsigned i = 0; i < space.getDimension(); ++i)
            q[i] = *space.getValueAddressAtIndex(state, i);
        return q;
    }

    void vectorToState(const ob::StateSpace& space, const Eigen::Ref<const Eigen::VectorXd>& q,
                       ob::State* state)
    {
        for (unsigned i = 0; i < space.getDimension(); ++i)
            *space.getValueAddressAtIndex(state, i) = q[i];
    }

    namespace
    {
        /** Appends the bounds of \e space's coordinates; false when a (sub)space of it is not real-vector. */
        bool collectBounds(const ob::StateSpace& space, std::vector<double>& lo, std::vector<double>& hi,
                           std::string& offender)
        {
            if (const auto* real = dynamic_cast<const ob::RealVectorStateSpace*>(&space))
            {
                const ob::RealVectorBounds& b = real->getBounds();
                lo.insert(lo.end(), b.low.begin(), b.low.end());
                hi.insert(hi.end(), b.high.begin(), b.high.end());
                return true;
            }
            const auto* compound = dynamic_cast<const ob::CompoundStateSpace*>(&space);
            if (!compound)
            {
                offender = space.getName();
                return false;
            }
            for (unsigned i = 0; i < compound->getSubspaceCount(); ++i)
                if (!collectBounds(*compound->getSubspace(i), lo, hi, offender))
                    return false;
            return true;
        }
    }  // namespace

    Bounds realVectorBounds(const ob::StateSpace& space, const std::string& who)
    {
        std::vector<double> lo, hi;
        std::string offender;
        if (!collectBounds(space, lo, hi, offender))
            throw ArgumentError(
                who +
                ": needs a state space of real coordinates (a RealVectorStateSpace or a "
                "compound of them), got " +
                space.getName() +
                (offender == space.getName() ? "" : " (its subspace " + offender + " is not)"));
        const auto d = static_cast<Eigen::Index>(lo.size());
        try
        {
            return Bounds(Eigen::Map<Eigen::VectorXd>(lo.data(), d),
                          Eigen::Map<Eigen::VectorXd>(hi.data(), d));
        }
        catch (const ArgumentError& e)
        {
            throw ArgumentError(who + ": the state space's bounds: " + e.what());
        }
    }

    void checkSpaceBounds(const ob::StateSpace& space, const Bounds& expected, const std::string& who,
                          const std::string& what)
    {
        const Bounds bounds = realVectorBounds(space, who);
        if (bounds.dimension() != expected.dimension())
            throw ArgumentError(who + ": the state space is " + std::to_string(bounds.dimension()) +
                                "-D, the " + what + " is " + std::to_string(expected.dimension()) + "-D");
        const int axis = expected.firstDifferingAxis(bounds);
        if (axis >= 0)
        {
            const auto k = static_cast<Eigen::Index>(axis);
            throw ArgumentError(
                who + ": the state space's bounds on axis " + std::to_string(axis) + " are [" +
                std::to_string(bounds.lo()[k]) + ", " + std::to_string(bounds.hi()[k]) + "], the " + what +
                "'s [" + std::to_string(expected.lo()[k]) + ", " + std::to_string(expected.hi()[k]) + "]");
        }
    }

    void checkSpaceMatchesScene(const ob::SpaceInformation& si, const Scene& scene, const std::string& who)
    {
        checkSpaceBounds(*si.getStateSpace(), scene.bounds(), who, "scene");
    }

    void addPathToPlannerData(const ompl::geometric::PathGeometric& path, ob::PlannerData& data)
    {
        const std::size_t n = path.getStateCount();
        unsigned previous = 0;
        for (std::size_t i = 0; i < n; ++i)
        {
            const ob::PlannerDataVertex vertex(path.getState(i));
            const unsigned index = i == 0       ? data.addStartVertex(vertex)
                                   : i + 1 == n ? data.addGoalVertex(vertex)
                                                : data.addVertex(vertex);
            if (i > 0)
                data.addEdge(previous, index);
            previous = index;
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
        // A copy: a caller may simplify the problem's solution in place, the planner's own path stays.
        ob::PlannerSolution solution(std::make_shared<ompl::geometric::PathGeometric>(*path));
        solution.setPlannerName(planner.getName());
        if (!exact)
            solution.setApproximate(distance);
        // Ranked by the objective among the problem's solutions, as OMPL's optimizing planners rank theirs.
        if (const auto& objective = pdef->getOptimizationObjective())
        {
            const ob::Cost cost = path->cost(objective);
            solution.setOptimized(objective, cost, objective->isSatisfied(cost));
        }
        pdef->addSolutionPath(solution);
        return exact ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::APPROXIMATE_SOLUTION;
    }
}  // namespace ompl_hnt
