#include <algorithm>
#include <array>
#include <chrono>
#include <numeric>

#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "ompl/TrainedBuilding.h"
#include "ompl/UsersOwnSetup.h"
#include "ompl_hnt/ompl/ClearanceMotionValidator.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/SceneValidityChecker.h"
#include "ompl_hnt/ompl/TravelTimeObjective.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "train/SmallTraining.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(HNTFields, ReportsItsMpcStepsInPlannerDataAndBenchmarkRuns)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    og::SimpleSetup ss(si);
    auto p = planner(si);
    ss.setPlanner(p);
    setFarQuery(ss, *t.scene);
    ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(si);
    p->getPlannerData(data);
    // The path, then the roadmap it was guided by (its nodes tagged, its edges weighted by travel time).
    EXPECT_EQ(data.numVertices(), ss.getSolutionPath().getStateCount() + t.roadmap->size());
    EXPECT_EQ(data.numEdges(), ss.getSolutionPath().getStateCount() - 1 + t.roadmap->edges().size());
    const unsigned node = static_cast<unsigned>(ss.getSolutionPath().getStateCount());
    EXPECT_EQ(data.getVertex(node).getTag(), HNTFields::kRoadmapVertexTag);
    EXPECT_EQ(data.getVertex(0).getTag(), 0);
    EXPECT_TRUE(data.properties.count("mpc steps INTEGER"));
    const auto experiment = benchmarkFarQuery(si, {planner(si)}, 2, 5.0);
    for (const auto& run : experiment.planners.at(0).runs)
        EXPECT_TRUE(run.count("mpc steps INTEGER"));
}

namespace
{
    // The trained building's roadmap cut to a few nodes (its rooms in several components) and a query whose
    // ends it joins in different components.
    std::pair<std::shared_ptr<const SphereRoadmap>, Query> splitRoadmapAndAQueryAcross()
    {
        const Trained& t = Trained::get();
        SphereRoadmapOptions tiny;
        tiny.maxNodes = 4;
        tiny.growSeconds = 0;
        const auto split = SphereRoadmap::build(t.speed, tiny);
        EXPECT_GT(split->componentCount(), 1);
        FreeStateSampler sampler(t.scene, 9, t.speed->dMin());
        Query across{};
        for (bool found = false; !found;)
        {
            across = {sampler.sample(), sampler.sample()};
            const auto a = split->join(across.start), b = split->join(across.goal);
            found = a && b && split->components()[*a] != split->components()[*b];
        }
        return {split, across};
    }

