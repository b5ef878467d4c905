#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>

#include "ompl/TrainedBuilding.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/TravelTimeObjective.h"
#include "ompl_hnt/scene/FreeStateSampler.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(TravelTimeObjective, CostIsTimeUnderTheSpeedAndHeuristicsBoundItFromBelow)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    TravelTimeObjective euclidean(si, t.speed);
    EXPECT_FALSE(euclidean.fieldHeuristic());
    EXPECT_THROW(euclidean.setFieldHeuristic(true), ArgumentError);
    const auto a = state(si, 1.5, 1.5), b = state(si, 1.5, 6.0);
    // A motion next to a wall, where S* < 1, takes longer than its length; the Euclidean heuristic is the
    // length, a lower bound of any motion's time since S* <= 1.
    FreeStateSampler sampler(t.scene, 1, t.speed->dMin());
    Eigen::VectorXd slow = sampler.sample();
    while (t.speed->speed(slow) > 0.5)
        slow = sampler.sample();
    const auto s = state(si, slow[0], slow[1]), s2 = state(si, slow[0] + 1e-3, slow[1]);
    EXPECT_NEAR(euclidean.stateCost(s.get()).value(), 1.0 / t.speed->speed(slow), 1e-12);
    EXPECT_GT(euclidean.motionCost(s.get(), s2.get()).value(), 2e-3 * 0.99);
    EXPECT_GE(euclidean.motionCost(a.get(), b.get()).value(), 4.5 * (1 - 1e-9));
    EXPECT_NEAR(euclidean.motionCostHeuristic(a.get(), b.get()).value(), 4.5, 1e-9);

    TravelTimeObjective learned(si, t.speed, t.field, 0.5);
    EXPECT_TRUE(learned.fieldHeuristic());
    const double T = t.field->time(Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(1.5, 6.0));
    EXPECT_NEAR(learned.motionCostHeuristic(a.get(), b.get()).value(), 4.5, 1e-9);  // edges: the distance
    ob::GoalState goal(si);
    goal.setState(b);
    const double toGo = learned.costToGo(a.get(), &goal).value();
    EXPECT_NEAR(toGo, std::min(std::max(4.5, 0.5 * T), learned.motionCost(a.get(), b.get()).value()),
                1e-3 * T);
    EXPECT_EQ(learned.costToGo(a.get(), &goal).value(), toGo);  // from the cache
    // The network's smoothing leaves T(a, a) > 0; the bound must still vanish (BIT* takes the goal's
    // cost-to-go from it and crashed on OMPL 1.5.2 without this).
    EXPECT_GT(t.field->time(Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(1.5, 1.5)), 0.0);
    ob::GoalState atA(si);
    atA.setState(a);
    EXPECT_EQ(learned.costToGo(a.get(), &atA).value(), 0.0);
    learned.setFieldHeuristic(false);
    EXPECT_NEAR(learned.costToGo(a.get(), &goal).value(), 4.5, 1e-9);

    EXPECT_THROW(TravelTimeObjective(si, nullptr), ArgumentError);
    auto slower = std::make_shared<SpeedField>(t.scene, t.speed->dMin(), 2 * t.speed->dMax());
    EXPECT_THROW(TravelTimeObjective(si, slower, t.field), ArgumentError);
    EXPECT_THROW(TravelTimeObjective(si, t.speed, t.field, 0.0), ArgumentError);
    EXPECT_THROW(TravelTimeObjective(si, t.speed, t.field, std::nan("")), ArgumentError);
    auto si3 = makeSpaceInformation(loadScene("gen:building3d?floors=2&rows=2&cols=2&seed=1"));
    EXPECT_THROW(TravelTimeObjective(si3, t.speed), ArgumentError);
}
TEST(TravelTimeObjective, FieldCostToGoNeverExceedsTheStraightMotionsCost)
{
    // A field scaled far past its true times overestimates everywhere; the cost-to-go must still stay at or
    // below the straight motion's cost, which bounds the optimal cost-to-go wherever that motion is free.
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    TravelTimeObjective inflated(si, t.speed, t.field, 5.0);
    FreeStateSampler sampler(t.scene, 4, t.speed->dMin());
    int clamped = 0;
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::VectorXd qa = sampler.sample(), qb = sampler.sample();
        const auto a = state(si, qa[0], qa[1]), b = state(si, qb[0], qb[1]);
        ob::GoalState goal(si);
        goal.setState(b);
        const double motion = inflated.motionCost(a.get(), b.get()).value(),
                     toGo = inflated.costToGo(a.get(), &goal).value();
        EXPECT_LE(toGo, motion * (1 + 1e-12));
        EXPECT_GE(toGo, (qa - qb).norm() * (1 - 1e-9));
        EXPECT_NEAR(inflated.motionCostHeuristic(a.get(), b.get()).value(), (qa - qb).norm(), 1e-9);
        clamped += toGo < 5.0 * t.field->time(qa, qb) * (1 - 1e-6);
    }
    EXPECT_GT(clamped, 100);  // the scale does overestimate, so the cap is what held the bound
}

