// The OMPL planner contract, checked on every planner the plugin adds (one harness for all, as OMPL's own
// planner tests share one): HNTFields in each inference mode and FMMPlanner, in the trained building.
#include <gtest/gtest.h>
#include <ompl/base/goals/GoalStates.h>

#include <functional>

#include "ompl/TrainedBuilding.h"
#include "ompl_hnt/ompl/FMMPlanner.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

namespace
{
    struct PlannerCase
    {
        std::string name;
        bool complete;  ///< solves queries across rooms; a pure-field mode is held to queries in one room
        std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&)> make;
    };

    std::ostream& operator<<(std::ostream& out, const PlannerCase& c)
    {
        return out << c.name;
    }

    class PlannerConformance : public ::testing::TestWithParam<PlannerCase>
    {
      protected:
        const Trained& t = Trained::get();
        ob::SpaceInformationPtr si = makeSpaceInformation(t.scene);
        ob::PlannerPtr planner = GetParam().make(si);

        /** Query 0 or 1: across the building for a complete planner, else inside the first room, round
            the corner of its pillar (the briefly trained field's gradient finds those ways). */
        std::pair<ob::ScopedState<>, ob::ScopedState<>> query(int which) const
        {
            const auto hi = t.scene->bounds().hi();
            if (GetParam().complete)
                return which == 0 ? std::pair{state(si, 1.5, 1.5), state(si, hi[0] - 1.5, hi[1] - 1.5)}
                                  : std::pair{state(si, 3.0, 2.0), state(si, hi[0] - 2.5, 1.5)};
            return which == 0 ? std::pair{state(si, 1.5, 1.5), state(si, 4.0, 6.0)}
                              : std::pair{state(si, 1.5, 6.0), state(si, 6.0, 1.5)};
        }

        og::SimpleSetup setup(int which) const
        {
            og::SimpleSetup ss(si);
            ss.setPlanner(planner);
            const auto [start, goal] = query(which);
            ss.setStartAndGoalStates(start, goal);
            return ss;
        }

        /** The solution is valid, starts at the start and ends in the goal. */
        static void expectValidSolution(og::SimpleSetup& ss)
        {
            ASSERT_TRUE(ss.haveExactSolutionPath());
            const og::PathGeometric& path = ss.getSolutionPath();
            EXPECT_TRUE(path.check());
            const auto pdef = ss.getProblemDefinition();
            EXPECT_TRUE(ss.getSpaceInformation()->equalStates(path.getState(0), pdef->getStartState(0)));
            EXPECT_TRUE(pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
        }
    };
}  // namespace

TEST_P(PlannerConformance, SolvesWithAValidPathFromStartToGoalAndReportsItAsPlannerData)
{
    og::SimpleSetup ss = setup(0);
    ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    expectValidSolution(ss);
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.numGoalVertices(), 1u);
    EXPECT_GE(data.numVertices(), 2u);
    EXPECT_GE(data.numEdges(), data.numVertices() - 1);  // the path's, and a roadmap's where one was used
}

TEST_P(PlannerConformance, SolvesAgainWithoutClearAndAnotherQueryAfterClear)
{
    og::SimpleSetup ss = setup(0);
    EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    ss.clear();
    const auto [start, goal] = query(1);
    ss.setStartAndGoalStates(start, goal);
    ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    expectValidSolution(ss);
}

TEST_P(PlannerConformance, AnExpiredLimitTimesOutWithoutASolution)
{
    og::SimpleSetup ss = setup(1);
    EXPECT_EQ(ss.solve(0.0), ob::PlannerStatus::TIMEOUT);
    EXPECT_EQ(ss.solve(-1.0), ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(ss.haveSolutionPath());
}

TEST_P(PlannerConformance, AStartOrGoalInCollisionGetsItsStatus)
{
    og::SimpleSetup ss(si);
    ss.setPlanner(planner);
    ss.setStartAndGoalStates(state(si, 0.05, 0.05), state(si, 3, 3));  // start inside the outer wall
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::INVALID_START);
    ss.setStartAndGoalStates(state(si, 3, 3), state(si, 0.05, 0.05));
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::INVALID_GOAL);
    EXPECT_FALSE(ss.haveSolutionPath());
}

TEST_P(PlannerConformance, SolvesFromSeveralStartsToASampleableGoalRegion)
{
    EXPECT_EQ(planner->getSpecs().recognizedGoal, ob::GOAL_SAMPLEABLE_REGION);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    auto goals = std::make_shared<ob::GoalStates>(si);
    for (const int which : {0, 1})
    {
        const auto [start, goal] = query(which);
        pdef->addStartState(start);
        goals->addState(goal);
    }
    pdef->setGoal(goals);
    planner->setProblemDefinition(pdef);
    ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_TRUE(path->check());
    EXPECT_TRUE(goals->isSatisfied(path->getState(path->getStateCount() - 1)));
}

TEST_P(PlannerConformance, EveryDeclaredParameterTakesItsOwnValueBack)
{
    std::map<std::string, std::string> before;
    planner->params().getParams(before);
    ASSERT_FALSE(before.empty());
    for (const auto& [name, value] : before)
        EXPECT_TRUE(planner->params().setParam(name, value)) << name << " = " << value;
    std::map<std::string, std::string> after;
    planner->params().getParams(after);
    EXPECT_EQ(after, before);
}

TEST_P(PlannerConformance, RunsInOmplsBenchmarkWithEveryRunSolvedAndCorrect)
{
    og::SimpleSetup ss = setup(0);
    ompl::tools::Benchmark benchmark(ss, "conformance");
    benchmark.addPlanner(planner);
    benchmark.benchmark(ompl::tools::Benchmark::Request(5.0, 4096.0, 2, 0.05, false, false, false));
    const auto& runs = benchmark.getRecordedExperimentData().planners.at(0).runs;
    ASSERT_EQ(runs.size(), 2u);
    for (const auto& run : runs)
    {
        EXPECT_EQ(run.at("solved BOOLEAN"), "1");
        EXPECT_EQ(run.at("correct solution BOOLEAN"), "1");
    }
}

namespace
{
    PlannerCase hntFields(const std::string& inference, bool complete)
    {
        return {"HNTFields_" + inference, complete, [inference](const ob::SpaceInformationPtr& si) {
                    return ob::PlannerPtr(planner(si, inference));
                }};
    }
}  // namespace

INSTANTIATE_TEST_SUITE_P(Planners, PlannerConformance,
                         ::testing::Values(hntFields("guided", true), hntFields("field", true),
                                           hntFields("mpc", false), hntFields("gradient", false),
                                           PlannerCase{"FMM", true,
                                                       [](const ob::SpaceInformationPtr& si) -> ob::PlannerPtr
                                                       {
                                                           const Trained& t = Trained::get();
                                                           return std::make_shared<FMMPlanner>(si, t.speed,
                                                                                               128);
                                                       }}),
                         [](const ::testing::TestParamInfo<PlannerCase>& info) { return info.param.name; });