    // Solves \e query with \e p; whether the path came from the sampling fallback.
    bool solvedBySampling(const ob::SpaceInformationPtr& si, const std::shared_ptr<HNTFields>& p,
                          const Query& query)
    {
        og::SimpleSetup ss(si);
        ss.setPlanner(p);
        ss.setStartAndGoalStates(state(si, query.start[0], query.start[1]),
                                 state(si, query.goal[0], query.goal[1]));
        EXPECT_EQ(ss.solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(ss.getSolutionPath().check());
        ob::PlannerData data(si);
        p->getPlannerData(data);
        return data.properties["sampled INTEGER"] == "1";
    }
}  // namespace

// Start and goal in different roadmap components: no walk, the sampling fallback at once (issue 48).
TEST(HNTFields, EndsThatTheRoadmapDoesNotJoinGoStraightToTheSamplingFallback)
{
    const Trained& t = Trained::get();
    const auto [split, across] = splitRoadmapAndAQueryAcross();
    const auto si = makeSpaceInformation(t.scene);
    const auto p = std::make_shared<HNTFields>(si, t.field, split);
    p->setRememberFallbacks(false);
    EXPECT_TRUE(solvedBySampling(si, p, across));
    ob::PlannerData data(si);
    p->getPlannerData(data);
    EXPECT_EQ(data.properties["mpc steps INTEGER"], "0") << "it walked where the roadmap has no route";
    EXPECT_EQ(p->roadmap(), split);
    EXPECT_TRUE(solvedBySampling(si, p, across)) << "nothing remembered";
}

// What the fallback finds joins the roadmap in memory: the same query is guided the next time.
TEST(HNTFields, AFallbacksPathJoinsTheRoadmapItHoldsSoTheNextSuchQueryIsGuided)
{
    const Trained& t = Trained::get();
    const auto [split, across] = splitRoadmapAndAQueryAcross();
    const auto si = makeSpaceInformation(t.scene);
    const auto p = std::make_shared<HNTFields>(si, t.field, split);
    EXPECT_TRUE(solvedBySampling(si, p, across));
    ASSERT_NE(p->roadmap(), split);
    EXPECT_GT(p->roadmap()->size(), split->size());
    EXPECT_LT(p->roadmap()->componentCount(), split->componentCount());
    EXPECT_NO_THROW(p->roadmap()->route(across.start, across.goal));
    p->clear();  // OMPL's Benchmark clears between runs: the planner keeps what it learned
    EXPECT_FALSE(solvedBySampling(si, p, across));
    EXPECT_EQ(split->componentCount(), splitRoadmapAndAQueryAcross().first->componentCount())
        << "a copy grew";
}

// A map whose wall splits it in two: a query across is refused at once, as no path exists (the map's free
// cells say so), not searched until the limit; one within a half is planned.
TEST(HNTFields, AQueryAcrossSeparatePiecesOfAMapIsRefusedAtOnce)
{
    const auto scene = loadScene(std::string(OMPL_HNT_TEST_DATA) + "/split.map");
    const TrainedField trained = trainTimeField(scene, smallPipeline(2));
    const auto si = makeSpaceInformation(scene);
    const auto p =
        std::make_shared<HNTFields>(si, std::make_shared<const TimeField>(trained.model), trained.roadmap);
    og::SimpleSetup ss(si);
    ss.setPlanner(p);
    ss.setStartAndGoalStates(state(si, 2, 8), state(si, 14, 8));
    const auto begin = std::chrono::steady_clock::now();
    EXPECT_EQ(ss.solve(10.0), ob::PlannerStatus::ABORT);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count(), 1.0);
    EXPECT_FALSE(ss.haveSolutionPath());
    ob::PlannerData data(si);
    p->getPlannerData(data);
    EXPECT_EQ(data.properties["apart INTEGER"], "1");

