#pragma once

#include <gtest/gtest.h>

#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/train/Pipeline.h"
#include "ompl_hnt/train/Trainer.h"

// The small training the train layer's tests share.
namespace ompl_hnt::test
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
    inline PipelineOptions smallPipeline(std::size_t epochs)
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
    inline Eigen::VectorXd expectSameOutputs(const TimeField& a, const TimeField& b, const Eigen::MatrixXd& A,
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
}  // namespace ompl_hnt::test
