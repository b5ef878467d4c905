#include <gtest/gtest.h>

#include <cmath>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/train/Evaluation.h"
#include "train/SmallTraining.h"

using namespace ompl_hnt;
using namespace ompl_hnt::test;

TEST(Trainer, LossFallsAndTheTrainedFieldBeatsAnUntrainedOne)
{
    Small s;
    nn::TimeNetwork<float> net(Small::architecture());
    const FieldEvaluation before = evaluateField(s.asField(net), *s.field, 120, 12);
    std::vector<double> losses;
    const Trainer trainer(s.data, Normalisation::of(s.scene->bounds()), s.options(25));
    const TrainingReport report =
        trainer.train(net, nullptr, [&](const TrainingReport& r) { losses.push_back(r.finalLoss); });
    EXPECT_EQ(report.stopReason, "epochs");
    EXPECT_EQ(report.epochs, 25u);
    EXPECT_LT(losses.back(), 0.5 * losses.front());
    const FieldEvaluation after = evaluateField(s.asField(net), *s.field, 120, 12);
    EXPECT_LT(after.all.medianRelativeError, 0.6 * before.all.medianRelativeError);
    EXPECT_LT(after.all.p90RelativeError, before.all.p90RelativeError);
    // The straight-line baseline belongs to the pairs, not the field; |grad T| is compared with 1 / S*.
    EXPECT_EQ(after.all.straightLineAgreement, before.all.straightLineAgreement);
    EXPECT_GT(after.all.straightLineAgreement, 0.1);
    EXPECT_LT(std::abs(std::log(after.all.medianGradientRatio)), 0.5);
}

TEST(Trainer, OneThreadIsReproducible)
{
    Small s;
    TrainerOptions o = s.options(2);
    o.threads = 1;
    nn::TimeNetwork<float> a(Small::architecture()), b(Small::architecture());
    Trainer(s.data, Normalisation::of(s.scene->bounds()), o).train(a);
    Trainer(s.data, Normalisation::of(s.scene->bounds()), o).train(b);
    EXPECT_EQ(a.parameters(), b.parameters());
}

TEST(Trainer, WeightAverageBlendsTheStepsWeightsWithTheWarmUp)
{
    Small s;
    TrainerOptions o = s.options(1);
    o.threads = 1;
    o.batch = s.data->size();  // one step
    nn::TimeNetwork<float> initial(Small::architecture()), plain = initial, averaged = initial;
    Trainer(s.data, Normalisation::of(s.scene->bounds()), o).train(plain);
    o.weightAverage = 0.5;
    Trainer(s.data, Normalisation::of(s.scene->bounds()), o).train(averaged);
    // After step 1 the warm-up keeps min(0.5, 2 / 11) of the initial weights.
    const float keep = 2.0f / 11.0f;
    const nn::Vector<float> expected = keep * initial.parameters() + (1 - keep) * plain.parameters();
    EXPECT_FALSE(averaged.parameters().isApprox(plain.parameters(), 1e-4f));
    EXPECT_TRUE(averaged.parameters().isApprox(expected, 1e-6f));
}

TEST(Trainer, DivergenceRollsBackAndTimeBudgetStops)
{
    Small s;
    TrainerOptions wild = s.options(3);
    wild.learningRate = 1e30;  // the first step overflows the weights: every later loss is non-finite
    nn::TimeNetwork<float> net(Small::architecture());
    const TrainingReport r = Trainer(s.data, Normalisation::of(s.scene->bounds()), wild).train(net);
    EXPECT_EQ(r.stopReason, "diverged");
    EXPECT_EQ(r.rollbacks, 3u);
    EXPECT_TRUE(net.parameters().allFinite());  // the last good weights are back

    TrainerOptions quick = s.options(1000);
    quick.timeBudget = 0.3;
    const TrainingReport q = Trainer(s.data, Normalisation::of(s.scene->bounds()), quick).train(net);
    EXPECT_EQ(q.stopReason, "time budget");
    EXPECT_LT(q.seconds, 5.0);
}