    ss.setStartAndGoalStates(state(si, 2, 2), state(si, 6, 14));
    EXPECT_EQ(ss.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData again(si);
    p->getPlannerData(again);
    EXPECT_EQ(again.properties["apart INTEGER"], "0");
}

// The user's checker blocks the narrowest point of the route the roadmap knows (a door, in the user's world
// the model was not trained for): the guided walk cannot pass, and HNTFields falls back to RRT-Connect on the
// user's SpaceInformation, which finds the way through the other doors; without the fallback, no path.
TEST(HNTFields, WhereTheGuidedWalkFailsItFallsBackToSamplingAndSolves)
{
    const Trained& t = Trained::get();
    const auto [open, watcher] = usersOwnSetup();
    og::SimpleSetup first(open);
    first.setPlanner(planner(open));
    setFarQuery(first, *t.scene);
    ASSERT_EQ(first.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    Eigen::Vector2d narrowest = Eigen::Vector2d::Zero();
    double least = std::numeric_limits<double>::infinity();
    for (const ob::State* s : first.getSolutionPath().getStates())
    {
        const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
        const Eigen::Vector2d q(v->values[0], v->values[1]);
        if (t.scene->clearance(q) < least)
            least = t.scene->clearance(q), narrowest = q;
    }
    const auto [si, checker] = usersOwnSetup();
    si->setStateValidityChecker(
        [checker = checker, narrowest](const ob::State* s)
        {
            const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
            return checker->isValid(s) &&
                   (Eigen::Vector2d(v->values[0], v->values[1]) - narrowest).norm() > 1.5;
        });
    si->setup();
    for (const bool fallback : {false, true})
    {
        og::SimpleSetup ss(si);
        auto p = planner(si);
        p->setFallback(fallback);
        ss.setPlanner(p);
        setFarQuery(ss, *t.scene);
        // The fallback runs in what the failed walk leaves of the limit (under AddressSanitizer seconds).
        const bool exact = ss.solve(fallback ? 60.0 : 1.0) == ob::PlannerStatus::EXACT_SOLUTION;
        ob::PlannerData data(si);
        p->getPlannerData(data);
        EXPECT_EQ(exact, fallback);
        EXPECT_EQ(data.properties["sampled INTEGER"], fallback ? "1" : "0");
        if (exact)
        {
            EXPECT_TRUE(ss.getSolutionPath().check());
        }
    }
    EXPECT_EQ(checker->outside, 0u);
}

TEST(HNTFields, GuidedTakesTheStraightMotionWhenTheGoalIsInSight)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    for (const bool lengthObjective : {false, true})
    {
        og::SimpleSetup ss(si);
        auto p = planner(si);
        ss.setPlanner(p);
        ss.setStartAndGoalStates(state(si, 1.5, 1.5), state(si, 3.0, 3.0));  // one room, nothing between
        ASSERT_TRUE(si->checkMotion(state(si, 1.5, 1.5).get(), state(si, 3.0, 3.0).get()));
        if (lengthObjective)  // as MoveIt sets on every request
            ss.setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
        ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(ss.getSolutionPath().getStateCount(), 2u);
        ob::PlannerData data(si);
        p->getPlannerData(data);
        EXPECT_EQ(data.properties["mpc steps INTEGER"], "0");
    }
}

TEST(HNTFields, EveryExactPathOverRandomQueriesIsValid)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    auto p = planner(si);
    p->setup();
    FreeStateSampler sampler(t.scene, 7, t.speed->dMin());
    std::vector<Query> queries;
    for (int i = 0; i < 30; ++i)
        queries.push_back({sampler.sample(), sampler.sample()});
    const auto results = p->planBatch(queries, ob::timedPlannerTerminationCondition(30.0));
    ASSERT_EQ(results.size(), queries.size());
    int reached = 0;
    for (std::size_t i = 0; i < results.size(); ++i)
    {
        const auto& path = results[i].path;
        ASSERT_GE(path.size(), 1u);
        EXPECT_TRUE(path.front().isApprox(queries[i].start));
        for (std::size_t k = 1; k < path.size(); ++k)
            EXPECT_TRUE(t.scene->isSegmentValid(path[k - 1], path[k])) << "query " << i << " segment " << k;
        if (results[i].reached)
        {
            ++reached;
            EXPECT_TRUE(path.back().isApprox(queries[i].goal));
        }
    }
    EXPECT_GE(reached, 29);  // the roadmap has one component: guided inference should always arrive
}
TEST(HNTFields, UnderADiscreteCheckThatStepsOverWallsItsPathsAreCertifiedByTheExactOne)
{
    // States a fifth of the space's extent apart step over the building's walls: the discrete check alone
    // passes motions through them, which the planner must not return.
    const Trained& t = Trained::get();
    const auto coarse = t.scene->withMotionCheck(MotionCheck::discrete(0.2));
    auto p = planner(makeSpaceInformation(coarse));
    p->setup();
    FreeStateSampler sampler(t.scene, 9, t.speed->dMin());
    std::vector<Query> queries;
    int throughWalls = 0;
    while (queries.size() < 30)
    {
        const Query q{sampler.sample(), sampler.sample()};
        queries.push_back(q);
        throughWalls += coarse->isSegmentValid(q.start, q.goal) && !t.scene->isSegmentValid(q.start, q.goal);
    }
    EXPECT_GT(throughWalls, 0);  // the coarse check would take these straight through a wall
    const auto results = p->planBatch(queries, ob::timedPlannerTerminationCondition(30.0));
    int reached = 0, replanned = 0;
    for (std::size_t i = 0; i < results.size(); ++i)
    {
        if (!results[i].reached)
            continue;
        ++reached;
        replanned += !results[i].note.empty();
        const auto& path = results[i].path;
        for (std::size_t k = 1; k < path.size(); ++k)
            EXPECT_TRUE(t.scene->isSegmentValid(path[k - 1], path[k])) << "query " << i << " segment " << k;
    }
    EXPECT_GE(reached, 28);
    EXPECT_GT(replanned, 0);
}

