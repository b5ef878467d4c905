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
    const auto scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=2");
    const TrainedField trained = trainTimeField(scene, o);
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
