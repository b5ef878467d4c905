// What OMPL's own planner tests (TestPlanner) ask of a planner, on the user's own setup: their space, their
// checker, OMPL's discrete motion validator; HNTFields configured the README's way (model_path) beside
// RRTConnect under the same checks.
#include <gtest/gtest.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <chrono>

#include "ompl/UsersOwnSetup.h"
#include "ompl_hnt/scene/FreeStateSampler.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

namespace
{
    struct HarnessCase
    {
        std::string name;
        std::function<ob::PlannerPtr(const ob::SpaceInformationPtr&, const std::string& model)> make;
    };

    std::ostream& operator<<(std::ostream& out, const HarnessCase& c)
    {
        return out << c.name;
    }

    class OmplStyleHarness : public ::testing::TestWithParam<HarnessCase>
    {
      protected:
        TempDir dir;
        const std::string model = savedModel(dir);
    };

    double straight(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
    {
        return (b - a).norm();
    }
}  // namespace

TEST_P(OmplStyleHarness, SolvesAHundredRandomQueriesValidlyInTimeAndLength)
{
    const auto [si, checker] = usersOwnSetup();
    const auto planner = GetParam().make(si, model);
    FreeStateSampler sampler(Trained::get().scene, 5, Trained::get().speed->dMin());
    constexpr int kSolves = 100;
    int solved = 0;
    double seconds = 0, length = 0, line = 0;
    for (int i = 0; i < kSolves; ++i)
    {
        const Eigen::VectorXd a = sampler.sample(), b = sampler.sample();
        og::SimpleSetup ss(si);
        ss.setPlanner(planner);
        ss.setStartAndGoalStates(state(si, a[0], a[1]), state(si, b[0], b[1]));
        planner->clear();
        const auto start = std::chrono::steady_clock::now();
        const bool exact = ss.solve(1.0) == ob::PlannerStatus::EXACT_SOLUTION;
        seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (!exact)
            continue;
        ++solved;
        EXPECT_TRUE(ss.getSolutionPath().check()) << "query " << i;
        length += ss.getSolutionPath().length();
        line += straight(a, b);
    }
    EXPECT_GE(solved, 95) << GetParam().name;
    EXPECT_LT(seconds / kSolves, 0.1) << GetParam().name << ": mean seconds per solve";
    EXPECT_LT(length, 3.0 * line) << GetParam().name << ": mean length against the straight line's";
    EXPECT_EQ(checker->outside, 0u) << GetParam().name << ": states outside the bounds reached the checker";
}

TEST_P(OmplStyleHarness, WhereNoStateIsValidItFindsNoPath)
{
    auto [si, checker] = usersOwnSetup();
    si->setStateValidityChecker([](const ob::State*) { return false; });
    si->setup();
    og::SimpleSetup ss(si);
    ss.setPlanner(GetParam().make(si, model));
    ss.setStartAndGoalStates(state(si, 1.5, 1.5), state(si, 6.0, 6.0));
    const ob::PlannerStatus status = ss.solve(0.2);
    EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_NE(status, ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_FALSE(ss.haveSolutionPath());
}

TEST_P(OmplStyleHarness, UnderAnObjectiveSolvingAgainNeverRaisesTheCost)
{
    const auto [si, checker] = usersOwnSetup();
    og::SimpleSetup ss(si);
    ss.setPlanner(GetParam().make(si, model));
    setFarQuery(ss, *Trained::get().scene);
    ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
    double best = std::numeric_limits<double>::infinity();
    for (int round = 0; round < 5; ++round)
    {
        ASSERT_EQ(ss.solve(0.5), ob::PlannerStatus::EXACT_SOLUTION) << "round " << round;
        const double cost = ss.getProblemDefinition()->getSolutionPath()->length();
        EXPECT_LE(cost, best + 1e-9) << "round " << round;
        best = std::min(best, cost);
    }
}

INSTANTIATE_TEST_SUITE_P(
    Planners, OmplStyleHarness,
    ::testing::Values(HarnessCase{"HNTFields",
                                  [](const ob::SpaceInformationPtr& si, const std::string& model)
                                  {
                                      auto p = std::make_shared<HNTFields>(si);
                                      p->setModelPath(model);  // the README's way
                                      return ob::PlannerPtr(p);
                                  }},
                      HarnessCase{"RRTConnect", [](const ob::SpaceInformationPtr& si, const std::string&)
                                  { return ob::PlannerPtr(std::make_shared<og::RRTConnect>(si)); }}),
    [](const ::testing::TestParamInfo<HarnessCase>& info) { return info.param.name; });

// Under an objective HNTFields goes on improving its first path within the solve, reporting each better path
// to the problem's intermediate-solution callback, costs falling; with the objective already satisfied it
// stops at the first path.
TEST(OmplStyleHarnessAnytime, UnderAnObjectiveHNTFieldsImprovesItsFirstPathAndReportsEachBetterOne)
{
    TempDir dir;
    const std::string model = savedModel(dir);
    const auto [si, checker] = usersOwnSetup();
    og::SimpleSetup ss(si);
    auto planner = std::make_shared<HNTFields>(si);
    planner->setModelPath(model);
    ss.setPlanner(planner);
    setFarQuery(ss, *Trained::get().scene);
    const auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
    ss.setOptimizationObjective(objective);
    std::vector<double> reported;
    ss.getProblemDefinition()->setIntermediateSolutionCallback(
        [&](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost)
        { reported.push_back(cost.value()); });
    auto solveAfresh = [&]
    {
        ss.getProblemDefinition()->clearSolutionPaths();
        reported.clear();
        return ss.solve(1.0);
    };
    planner->setAnytime(false);
    ASSERT_EQ(solveAfresh(), ob::PlannerStatus::EXACT_SOLUTION);
    const double first = ss.getSolutionPath().length();
    EXPECT_TRUE(reported.empty());

    planner->setAnytime(true);
    ASSERT_EQ(solveAfresh(), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_FALSE(reported.empty());
    EXPECT_LT(reported.front(), first);
    for (std::size_t k = 1; k < reported.size(); ++k)
        EXPECT_LT(reported[k], reported[k - 1]) << k;
    EXPECT_NEAR(ss.getSolutionPath().length(), reported.back(), 1e-9);
    EXPECT_TRUE(ss.getSolutionPath().check());
    EXPECT_EQ(checker->outside, 0u);

    objective->setCostThreshold(ob::Cost(10 * first));
    ASSERT_EQ(solveAfresh(), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(reported.empty());
    EXPECT_NEAR(ss.getSolutionPath().length(), first, 1e-9);
}