TEST(HNTFields, PureFieldModesReturnValidPathsOrHonestApproximations)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    for (const std::string mode : {"mpc", "gradient"})
    {
        og::SimpleSetup ss(si);
        ss.setPlanner(planner(si, mode));
        setFarQuery(ss, *t.scene);
        const ob::PlannerStatus status = ss.solve(5.0);
        ASSERT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION ||
                    status == ob::PlannerStatus::APPROXIMATE_SOLUTION || status == ob::PlannerStatus::ABORT)
            << mode << ": " << status.asString();
        if (ss.haveSolutionPath())
        {
            EXPECT_TRUE(ss.getSolutionPath().check()) << mode;
        }
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            EXPECT_FALSE(ss.getProblemDefinition()->hasApproximateSolution());
        }
    }
}
TEST(HNTFields, FieldInferenceIsRescuedByTheRoadmapWhereTheFieldStalls)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    FreeStateSampler sampler(t.scene, 11, t.speed->dMin());
    std::vector<Query> queries;
    for (int i = 0; i < 20; ++i)
        queries.push_back({sampler.sample(), sampler.sample()});
    // Three MPC steps per end: too few for the field alone to cross rooms.
    auto reachedWith = [&](const std::string& mode, std::size_t* rescues)
    {
        auto p = planner(si, mode);
        p->setMaxSteps(3);
        p->setRescuePatience(1);
        p->setup();
        const auto results = p->planBatch(queries, ob::timedPlannerTerminationCondition(30.0));
        std::size_t reached = 0;
        *rescues = 0;
        for (std::size_t i = 0; i < results.size(); ++i)
        {
            reached += results[i].reached;
            *rescues += results[i].rescues;
            for (std::size_t k = 1; k < results[i].path.size(); ++k)
                EXPECT_TRUE(t.scene->isSegmentValid(results[i].path[k - 1], results[i].path[k]))
                    << mode << " " << i;
            if (results[i].reached)
            {
                EXPECT_TRUE(results[i].path.front().isApprox(queries[i].start));
                EXPECT_TRUE(results[i].path.back().isApprox(queries[i].goal));
            }
            EXPECT_EQ(results[i].rescues > 0, results[i].rescuedAt.size() > 0);
            EXPECT_EQ(results[i].rescues > 0, results[i].rescuedTo.size() > 0);
            if (results[i].rescues)  // where the two ends stood: free states the roadmap's route joined
            {
                EXPECT_TRUE(t.scene->isValid(results[i].rescuedAt));
                EXPECT_TRUE(t.scene->isValid(results[i].rescuedTo));
            }
        }
        return reached;
    };
    std::size_t mpcRescues = 0, fieldRescues = 0;
    const std::size_t mpc = reachedWith("mpc", &mpcRescues), field = reachedWith("field", &fieldRescues);
    EXPECT_EQ(mpcRescues, 0u);
    EXPECT_LT(mpc, queries.size());
    EXPECT_EQ(field, queries.size());
    EXPECT_GT(fieldRescues, 0u);
}
namespace
{
    /** The travel times of guided HNTFields' paths over ten random queries of the trained building, the
        travel-time objective on the problem when \e aware, \e relaxSweeps passes of its elastic band. */
    std::vector<double> travelTimes(bool aware, unsigned relaxSweeps)
    {
        const Trained& t = Trained::get();
        auto si = makeSpaceInformation(t.scene);
        auto objective = std::make_shared<TravelTimeObjective>(si, t.speed);
        FreeStateSampler sampler(t.scene, 5, t.speed->dMin());
        std::vector<double> times;
        for (int i = 0; i < 10; ++i)
        {
            const Eigen::VectorXd a = sampler.sample(), b = sampler.sample();
            og::SimpleSetup ss(si);
            auto p = planner(si);
            p->setRelaxSweeps(relaxSweeps);
            ss.setPlanner(p);
            ss.setStartAndGoalStates(state(si, a[0], a[1]), state(si, b[0], b[1]));
            if (aware)
                ss.setOptimizationObjective(objective);
            EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << "query " << i;
            EXPECT_TRUE(ss.getSolutionPath().check()) << "query " << i;
            times.push_back(ss.getSolutionPath().cost(objective).value());
        }
        return times;
    }

