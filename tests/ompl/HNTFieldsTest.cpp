#include <gtest/gtest.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/ClearanceMotionValidator.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/ompl/SceneValidityChecker.h"
#include "ompl_hnt/ompl/TimeFieldObjective.h"
#include "ompl_hnt/ompl/TravelTimeObjective.h"
#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/train/ModelFiles.h"
#include "ompl_hnt/train/Trainer.h"

using namespace ompl_hnt;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    /** A 2x2-room building with its roadmap and a briefly trained field, shared by the tests (a few
        seconds to build). The planner must work with an imperfect field: guided inference leans on the
        roadmap. */
    struct Trained
    {
        std::shared_ptr<const Scene> scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=3");
        std::shared_ptr<const SpeedField> speed = std::make_shared<SpeedField>(scene);
        std::shared_ptr<const SphereRoadmap> roadmap = SphereRoadmap::build(speed);
        std::shared_ptr<const TimeField> field;

        Trained()
        {
            PairOptions po;
            po.pairs = 4000;
            po.sources = 64;
            auto data = std::make_shared<PairDataset>(PairGenerator(roadmap).generate(po));
            nn::Architecture a;
            a.frequencies = 16;
            a.blocks = 1;
            a.headWidth = 16;
            nn::TimeNetwork<float> net(a);
            TrainerOptions to;
            to.epochs = 10;
            to.batch = 500;
            to.learningRate = 3e-3;
            Trainer(data, Normalisation::of(scene->bounds()), to).train(net);
            TimeFieldModel model =
                TimeFieldModel::fromNetwork(net, scene->bounds(), speed->dMin(), speed->dMax());
            model.scene = scene->name();
            model.sceneFingerprint = scene->fingerprint();
            field = std::make_shared<TimeField>(std::move(model));
        }

        static const Trained& get()
        {
            static const Trained trained;
            return trained;
        }
    };

    ob::ScopedState<> state(const ob::SpaceInformationPtr& si, double x, double y)
    {
        ob::ScopedState<> s(si);
        s[0] = x;
        s[1] = y;
        return s;
    }

    /** Far corners of the building: the query crosses rooms. */
    void setFarQuery(og::SimpleSetup& ss, const Scene& scene)
    {
        const auto hi = scene.bounds().hi();
        ss.setStartAndGoalStates(state(ss.getSpaceInformation(), 1.5, 1.5),
                                 state(ss.getSpaceInformation(), hi[0] - 1.5, hi[1] - 1.5));
    }

    /** The fixture's model and roadmap saved as \e dir/m.hnt (and m.hntr beside it); the model's path. */
    std::string savedModel(const test::TempDir& dir)
    {
        const Trained& t = Trained::get();
        TrainedField trained;
        trained.model = t.field->model();
        trained.roadmap = t.roadmap;
        const std::string model = dir.path("m.hnt");
        saveModel(trained, model);
        return model;
    }

    /** The far query benchmarked with \e planners, \e runs runs each of at most \e seconds. */
    ompl::tools::Benchmark::CompleteExperiment benchmarkFarQuery(const ob::SpaceInformationPtr& si,
                                                                 const std::vector<ob::PlannerPtr>& planners,
                                                                 unsigned runs, double seconds)
    {
        og::SimpleSetup ss(si);
        setFarQuery(ss, *Trained::get().scene);
        ompl::tools::Benchmark benchmark(ss, "far query");
        for (const auto& p : planners)
            benchmark.addPlanner(p);
        benchmark.benchmark(
            ompl::tools::Benchmark::Request(seconds, 4096.0, runs, 0.05, false, false, false));
        return benchmark.getRecordedExperimentData();
    }

    std::shared_ptr<HNTFields> planner(const ob::SpaceInformationPtr& si,
                                       const std::string& inference = "guided")
    {
        const Trained& t = Trained::get();
        auto p = std::make_shared<HNTFields>(si, t.field, t.roadmap);
        p->setInference(inference);
        return p;
    }
}  // namespace