TEST(TravelTimeObjective, BITstarWithTheLearnedHeuristicSolvesRepeatedQueries)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    auto objective = std::make_shared<TravelTimeObjective>(si, t.speed, t.field, 0.6);
    og::SimpleSetup ss(si);
    ss.setOptimizationObjective(objective);
    auto bit = std::make_shared<og::BITstar>(si);
    bit->setPruning(
        false);  // as ompl-hnt bench runs BITstar-learned: pruning on an overestimate crashes 1.5.2
    bit->setStopOnSolnImprovement(true);  // the first solution answers the query (sanitizer builds are slow)
    ss.setPlanner(bit);
    FreeStateSampler sampler(t.scene, 2, t.speed->dMin());
    for (int query = 0; query < 3; ++query)
    {
        ss.clear();
        ob::ScopedState<> s(si), g(si);
        vectorToState(sampler.sample(), s.get());
        vectorToState(sampler.sample(), g.get());
        ss.setStartAndGoalStates(s, g);
        ASSERT_EQ(ss.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << "query " << query;
        const og::PathGeometric& path = ss.getSolutionPath();
        EXPECT_TRUE(path.check());
        // The time of a path is at least its length and at most its length at the slowest speed.
        const double time = path.cost(objective).value();
        EXPECT_GE(time, path.length() * (1 - 1e-9));
        EXPECT_LE(time, path.length() * t.speed->dMax() / t.speed->dMin() * (1 + 1e-9));
    }
}

TEST(TravelTimeObjective, InformedSamplesComeDirectlyFromTheEllipseOfTheSolutionsTime)
{
    // A path's time is at least its length, so every state of a path cheaper than c lies in the ellipse of
    // states whose distances to the start and the goal sum to less than c. Rejection sampling against the
    // field's tighter cost-to-go spent minutes per BIT* batch in a 6-D workcell: a network call per draw and
    // a draw in thousands kept.
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    auto problem = std::make_shared<ob::ProblemDefinition>(si);
    const auto start = state(si, 1.5, 1.5), goal = state(si, 1.5, 6.0);
    problem->setStartAndGoalStates(start, goal);
    auto objective = std::make_shared<TravelTimeObjective>(si, t.speed, t.field);
    problem->setOptimizationObjective(objective);
    const auto sampler = objective->allocInformedStateSampler(problem, 100);
    ASSERT_TRUE(sampler->hasInformedMeasure());
    const double cost = 5.0;  // the foci are 4.5 apart
    EXPECT_LT(sampler->getInformedMeasure(ob::Cost(cost)), 0.5 * si->getStateSpace()->getMeasure());
    ob::ScopedState<> s(si);
    for (int i = 0; i < 200; ++i)
    {
        ASSERT_TRUE(sampler->sampleUniform(s.get(), ob::Cost(cost)));
        EXPECT_LE(si->distance(start.get(), s.get()) + si->distance(s.get(), goal.get()), cost * (1 + 1e-9));
    }
}