    double sum(const std::vector<double>& values)
    {
        return std::accumulate(values.begin(), values.end(), 0.0);
    }
}  // namespace

TEST(HNTFields, UnderTravelTimeItKeepsShortcutsThatDoNotSlowThePathDown)
{
    EXPECT_LT(sum(travelTimes(true, 0)), sum(travelTimes(false, 0)));
}
TEST(HNTFields, UnderTravelTimeTheRelaxedPathIsValidAndNeverSlower)
{
    const std::vector<double> unrelaxed = travelTimes(true, 0), relaxed = travelTimes(true, 40);
    for (std::size_t i = 0; i < relaxed.size(); ++i)
        EXPECT_LE(relaxed[i], unrelaxed[i] * (1 + 1e-9)) << "query " << i;
    // It pays (0.79 of the time on these queries), not just never loses: returning the input fails here.
    EXPECT_LT(sum(relaxed), 0.9 * sum(unrelaxed));
}
TEST(HNTFields, UnderAnObjectiveWhoseCostsDoNotAddUpItPlansAsForLength)
{
    // Maximin clearance: higher is better and a path's cost is its least motion's. Shortcuts or moves judged
    // as if costs added up, the lower the better, would pull the path toward the walls.
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    std::vector<ob::PathPtr> paths;
    for (const bool clearance : {false, true})
    {
        og::SimpleSetup ss(si);
        ss.setPlanner(planner(si));
        setFarQuery(ss, *t.scene);
        if (clearance)
            ss.setOptimizationObjective(std::make_shared<ob::MaximizeMinClearanceObjective>(si));
        ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
        paths.push_back(ss.getProblemDefinition()->getSolutionPath());
    }
    const auto& length = static_cast<const og::PathGeometric&>(*paths[0]);
    const auto& clearance = static_cast<const og::PathGeometric&>(*paths[1]);
    ASSERT_EQ(clearance.getStateCount(), length.getStateCount());
    for (std::size_t i = 0; i < length.getStateCount(); ++i)
        EXPECT_EQ(si->distance(clearance.getState(i), length.getState(i)), 0.0) << "state " << i;
}
TEST(HNTFields, PlansTowardEveryGoalStateAndKeepsTheShortestPath)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(state(si, 1.5, 1.5));
    auto goals = std::make_shared<ob::GoalStates>(si);
    const auto hi = t.scene->bounds().hi();
    goals->addState(state(si, hi[0] - 1.5, hi[1] - 1.5));  // far, listed first
    goals->addState(state(si, 3.0, 3.0));                  // near
    pdef->setGoal(goals);
    auto p = planner(si);
    p->setProblemDefinition(pdef);
    ASSERT_EQ(p->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_TRUE(path->check());
    const auto* end = path->getState(path->getStateCount() - 1)->as<ob::RealVectorStateSpace::StateType>();
    EXPECT_NEAR(end->values[0], 3.0, 1e-9);
    EXPECT_NEAR(end->values[1], 3.0, 1e-9);
}
TEST(HNTFields, PlansInACompoundSpaceOfRealVectorSubspaces)
{
    const Trained& t = Trained::get();
    // Two one-joint groups, as MoveIt composes joint-model spaces: the coordinates are (x, y).
    auto space = std::make_shared<ob::CompoundStateSpace>();
    for (int axis = 0; axis < 2; ++axis)
    {
        auto sub = std::make_shared<ob::RealVectorStateSpace>(1);
        sub->setBounds(t.scene->bounds().lo()[axis], t.scene->bounds().hi()[axis]);
        space->addSubspace(sub, 1.0);
    }
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(std::make_shared<SceneValidityChecker>(si, t.scene));
    si->setMotionValidator(
        std::make_shared<ClearanceMotionValidator>(si, t.scene, t.scene->segmentTolerance()));
    si->setup();
    og::SimpleSetup ss(si);
    auto p = std::make_shared<HNTFields>(si, t.field, t.roadmap);
    ss.setPlanner(p);
    ob::ScopedState<> start(space), goal(space);
    const auto hi = t.scene->bounds().hi();
    start[0] = 1.5;
    start[1] = 1.5;
    goal[0] = hi[0] - 1.5;
    goal[1] = hi[1] - 1.5;
    ss.setStartAndGoalStates(start, goal);
    ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << p->setupError();
    const og::PathGeometric& path = ss.getSolutionPath();
    EXPECT_TRUE(path.check());
    for (std::size_t i = 1; i < path.getStateCount(); ++i)
        EXPECT_TRUE(t.scene->isSegmentValid(stateToVector(*space, path.getState(i - 1)),
                                            stateToVector(*space, path.getState(i))));
}
TEST(HNTFields, TheUsersOwnCheckerPlansFromModelPathInTheSceneTheModelNames)
{
    const Trained& t = Trained::get();
    TempDir dir;
    const auto [si, checker] = usersOwnSetup();
    og::SimpleSetup ss(si);
    auto p = std::make_shared<HNTFields>(si);
    p->setModelPath(savedModel(dir));  // the README's way: the roadmap beside it, the scene it names
    ss.setPlanner(p);
    setFarQuery(ss, *t.scene);
    EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << p->setupError();
    EXPECT_TRUE(ss.getSolutionPath().check());
    // A model naming another scene than the one it was trained in cannot vouch for its roadmap.
    TrainedField renamed;
    renamed.model = t.field->model();
    renamed.model.scene = "gen:rooms2d?rows=2&cols=2&seed=4";
    renamed.roadmap = t.roadmap;
    saveModel(renamed, dir.path("renamed.hnt"));
    auto q = std::make_shared<HNTFields>(si);
    q->setModelPath(dir.path("renamed.hnt"));
    EXPECT_TRUE(mentions(setupErrorOf(q), "is not the one it was trained on")) << q->setupError();
}