TEST(HNTFields, GuidedSolvesACrossRoomQueryWithAValidPathAndAgainAfterClear)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    og::SimpleSetup ss(si);
    auto p = planner(si);
    ss.setPlanner(p);
    setFarQuery(ss, *t.scene);
    for (int round = 0; round < 2; ++round)
    {
        ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION) << "round " << round;
        const og::PathGeometric& path = ss.getSolutionPath();
        EXPECT_TRUE(path.check());
        EXPECT_TRUE(si->equalStates(path.getState(0), ss.getProblemDefinition()->getStartState(0)));
        EXPECT_TRUE(
            ss.getProblemDefinition()->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
        ob::PlannerData data(si);
        p->getPlannerData(data);
        EXPECT_EQ(data.numStartVertices(), 1u);
        EXPECT_EQ(data.numGoalVertices(), 1u);
        EXPECT_EQ(data.numVertices(), path.getStateCount());
        EXPECT_TRUE(data.properties.count("mpc steps INTEGER"));
        ss.clear();
    }
}

TEST(HNTFields, SolvesAgainWithoutClearAndTimesOutOnAZeroOrNegativeLimit)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    og::SimpleSetup ss(si);
    ss.setPlanner(planner(si));
    setFarQuery(ss, *t.scene);
    EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    ss.clear();
    EXPECT_EQ(ss.solve(0.0), ob::PlannerStatus::TIMEOUT);
    EXPECT_EQ(ss.solve(-1.0), ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(ss.haveExactSolutionPath());
}

TEST(HNTFields, EveryExactPathOverRandomQueriesIsValid)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    auto p = planner(si);
    p->setup();
    FreeStateSampler sampler(t.scene, 7, t.speed->dMin());
    std::vector<FieldInference::Query> queries;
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
    std::vector<FieldInference::Query> queries;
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

TEST(HNTFields, UnderTravelTimeItKeepsShortcutsThatDoNotSlowThePathDown)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    auto objective = std::make_shared<TravelTimeObjective>(si, t.speed);
    FreeStateSampler sampler(t.scene, 5, t.speed->dMin());
    double withObjective = 0, withoutObjective = 0;
    for (int i = 0; i < 10; ++i)
    {
        const Eigen::VectorXd a = sampler.sample(), b = sampler.sample();
        for (const bool aware : {true, false})
        {
            og::SimpleSetup ss(si);
            ss.setPlanner(planner(si));
            ss.setStartAndGoalStates(state(si, a[0], a[1]), state(si, b[0], b[1]));
            if (aware)
                ss.setOptimizationObjective(objective);
            ASSERT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
            (aware ? withObjective : withoutObjective) += ss.getSolutionPath().cost(objective).value();
        }
    }
    EXPECT_LT(withObjective, withoutObjective);
}

TEST(HNTFields, ParametersRoundTripAndRejectNonsense)
{
    auto si = makeSpaceInformation(Trained::get().scene);
    auto p = planner(si);
    ob::ParamSet& params = p->params();
    for (const char* name :
         {"inference", "samples", "horizon", "step", "noise", "temperature", "patience", "max_steps",
          "shortcut", "seed", "model_path", "roadmap_path", "allow_other_scene"})
        EXPECT_TRUE(params.hasParam(name)) << name;
    EXPECT_TRUE(params.setParam("samples", "32"));
    EXPECT_EQ(p->getSamples(), 32u);
    EXPECT_EQ(params.getParam("samples")->getValue(), "32");
    EXPECT_TRUE(params.setParam("inference", "mpc"));
    EXPECT_EQ(p->getInference(), "mpc");
    EXPECT_THROW(params.setParam("inference", "teleport"), ArgumentError);
    EXPECT_EQ(p->getInference(), "mpc");
    p->setSamples(1);
    p->setup();
    EXPECT_NE(p->setupError().find("samples"), std::string::npos) << p->setupError();
    EXPECT_THROW(p->rethrowSetupError(), ArgumentError);
}

TEST(HNTFields, InvalidStartAndGoalGetTheirStatuses)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    og::SimpleSetup ss(si);
    ss.setPlanner(planner(si));
    ss.setStartAndGoalStates(state(si, 0.05, 0.05), state(si, 3, 3));  // start inside the outer wall
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::INVALID_START);
    ss.setStartAndGoalStates(state(si, 3, 3), state(si, 0.05, 0.05));
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::INVALID_GOAL);
}

TEST(HNTFields, SeveralStartsAndASampleableGoalRegion)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(state(si, 1.5, 1.5));
    pdef->addStartState(state(si, 3.0, 2.0));
    auto goals = std::make_shared<ob::GoalStates>(si);
    const auto hi = t.scene->bounds().hi();
    goals->addState(state(si, hi[0] - 1.5, hi[1] - 1.5));
    goals->addState(state(si, hi[0] - 2.5, 1.5));
    pdef->setGoal(goals);
    auto p = planner(si);
    p->setProblemDefinition(pdef);
    p->setup();
    ASSERT_EQ(p->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
    EXPECT_TRUE(path->check());
    EXPECT_TRUE(goals->isSatisfied(path->getState(path->getStateCount() - 1)));
}