TEST(Trainer, AStopRequestEndsTheRunAfterThatStep)
{
    Small s;
    TrainerOptions o = s.options(1000);
    int asked = 0;
    o.stop = [&] { return ++asked == 3; };
    nn::TimeNetwork<float> net(Small::architecture());
    const TrainingReport r = Trainer(s.data, Normalisation::of(s.scene->bounds()), o).train(net);
    EXPECT_EQ(r.stopReason, "stopped");
    EXPECT_EQ(r.steps, 3u);
    EXPECT_TRUE(net.parameters().allFinite());
}

TEST(Trainer, BadInputIsRefused)
{
    Small s;
    TrainerOptions bad = s.options(1);
    bad.learningRate = 0;
    EXPECT_THROW(Trainer(s.data, Normalisation::of(s.scene->bounds()), bad), ArgumentError);
    for (double* weight : {&bad.weights.eikonal, &bad.weights.causality, &bad.weights.tdStep})
        for (const double value : {-1.0, std::nan("")})
        {
            bad = s.options(1);
            *weight = value;
            EXPECT_THROW(Trainer(s.data, Normalisation::of(s.scene->bounds()), bad), ArgumentError);
        }
    // The schedule's end share lies in (0, 1], the weight-average decay in [0, 1).
    for (const auto& [option, value] : std::vector<std::pair<double TrainerOptions::*, double>>{
             {&TrainerOptions::finalRateShare, 0.0},
             {&TrainerOptions::finalRateShare, 1.5},
             {&TrainerOptions::finalRateShare, std::nan("")},
             {&TrainerOptions::weightAverage, -0.1},
             {&TrainerOptions::weightAverage, 1.0},
             {&TrainerOptions::weightAverage, std::nan("")}})
    {
        bad = s.options(1);
        bad.*option = value;
        EXPECT_THROW(Trainer(s.data, Normalisation::of(s.scene->bounds()), bad), ArgumentError);
    }
    bad = s.options(1);
    bad.weights.tdStep = 0;
    EXPECT_THROW(Trainer(s.data, Normalisation::of(s.scene->bounds()), bad), ArgumentError);
    bad = s.options(1);
    bad.threads = -1;  // named as what it is
    try
    {
        Trainer(s.data, Normalisation::of(s.scene->bounds()), bad);
        ADD_FAILURE() << "a negative thread count was accepted";
    }
    catch (const ArgumentError& e)
    {
        EXPECT_NE(std::string(e.what()).find("thread count"), std::string::npos) << e.what();
    }
    EXPECT_THROW(Trainer(std::make_shared<PairDataset>(), Normalisation::of(s.scene->bounds()), s.options(1)),
                 ArgumentError);
    nn::Architecture a3 = Small::architecture();
    a3.dimension = 3;
    nn::TimeNetwork<float> net3(a3);
    EXPECT_THROW(Trainer(s.data, Normalisation::of(s.scene->bounds()), s.options(1)).train(net3),
                 ArgumentError);
}

TEST(Trainer, BoundsFirstTrainsOnTheRoadmapBoundsBeforeThePhysics)
{
    Small s;
    TrainerOptions o = s.options(4);
    o.boundsFirst = 0.5;
    nn::TimeNetwork<float> net(Small::architecture());
    std::vector<LossTerms> terms;
    const TrainingReport report =
        Trainer(s.data, Normalisation::of(s.scene->bounds()), o)
            .train(net, nullptr, [&](const TrainingReport& r) { terms.push_back(r.lastTerms); });
    ASSERT_EQ(terms.size(), 4u);
    EXPECT_EQ(terms[0].eikonal, 0.0);
    EXPECT_EQ(terms[1].eikonal, 0.0);
    EXPECT_GT(terms[1].roadmap, 0.0);
    EXPECT_GT(terms[2].eikonal, 0.0);
    EXPECT_EQ(report.stopReason, "epochs");
    o.boundsFirst = 1.0;
    EXPECT_THROW(Trainer(s.data, Normalisation::of(s.scene->bounds()), o), ArgumentError);
}