TEST(HNTFields, TheUsersCheckerNeverSeesAStateOutsideTheBounds)
{
    const Trained& t = Trained::get();
    const auto [si, checker] = usersOwnSetup();
    // Queries from the free band along the bounds: rollouts and gradient steps from there reach past them.
    FreeStateSampler sampler(t.scene, 11, t.speed->dMin());
    std::size_t solved = 0;
    for (const std::string mode : {"guided", "mpc", "gradient"})
        for (int q = 0; q < 10; ++q)
        {
            og::SimpleSetup ss(si);
            ss.setPlanner(planner(si, mode));
            const Eigen::VectorXd goal = sampler.sample();
            ss.setStartAndGoalStates(state(si, q % 2 ? 0.2 : 19.8, 1.0 + 1.8 * q),
                                     state(si, goal[0], goal[1]));
            solved += ss.solve(2.0) == ob::PlannerStatus::EXACT_SOLUTION;
        }
    EXPECT_EQ(checker->outside, 0u) << "states outside the bounds handed to the user's checker";
    EXPECT_GT(solved, 0u);
}

namespace
{
    /** OMPL's discrete motion validator, recording every motion it is asked to check. */
    class RecordingMotionValidator : public ob::DiscreteMotionValidator
    {
      public:
        using ob::DiscreteMotionValidator::DiscreteMotionValidator;

        bool checkMotion(const ob::State* s1, const ob::State* s2) const override
        {
            const auto* a = s1->as<ob::RealVectorStateSpace::StateType>();
            const auto* b = s2->as<ob::RealVectorStateSpace::StateType>();
            asked.push_back({a->values[0], a->values[1], b->values[0], b->values[1]});
            return ob::DiscreteMotionValidator::checkMotion(s1, s2);
        }