namespace
{
    /** What setup() said was wrong (it logs and keeps the reason instead of throwing). */
    std::string setupErrorOf(const std::shared_ptr<HNTFields>& p)
    {
        p->setup();
        return p->setupError();
    }

    bool mentions(const std::string& text, const std::string& what)
    {
        return text.find(what) != std::string::npos;
    }
}  // namespace

TEST(HNTFields, SetupSaysWhatDoesNotFitWithoutThrowing)
{
    const Trained& t = Trained::get();
    auto other = makeSpaceInformation(loadScene("gen:rooms2d?rows=3&cols=3&seed=1"));  // other bounds
    EXPECT_TRUE(
        mentions(setupErrorOf(std::make_shared<HNTFields>(other, t.field, t.roadmap)), "bounds on axis 0"));
    auto threeD = makeSpaceInformation(loadScene("gen:building3d?floors=2&rows=1&cols=2&seed=1"));
    const std::string dims = setupErrorOf(std::make_shared<HNTFields>(threeD, t.field, t.roadmap));
    EXPECT_TRUE(mentions(dims, "3-D") && mentions(dims, "model is 2-D")) << dims;
    auto noModel = std::make_shared<HNTFields>(makeSpaceInformation(t.scene));
    EXPECT_TRUE(mentions(setupErrorOf(noModel), "no time field"));
    EXPECT_THROW(noModel->rethrowSetupError(), ArgumentError);
    auto missing = std::make_shared<HNTFields>(makeSpaceInformation(t.scene));
    missing->setModelPath("/nonexistent/model.hnt");
    EXPECT_TRUE(mentions(setupErrorOf(missing), "/nonexistent/model.hnt"));
    EXPECT_THROW(missing->rethrowSetupError(), FileError);
    ob::PlannerTerminationCondition never = ob::plannerNonTerminatingCondition();
    og::SimpleSetup ss(missing->getSpaceInformation());
    ss.setPlanner(missing);
    setFarQuery(ss, *t.scene);
    EXPECT_EQ(ss.solve(1.0), ob::PlannerStatus::ABORT);
    EXPECT_THROW(missing->planBatch({}, never), ArgumentError);
}

TEST(HNTFields, ChecksTheSpaceTypeBeforeReadingAnyFile)
{
    auto plane = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(0);
    bounds.setHigh(20);
    plane->setBounds(bounds);
    auto se2 = std::make_shared<ob::SpaceInformation>(plane);
    se2->setStateValidityChecker([](const ob::State*) { return true; });
    se2->setup();
    auto p = std::make_shared<HNTFields>(se2);
    p->setModelPath("/nonexistent/model.hnt");
    const std::string error = setupErrorOf(p);
    EXPECT_TRUE(mentions(error, "SE2") && mentions(error, "real coordinates")) << error;
    EXPECT_FALSE(mentions(error, "nonexistent")) << error;
    const Trained& t = Trained::get();
    EXPECT_TRUE(mentions(setupErrorOf(std::make_shared<HNTFields>(se2, t.field, t.roadmap)), "SE2"));
}

TEST(HNTFields, ABrokenModelFailsItsRunsButNotTheBenchmark)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    auto broken = std::make_shared<HNTFields>(si);
    broken->setModelPath("/nonexistent/model.hnt");
    const auto experiment = benchmarkFarQuery(si, {broken, std::make_shared<og::RRTConnect>(si)}, 2, 2.0);
    const auto& planners = experiment.planners;
    ASSERT_EQ(planners.size(), 2u);
    ASSERT_EQ(planners[0].runs.size(), 2u);
    ASSERT_EQ(planners[1].runs.size(), 2u);
    for (const auto& run : planners[0].runs)
    {
        EXPECT_EQ(run.at("solved BOOLEAN"), "0");
        EXPECT_EQ(run.at("status ENUM"), std::to_string(static_cast<int>(ob::PlannerStatus::ABORT)));
    }
    for (const auto& run : planners[1].runs)
        EXPECT_EQ(run.at("solved BOOLEAN"), "1");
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

