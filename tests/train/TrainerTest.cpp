#include <gtest/gtest.h>

#include <cstring>

#include <cmath>
#include <fstream>

#include "TestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/train/Evaluation.h"
#include "ompl_hnt/train/Pipeline.h"
#include "ompl_hnt/train/Trainer.h"

using namespace ompl_hnt;

namespace
{
    struct Small
    {
        std::shared_ptr<const Scene> scene = loadScene("gen:rooms2d?rows=2&cols=2&seed=2");
        std::shared_ptr<const SpeedField> field = std::make_shared<SpeedField>(scene);
        std::shared_ptr<const PairDataset> data;

        Small()
        {
            PairOptions o;
            o.pairs = 4000;
            o.sources = 64;
            data = std::make_shared<PairDataset>(PairGenerator(SphereRoadmap::build(field)).generate(o));
        }

        static nn::Architecture architecture()
        {
            nn::Architecture a;
            a.frequencies = 16;
            a.blocks = 2;
            a.headWidth = 16;
            a.fourierSigma = 3.0;  // pinned: the tests' thresholds should not move with the library default
            return a;
        }

        static TrainerOptions options(std::size_t epochs)
        {
            TrainerOptions o;
            o.epochs = epochs;
            o.batch = 500;
            o.learningRate = 3e-3;
            return o;
        }

        TimeField asField(const nn::TimeNetwork<float>& net) const
        {
            return TimeField(TimeFieldModel::fromNetwork(net, scene->bounds(), field->dMin(), field->dMax()));
        }
    };

    // The whole pipeline (roadmap, pairs, training) at the small network's size, for \e epochs.
    PipelineOptions smallPipeline(std::size_t epochs)
    {
        PipelineOptions o;
        o.roadmap.maxNodes = 300;
        o.pairs.pairs = 3000;
        o.pairs.sources = 32;
        o.architecture = Small::architecture();
        o.trainer = Small::options(epochs);
        return o;
    }

    // Bit-identical times and start gradients of two fields on the pairs (A, B); returns the times.
    Eigen::VectorXd expectSameOutputs(const TimeField& a, const TimeField& b, const Eigen::MatrixXd& A,
                                      const Eigen::MatrixXd& B)
    {
        Eigen::VectorXd t1, t2;
        Eigen::MatrixXd g1, g2;
        a.timesAndGradients(A, B, t1, &g1, nullptr);
        b.timesAndGradients(A, B, t2, &g2, nullptr);
        EXPECT_EQ(t1, t2);
        EXPECT_EQ(g1, g2);
        return t2;
    }
}  // namespace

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

TEST(Evaluation, TheGroundTruthAgreesWithItselfAndBadShapesAreRefused)
{
    Small s;
    const FastMarching fm(*s.field, defaultFmmResolution(*s.scene));
    const TimePredictor fmm = fastMarchingPredictor(fm);
    const FieldEvaluation e = evaluatePredictor(fmm, *s.field, 60, 6);
    EXPECT_EQ(e.all.pairs, 60u);
    EXPECT_EQ(e.all.medianRelativeError, 0.0);
    EXPECT_EQ(e.all.directionAgreement, 1.0);
    EXPECT_LT(e.all.straightLineAgreement, 1.0);
    const TimePredictor truncated = [&](const Eigen::MatrixXd& starts, const Eigen::VectorXd& goal,
                                        Eigen::VectorXd& T, Eigen::MatrixXd& grad)
    {
        fmm(starts, goal, T, grad);
        T.conservativeResize(T.size() - 1);
    };
    EXPECT_THROW(evaluatePredictor(truncated, *s.field, 60, 6), ArgumentError);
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

TEST(TimeFieldModel, SaveLoadGivesBitIdenticalOutputsAndBadFilesAreNamed)
{
    Small s;
    test::TempDir dir;
    nn::TimeNetwork<float> net(Small::architecture());
    TimeFieldModel model =
        TimeFieldModel::fromNetwork(net, s.scene->bounds(), s.field->dMin(), s.field->dMax());
    model.mode = "full";
    model.scene = s.scene->name();
    model.sceneFingerprint = s.scene->fingerprint();
    const std::string path = dir.path("m.hnt");
    model.save(path);
    const TimeField original(model);
    const auto loaded = TimeField::load(path);
    EXPECT_EQ(loaded->model().mode, "full");
    EXPECT_EQ(loaded->model().sceneFingerprint, s.scene->fingerprint());
    EXPECT_TRUE(loaded->model().fitsScene(*s.scene));
    EXPECT_FALSE(loaded->model().fitsScene(*loadScene("gen:rooms2d?rows=2&cols=2&seed=9")));
    const Eigen::MatrixXd A = (Eigen::MatrixXd::Random(2, 700).array() + 1) * 9,
                          B = (Eigen::MatrixXd::Random(2, 700).array() + 1) * 9;
    const Eigen::VectorXd t2 = expectSameOutputs(original, *loaded, A, B);
    EXPECT_NEAR(loaded->time(A.col(3), B.col(3)), t2[3], 1e-5 * t2[3]);  // one column takes another kernel
    EXPECT_THROW(loaded->time(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()), ArgumentError);
    EXPECT_THROW(loaded->time(Eigen::Vector2d(std::nan(""), 1), Eigen::Vector2d::Zero()), ArgumentError);

    std::ifstream in(path, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bytes[bytes.size() - 20] ^= 1;
    std::ofstream(dir.path("corrupt.hnt"), std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    EXPECT_THROW(TimeField::load(dir.path("corrupt.hnt")), FileError);
    std::ofstream(dir.path("short.hnt"), std::ios::binary).write(bytes.data(), 30);
    EXPECT_THROW(TimeField::load(dir.path("short.hnt")), FileError);
    EXPECT_THROW(TimeField::load(dir.file("roadmap.hnt", "HNTRMAP1 not a model")), FileError);
    // Not files at all: refused before a byte is read (a directory; /dev/zero would read forever).
    EXPECT_THROW(TimeField::load(dir.root().string()), FileError);
    EXPECT_THROW(TimeField::load("/dev/zero"), FileError);
    // A header claiming a payload far beyond the file: refused by its size, not by reading.
    std::vector<char> claims = bytes;
    const std::uint64_t huge = std::uint64_t{1} << 40;
    std::memcpy(claims.data() + 12, &huge, sizeof huge);
    std::ofstream(dir.path("claims.hnt"), std::ios::binary)
        .write(claims.data(), static_cast<std::streamsize>(claims.size()));
    EXPECT_THROW(TimeField::load(dir.path("claims.hnt")), FileError);
    EXPECT_THROW(evaluateField(*loaded, SpeedField(loadScene("gen:rooms2d?rows=3&cols=2&seed=1")), 10, 2),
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

    test::TempDir dir;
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
