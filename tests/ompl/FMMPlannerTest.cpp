#include <gtest/gtest.h>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/ompl/ClearanceMotionValidator.h"
#include "ompl_hnt/ompl/FMMPlanner.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/scene/FreeStateSampler.h"

using namespace ompl_hnt;

namespace ob = ompl::base;
namespace og = ompl::geometric;
namespace
{
    struct Fixture
    {
        std::shared_ptr<const Scene> scene = loadScene("gen:rooms2d?rows=3&cols=3&seed=1");
        std::shared_ptr<const SpeedField> field = std::make_shared<SpeedField>(scene);
        ob::SpaceInformationPtr si = makeSpaceInformation(scene);
        std::shared_ptr<FMMPlanner> planner = std::make_shared<FMMPlanner>(si, field, 200);

        ob::ScopedState<> state(const Eigen::VectorXd& q) const
        {
            ob::ScopedState<> s(si);
            vectorToState(q, s.get());
            return s;
        }
    };

    // Every segment valid under exact sphere tracing, first and last states as asked.
    void expectValidPath(const og::PathGeometric& path, const Eigen::VectorXd& start,
                         const Eigen::VectorXd& goal)
    {
        ASSERT_GE(path.getStateCount(), 2u);
        const std::size_t d = static_cast<std::size_t>(start.size());
        EXPECT_EQ(stateToVector(path.getState(0), d), start);
        EXPECT_LT((stateToVector(path.getState(path.getStateCount() - 1), d) - goal).norm(), 1e-9);
        EXPECT_TRUE(path.check());
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            EXPECT_TRUE(path.getSpaceInformation()->checkMotion(path.getState(i), path.getState(i + 1)));
    }
}  // namespace

TEST(FMMPlanner, SolvesQueriesAcrossRoomsInSimpleSetup)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    Fixture f;
    og::SimpleSetup ss(f.si);
    ss.setPlanner(f.planner);
    FreeStateSampler sampler(f.scene, 11, f.field->dMin());
    const FastMarching truth(*f.field, 200);
    for (int k = 0; k < 8; ++k)
    {
        const Eigen::VectorXd a = sampler.sample(), b = sampler.sample();
        ss.clear();
        ss.setStartAndGoalStates(f.state(a), f.state(b));
        ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION)
            << a.transpose() << " -> " << b.transpose();
        expectValidPath(ss.getSolutionPath(), a, b);
        // The descended path is close to the geodesic: never shorter than straight, not much longer than T.
        const double length = ss.getSolutionPath().length();
        EXPECT_GE(length, (a - b).norm() - 1e-9);
        const double geodesicUpper = truth.solve(b)->time(a);  // time >= length, since S* <= 1
        EXPECT_LE(length, 1.05 * geodesicUpper + 1.0);
    }
}

TEST(FMMPlanner, ClearAndSolveAgainWithTheSameStart)
{
    Fixture f;
    auto pdef = std::make_shared<ob::ProblemDefinition>(f.si);
    pdef->setStartAndGoalStates(f.state(Eigen::Vector2d(2, 2)), f.state(Eigen::Vector2d(27, 27)));
    f.planner->setProblemDefinition(pdef);
    EXPECT_EQ(f.planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    f.planner->clear();
    pdef->clearSolutionPaths();
    EXPECT_EQ(f.planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(f.si);
    f.planner->getPlannerData(data);
    EXPECT_GE(data.numVertices(), 2u);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
}

TEST(FMMPlanner, InvalidStartOrGoalGetTheirStatus)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    Fixture f;
    og::SimpleSetup ss(f.si);
    ss.setPlanner(f.planner);
    ss.setStartAndGoalStates(f.state(Eigen::Vector2d(0.1, 0.1)),
                             f.state(Eigen::Vector2d(27, 27)));  // in a wall
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::INVALID_START);
    ss.clear();
    ss.setStartAndGoalStates(f.state(Eigen::Vector2d(2, 2)),
                             f.state(Eigen::Vector2d(10, 10)));  // wall crossing
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::INVALID_GOAL);
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
}

TEST(FMMPlanner, UnconnectedStartAndGoalAbort)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    test::TempDir dir;
    const auto scene = test::jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]],
        "obstacles": [{"type": "box", "center": [5,5], "size": [1,10]}]})");
    auto si = makeSpaceInformation(scene);
    og::SimpleSetup ss(si);
    ss.setPlanner(std::make_shared<FMMPlanner>(si, std::make_shared<SpeedField>(scene), 64));
    ob::ScopedState<> a(si), b(si);
    vectorToState(Eigen::Vector2d(2, 5), a.get());
    vectorToState(Eigen::Vector2d(8, 5), b.get());
    ss.setStartAndGoalStates(a, b);
    EXPECT_EQ(ss.solve(2.0), ob::PlannerStatus::ABORT);
    EXPECT_FALSE(ss.haveExactSolutionPath());
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
}

TEST(FMMPlanner, ThreeDimensionalBuilding)
{
    const auto scene = loadScene("gen:building3d?floors=2&rows=2&cols=2&seed=2");
    auto si = makeSpaceInformation(scene);
    auto field = std::make_shared<SpeedField>(scene);
    og::SimpleSetup ss(si);
    ss.setPlanner(std::make_shared<FMMPlanner>(si, field, 64));
    FreeStateSampler sampler(scene, 4, field->dMin());
    Eigen::VectorXd a = sampler.sample(), b = sampler.sample();
    while (a[2] > 2.5)  // start on the ground floor ...
        a = sampler.sample();
    while (b[2] < 3.5)  // ... goal upstairs
        b = sampler.sample();
    ob::ScopedState<> sa(si), sb(si);
    vectorToState(a, sa.get());
    vectorToState(b, sb.get());
    ss.setStartAndGoalStates(sa, sb);
    ASSERT_EQ(ss.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    expectValidPath(ss.getSolutionPath(), a, b);
}

TEST(FMMPlanner, ParametersAndMismatchedSpaces)
{
    Fixture f;
    EXPECT_TRUE(f.planner->params().hasParam("resolution"));
    EXPECT_TRUE(f.planner->params().setParam("resolution", "128"));
    EXPECT_EQ(f.planner->getResolution(), 128);
    EXPECT_EQ(f.planner->params().getParams().at("resolution")->getValue(), "128");
    EXPECT_THROW(f.planner->setResolution(4), ArgumentError);

    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(0, 30);
    auto si3 = std::make_shared<ob::SpaceInformation>(space);
    si3->setStateValidityChecker([](const ob::State*) { return true; });
    si3->setup();
    FMMPlanner wrong(si3, f.field);
    EXPECT_THROW(wrong.setup(), ArgumentError);
}
