#include <gtest/gtest.h>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "train/SmallTraining.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(Pipeline, ResidualOnTheRoadmapFieldTrainsAndItsFileKeepsThePrior)
{
    PipelineOptions o = smallPipeline(3);
    o.priorEpochs = 2;
    std::vector<std::size_t> epochsSeen;  // onEpoch sees the main network's epochs, not the prior's
    o.onEpoch = [&](const TrainingReport& r) { epochsSeen.push_back(r.epochs); };
    const auto scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=2");
    const TrainedField trained = trainTimeField(scene, o);
    EXPECT_EQ(epochsSeen, (std::vector<std::size_t>{1, 2, 3}));
    ASSERT_TRUE(trained.model.prior);
    EXPECT_EQ(trained.priorReport.epochs, 2u);
    EXPECT_EQ(trained.priorReport.lastTerms.eikonal, 0.0);  // the prior learns the bounds alone
    EXPECT_GT(trained.report.lastTerms.eikonal, 0.0);
    EXPECT_EQ(trained.model.architecture.output, nn::OutputForm::Exponential);

    TempDir dir;
    const std::string path = dir.path("residual.hnt");
    trained.model.save(path);
    const TimeField original(trained.model);
    const auto loaded = TimeField::load(path);
    ASSERT_TRUE(loaded->model().prior);
    const Eigen::MatrixXd A = (Eigen::MatrixXd::Random(2, 300).array() + 1) * 9,
                          B = (Eigen::MatrixXd::Random(2, 300).array() + 1) * 9;
    const Eigen::VectorXd t1 = expectSameOutputs(original, *loaded, A, B);
    o.priorSigma = -1;
    EXPECT_THROW(trainTimeField(scene, o), ArgumentError);
    // The residual really uses its prior: the same weights on no prior give other times.
    TimeFieldModel alone = trained.model;
    alone.prior = nullptr;
    EXPECT_GT((TimeField(alone).times(A, B) - t1).norm(), 1e-3 * t1.norm());
}

TEST(Pipeline, TrainsWithTheLinearTdSpeedItsSceneGivesTheSlopeOf)
{
    // The pipeline, not its caller, knows S*'s slope: a linear TD speed must not be refused before it is set
    // (train --td-speed linear was, on every scene).
    PipelineOptions o = smallPipeline(1);
    o.trainer.weights.linearTdSpeed = true;
    const auto scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=2");
    const TrainedField trained = trainTimeField(scene, o);
    EXPECT_EQ(trained.report.epochs, 1u);
    EXPECT_GT(trained.report.lastTerms.td, 0.0);
}

TEST(Pipeline, CheckpointsGiveTheFieldSoFarFirstAfterAHundredStepsAndNotTheLastOne)
{
    PipelineOptions o = smallPipeline(6);
    o.trainer.batch = 30;  // 100 steps an epoch: the first checkpoint at the end of the first
    o.checkpointSeconds = 0;
    std::vector<std::size_t> steps;
    std::vector<std::uint64_t> fingerprints;
    o.onCheckpoint = [&](const TrainedField& sofar)
    {
        steps.push_back(sofar.report.steps);
        ASSERT_TRUE(sofar.roadmap);
        EXPECT_EQ(sofar.model.epochs, sofar.report.epochs);
        EXPECT_NE(sofar.model.sceneFingerprint, 0u);
        fingerprints.push_back(sofar.roadmap->fingerprint());
    };
    const TrainedField trained = trainTimeField(loadScene("gen:rooms2d?rows=2&cols=2&seed=2"), o);
    const std::size_t perEpoch = (trained.pairs + 29) / 30;
    ASSERT_GE(perEpoch, PipelineOptions::kFirstCheckpointSteps);
    ASSERT_EQ(steps.size(), 5u);  // after epochs 1 to 5; the end is the caller's to save
    EXPECT_EQ(steps.front(), perEpoch);
    EXPECT_EQ(steps.back(), 5 * perEpoch);
    for (const std::uint64_t f : fingerprints)
        EXPECT_EQ(f, trained.roadmap->fingerprint());  // one roadmap: every checkpoint pairs with it
}

// Two rooms joined by a door, and the same rooms with it closed: a repair keeps what the edit left alone, and
// the model it gives is the edited scene's.
TEST(Pipeline, ARepairForAnEditedSceneKeepsTheRoadmapAndFineTunesTheOldNetwork)
{
    TempDir dir;
    const std::string wall = R"({"type": "box", "center": [5,2], "size": [0.5,4]},
                                {"type": "box", "center": [5,8], "size": [0.5,4]})";
    const auto open =
        jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]], "obstacles": [)" + wall + "]}");
    const auto closed =
        jsonScene(dir, R"({"dimension": 2, "bounds": [[0,10],[0,10]], "obstacles": [)" + wall +
                           R"(, {"type": "box", "center": [5,5], "size": [0.5,2.2]}]})");
    PipelineOptions o = smallPipeline(10);
    const TrainedField before = trainTimeField(open, o);
    const TrainedField after = trainTimeField(closed, o, before);
    EXPECT_EQ(after.report.epochs, 1u);  // a tenth of 10
    EXPECT_EQ(after.model.sceneFingerprint, closed->fingerprint());
    EXPECT_EQ(after.roadmap->componentCount(), 2);
    EXPECT_GT(after.roadmap->stats().keptNodes, after.roadmap->stats().droppedNodes);
    EXPECT_EQ(after.model.parameters.size(), before.model.parameters.size());
    EXPECT_GT((after.model.parameters - before.model.parameters).norm(), 0.0) << "not fine-tuned";

    const TrainedField same = trainTimeField(open, o, before);  // nothing changed: nothing retrained
    EXPECT_EQ(same.roadmap, before.roadmap);
    EXPECT_EQ(same.model.parameters, before.model.parameters);

    const auto wider = jsonScene(dir, R"({"dimension": 2, "bounds": [[0,12],[0,10]], "obstacles": []})");
    EXPECT_THROW(trainTimeField(wider, o, before), ArgumentError);
    o.repairEpochShare = 0;
    EXPECT_THROW(trainTimeField(closed, o, before), ArgumentError);
}
