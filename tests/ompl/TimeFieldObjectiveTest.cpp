#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>

#include "ompl/TrainedBuilding.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/TimeFieldObjective.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(TimeFieldObjective, HeuristicComesFromTheFieldAndInformedRRTstarUsesIt)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    auto objective = std::make_shared<TimeFieldObjective>(si, t.field, 1.0, true);
    const auto a = state(si, 1.5, 1.5), b = state(si, 6.0, 6.0);
    const double expected = std::max((Eigen::Vector2d(6, 6) - Eigen::Vector2d(1.5, 1.5)).norm(),
                                     t.field->time(Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(6, 6)));
    // The bound divides out the network's smoothing of |a - b| (epsilon): 5e-8 of the value here.
    EXPECT_NEAR(objective->motionCostHeuristic(a.get(), b.get()).value(), expected, 1e-6 * expected);
    ob::GoalState goal(si);
    goal.setState(b);
    EXPECT_TRUE(objective->hasCostToGoHeuristic());
    EXPECT_NEAR(objective->costToGo(a.get(), &goal).value(), expected, 1e-6 * expected);
    EXPECT_THROW(TimeFieldObjective(si, t.field, 0.0), ArgumentError);

    EXPECT_NEAR(TimeFieldObjective(si, t.field).motionCostHeuristic(a.get(), b.get()).value(),
                si->distance(a.get(), b.get()), 1e-9);  // edges keep the Euclidean lower bound by default

    // Informed RRT* prunes with the learned cost-to-go and must still find its way.
    og::SimpleSetup ss(si);
    setFarQuery(ss, *t.scene);
    ss.setOptimizationObjective(std::make_shared<TimeFieldObjective>(si, t.field));
    ss.setPlanner(std::make_shared<og::InformedRRTstar>(si));
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss.getSolutionPath().check());
}