namespace
{
    /** A goal that can say whether a state is in it but cannot produce one. */
    class DiscGoal : public ob::GoalRegion
    {
      public:
        explicit DiscGoal(const ob::SpaceInformationPtr& si) : ob::GoalRegion(si) { setThreshold(1.0); }
        double distanceGoal(const ob::State* s) const override
        {
            const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
            return std::hypot(v->values[0] - 3.0, v->values[1] - 3.0);
        }
    };
}  // namespace

TEST(HNTFields, RecognisesSampleableGoalsOnlyAndRefusesOthers)
{
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    auto p = planner(si);
    EXPECT_EQ(p->getSpecs().recognizedGoal, ob::GOAL_SAMPLEABLE_REGION);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(state(si, 1.5, 1.5));
    pdef->setGoal(std::make_shared<DiscGoal>(si));
    p->setProblemDefinition(pdef);
    EXPECT_EQ(p->solve(1.0), ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE);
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

TEST(HNTFields, RefusesAModelOfAnotherSceneUnlessAllowed)
{
    const Trained& t = Trained::get();
    // Same building size (same bounds), other doors: the model does not describe this world.
    auto otherScene = loadScene("gen:rooms2d?rows=2&cols=2&seed=4");
    ASSERT_LT(t.scene->bounds().firstDifferingAxis(otherScene->bounds()), 0);
    ASSERT_NE(t.scene->fingerprint(), otherScene->fingerprint());
    auto si = makeSpaceInformation(otherScene);
    auto p = std::make_shared<HNTFields>(si, t.field, nullptr);
    p->setInference("mpc");
    EXPECT_TRUE(mentions(setupErrorOf(p), "trained on scene")) << p->setupError();
    ASSERT_TRUE(p->params().setParam("allow_other_scene", "1"));
    EXPECT_EQ(setupErrorOf(p), "");
}

TEST(HNTFields, LoadsModelAndRoadmapFromFiles)
{
    const Trained& t = Trained::get();
    test::TempDir dir;
    const std::string model = savedModel(dir);
    auto si = makeSpaceInformation(t.scene);
    og::SimpleSetup ss(si);
    auto p = std::make_shared<HNTFields>(si);
    ASSERT_TRUE(p->params().setParam("model_path", model));
    ss.setPlanner(p);
    setFarQuery(ss, *t.scene);
    EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(p->roadmap()->size(), t.roadmap->size());
    // Field inference needs the roadmap too (its rescue), mpc does not.
    for (const std::string mode : {"field", "mpc"})
    {
        auto q = std::make_shared<HNTFields>(si);
        q->setModelPath(model);
        q->setInference(mode);
        q->setup();
        EXPECT_EQ(q->roadmap() != nullptr, mode == "field") << mode;
    }
}

TEST(ModelFiles, LoadModelLoadsFieldRoadmapAndSpeedAndChecksTheScene)
{
    const Trained& t = Trained::get();
    test::TempDir dir;
    const std::string model = savedModel(dir);
    EXPECT_TRUE(std::filesystem::exists(dir.path("m.hntr")));
    const LoadedModel loaded = loadModel(t.scene, model);
    ASSERT_TRUE(loaded.field && loaded.roadmap && loaded.speed);
    EXPECT_EQ(loaded.roadmap->size(), t.roadmap->size());
    EXPECT_EQ(loaded.speed->dMax(), t.field->model().dMax);
    EXPECT_EQ(loaded.field->model().sceneFingerprint, t.scene->fingerprint());
    auto other = loadScene("gen:rooms2d?rows=2&cols=2&seed=4");
    EXPECT_THROW(loadModel(other, model), FileError);
    ModelLoadOptions allow;
    allow.allowOtherScene = true;
    allow.loadRoadmap = false;
    EXPECT_FALSE(loadModel(other, model, allow).sceneMatches);
    EXPECT_THROW(loadModel(loadScene("gen:rooms2d?rows=3&cols=3&seed=1"), model, allow), FileError);
}

TEST(ModelFiles, ARoadmapThatWasNotSavedWithTheModelIsRefusedUnlessNamed)
{
    // What a kill between the two renames of a save leaves: the model beside another roadmap of its scene.
    const Trained& t = Trained::get();
    test::TempDir dir;
    const std::string model = savedModel(dir);
    SphereRoadmapOptions reseeded;
    reseeded.seed = 2;
    const auto stranger = SphereRoadmap::build(t.speed, reseeded);
    ASSERT_NE(stranger->fingerprint(), t.roadmap->fingerprint());
    stranger->save(dir.path("m.hntr"));
    try
    {
        loadModel(t.scene, model);
        ADD_FAILURE() << "a roadmap that is not the model's loaded";
    }
    catch (const FileError& e)
    {
        EXPECT_EQ(e.path(), dir.path("m.hntr"));
        EXPECT_NE(std::string(e.what()).find("is not the roadmap saved with model"), std::string::npos);
    }
    auto fromFile = std::make_shared<HNTFields>(makeSpaceInformation(t.scene));
    fromFile->setModelPath(model);
    EXPECT_TRUE(mentions(setupErrorOf(fromFile), "is not the roadmap saved with model"));
    EXPECT_THROW(fromFile->rethrowSetupError(), FileError);
    // Named explicitly, another roadmap of the scene is the user's choice.
    stranger->save(dir.path("chosen.hntr"));
    ModelLoadOptions named;
    named.roadmapPath = dir.path("chosen.hntr");
    EXPECT_EQ(loadModel(t.scene, model, named).roadmap->fingerprint(), stranger->fingerprint());
    // Saving again pairs them again.
    savedModel(dir);
    EXPECT_EQ(loadModel(t.scene, model).roadmap->fingerprint(), t.roadmap->fingerprint());
}

TEST(HNTFields, AnAllocatorMakesAPlannerFromTheModelFile)
{
    const Trained& t = Trained::get();
    test::TempDir dir;
    const std::string model = savedModel(dir);
    og::SimpleSetup ss(makeSpaceInformation(t.scene));
    ss.setPlannerAllocator(hntFieldsAllocator(model));
    setFarQuery(ss, *t.scene);
    EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(ss.getPlanner()->getName(), "HNTFields");
}

TEST(HNTFields, BenchmarkRunsItThreeTimes)
{
    auto si = makeSpaceInformation(Trained::get().scene);
    const auto experiment = benchmarkFarQuery(si, {planner(si)}, 3, 5.0);
    const auto& runs = experiment.planners.at(0).runs;
    ASSERT_EQ(runs.size(), 3u);
    for (const auto& run : runs)
    {
        EXPECT_EQ(run.at("solved BOOLEAN"), "1");
        EXPECT_EQ(run.at("correct solution BOOLEAN"), "1");
        EXPECT_TRUE(run.count("mpc steps INTEGER"));
    }
}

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
    EXPECT_NEAR(learned.motionCostHeuristic(a.get(), b.get()).value(), std::max(4.5, 0.5 * T), 1e-3 * T);
    // The network's smoothing leaves T(a, a) > 0; the bound must still vanish (BIT* takes the goal's
    // cost-to-go from it and crashed on OMPL 1.5.2 without this).
    EXPECT_GT(t.field->time(Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d(1.5, 1.5)), 0.0);
    EXPECT_EQ(learned.motionCostHeuristic(a.get(), a.get()).value(), 0.0);
    ob::GoalState goal(si);
    goal.setState(b);
    EXPECT_DOUBLE_EQ(learned.costToGo(a.get(), &goal).value(),
                     learned.motionCostHeuristic(a.get(), b.get()).value());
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

TEST(TravelTimeObjective, FieldHeuristicNeverExceedsTheMotionsOwnCost)
{
    // A field scaled far past its true times overestimates everywhere; the motion heuristic must still stay
    // at or below the motion's cost, or AIT*'s forward search loses its consistency (OMPL 1.5.2 aborts:
    // AITstar-learned on cli_bench_informed_time's scene and model did in 6 of 20 runs before the cap).
    const Trained& t = Trained::get();
    auto si = makeSpaceInformation(t.scene);
    TravelTimeObjective inflated(si, t.speed, t.field, 5.0);
    FreeStateSampler sampler(t.scene, 4, t.speed->dMin());
    int clamped = 0;
    for (int i = 0; i < 200; ++i)
    {
        const Eigen::VectorXd qa = sampler.sample(), qb = sampler.sample();
        const auto a = state(si, qa[0], qa[1]), b = state(si, qb[0], qb[1]);
        const double motion = inflated.motionCost(a.get(), b.get()).value(),
                     heuristic = inflated.motionCostHeuristic(a.get(), b.get()).value();
        EXPECT_LE(heuristic, motion * (1 + 1e-12));
        EXPECT_GE(heuristic, (qa - qb).norm() * (1 - 1e-9));
        clamped += heuristic < 5.0 * t.field->time(qa, qb) * (1 - 1e-6);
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
