#include <gtest/gtest.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include "ompl/TrainedBuilding.h"
#include "ompl_hnt/Error.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(HNTFieldsSetup, ParametersRoundTripAndRejectNonsense)
{
    auto si = makeSpaceInformation(Trained::get().scene);
    auto p = planner(si);
    ob::ParamSet& params = p->params();
    for (const char* name :
         {"inference", "samples", "horizon", "step", "noise", "temperature", "patience", "max_steps",
          "shortcut", "relax_sweeps", "seed", "model_path", "roadmap_path", "allow_other_scene"})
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
    p->setSamples(8);
    p->setRelaxSweeps(1001);
    p->setup();
    EXPECT_NE(p->setupError().find("relax_sweeps"), std::string::npos) << p->setupError();
}
TEST(HNTFieldsSetup, SetupSaysWhatDoesNotFitWithoutThrowing)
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
TEST(HNTFieldsSetup, ChecksTheSpaceTypeBeforeReadingAnyFile)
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
TEST(HNTFieldsSetup, ABrokenModelFailsItsRunsButNotTheBenchmark)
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
TEST(HNTFieldsSetup, RefusesAModelOfAnotherSceneUnlessAllowed)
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
TEST(HNTFieldsSetup, LoadsModelAndRoadmapFromFiles)
{
    const Trained& t = Trained::get();
    TempDir dir;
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
TEST(HNTFieldsSetup, AnAllocatorMakesAPlannerFromTheModelFile)
{
    const Trained& t = Trained::get();
    TempDir dir;
    const std::string model = savedModel(dir);
    og::SimpleSetup ss(makeSpaceInformation(t.scene));
    ss.setPlannerAllocator(hntFieldsAllocator(model));
    setFarQuery(ss, *t.scene);
    EXPECT_EQ(ss.solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(ss.getPlanner()->getName(), "HNTFields");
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

TEST(HNTFieldsSetup, RecognisesSampleableGoalsOnlyAndRefusesOthers)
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