        mutable std::vector<std::array<double, 4>> asked;
    };
}  // namespace

// The straight motion, a route's entry, the walk's view, its shortcuts and the final re-validation ask for
// some motions more than once: each is asked of the user's validator once per solve.
TEST(HNTFields, NoMotionIsAskedOfTheUsersValidatorTwiceInOneSolve)
{
    const Trained& t = Trained::get();
    const auto [si, checker] = usersOwnSetup();
    const auto validator = std::make_shared<RecordingMotionValidator>(si);
    si->setMotionValidator(validator);
    FreeStateSampler sampler(t.scene, 21, t.speed->dMin());
    std::size_t solved = 0;
    for (int q = 0; q < 10; ++q)
    {
        og::SimpleSetup ss(si);
        auto p = planner(si);
        p->setFallback(false);  // RRT-Connect asks what it likes
        ss.setPlanner(p);
        const Eigen::VectorXd start = sampler.sample(), goal = sampler.sample();
        ss.setStartAndGoalStates(state(si, start[0], start[1]), state(si, goal[0], goal[1]));
        validator->asked.clear();
        solved += ss.solve(5.0) == ob::PlannerStatus::EXACT_SOLUTION;
        auto asked = validator->asked;
        ASSERT_FALSE(asked.empty());
        std::sort(asked.begin(), asked.end());
        EXPECT_EQ(std::adjacent_find(asked.begin(), asked.end()), asked.end()) << "query " << q;
    }
    EXPECT_EQ(solved, 10u);
}

// OMPL's Benchmark and SimpleSetup simplify the problem's solution in place: the planner's own path stays as
// it found it (the bench rechecks that one, whose length it reports).
TEST(HNTFields, SimplifyingTheSolutionLeavesThePlannersOwnPathAlone)
{
    const Trained& t = Trained::get();
    const auto si = makeSpaceInformation(t.scene);
    og::SimpleSetup ss(si);
    const auto p = planner(si, "field");  // MPC's dense path leaves OMPL something to simplify
    p->params().setParam("shortcut", "0");
    ss.setPlanner(p);
    setFarQuery(ss, *t.scene);
    ASSERT_EQ(ss.solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_TRUE(p->lastPath());
    const std::size_t found = p->lastPath()->getStateCount();
    const double length = p->lastPath()->length();
    EXPECT_EQ(ss.getSolutionPath().getStateCount(), found);
    ss.simplifySolution();
    EXPECT_LT(ss.getSolutionPath().getStateCount(), found);
    EXPECT_EQ(p->lastPath()->getStateCount(), found);
    EXPECT_EQ(p->lastPath()->length(), length);
}

TEST(HNTFields, WhereNoStateButTheStartAndGoalIsValidItReturnsNoPath)
{
    // Nothing between start and goal is free: no path at all, exact or approximate, in any mode, even with
    // nothing to drop repeated states (shortcut off).
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    const Eigen::Vector2d start(1.5, 1.5), goal(6.0, 6.0);
    si->setStateValidityChecker(
        [start, goal](const ob::State* s)
        {
            const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
            const Eigen::Vector2d q(v->values[0], v->values[1]);
            return q == start || q == goal;
        });
    si->setup();
    for (const std::string mode : {"guided", "field", "mpc", "gradient"})
    {
        og::SimpleSetup ss(si);
        auto p = planner(si, mode);
        p->setShortcut(false);
        ss.setPlanner(p);
        ss.setStartAndGoalStates(state(si, start[0], start[1]), state(si, goal[0], goal[1]));
        const ob::PlannerStatus status = ss.solve(1.0);
        EXPECT_TRUE(status == ob::PlannerStatus::TIMEOUT || status == ob::PlannerStatus::ABORT)
            << mode << ": " << status.asString();
        EXPECT_FALSE(ss.haveSolutionPath()) << mode;
    }
}
