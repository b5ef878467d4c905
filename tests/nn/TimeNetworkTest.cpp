#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "nn/NetworkTestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/nn/Layers.h"
#include "ompl_hnt/nn/TimeNetwork.h"

using namespace ompl_hnt;
using namespace ompl_hnt::nn;
using namespace ompl_hnt::test;
using Md = Matrix<double>;
using Vd = Vector<double>;

namespace
{
    Architecture small(std::uint32_t d)
    {
        return test::tinyArchitecture(d, 6, 3);
    }

    // Any loss of T and grad T back-propagates through adjoints (dT, dgs, dgg); random adjoints of a
    // linear functional check backward() for all of them at once, second-order terms included.
    void expectWeightGradients(TimeNetwork<double>& net, const Md& xs, const Md& xg, std::mt19937& rng)
    {
        const Eigen::Index d = xs.rows(), B = xs.cols();
        const Vd aT = random(B, 1, rng, 1.0).col(0);
        const Md aS = random(d, B, rng, 1.0), aG = random(d, B, rng, 1.0);
        TimeNetwork<double>::Workspace w;
        auto f = [&]
        {
            Vd T;
            Md gs, gg;
            net.forward(xs, xg, w, T, &gs, &gg);
            return T.dot(aT) + gs.cwiseProduct(aS).sum() + gg.cwiseProduct(aG).sum();
        };
        f();
        Vd grad = Vd::Zero(net.parameters().size());
        net.backward(aT, aS, aG, w, grad);
        Md params = net.parameters();
        auto g = [&]
        {
            net.parameters() = params.col(0);
            return f();
        };
        Md gradM = grad;
        expectGradient(g, params, gradM, 1e-4, "parameter");
    }

}  // namespace

class TimeNetworkGradients : public ::testing::TestWithParam<std::uint32_t>
{
};

TEST_P(TimeNetworkGradients, InputGradientsMatchFiniteDifferences)
{
    const std::uint32_t d = GetParam();
    const TimeNetwork<double> net(small(d));
    std::mt19937 rng(4);
    Md xs = random(d, 7, rng), xg = random(d, 7, rng);
    TimeNetwork<double>::Workspace w;
    Vd T;
    Md gs, gg;
    net.forward(xs, xg, w, T, &gs, &gg);
    for (Eigen::Index b = 0; b < 7; ++b)
        for (std::uint32_t k = 0; k < d; ++k)
            for (Md* x : {&xs, &xg})
            {
                const double keep = (*x)(k, b), h = 1e-6;
                Vd up, down;
                (*x)(k, b) = keep + h;
                net.forward(xs, xg, w, up);
                (*x)(k, b) = keep - h;
                net.forward(xs, xg, w, down);
                (*x)(k, b) = keep;
                const double analytic = x == &xs ? gs(k, b) : gg(k, b);
                EXPECT_LT(relativeError((up[b] - down[b]) / (2 * h), analytic), 1e-6);
            }
}

TEST_P(TimeNetworkGradients, WeightGradientsOfValuesAndInputGradientsMatchFiniteDifferences)
{
    const std::uint32_t d = GetParam();
    for (const OutputForm form : {OutputForm::Exponential, OutputForm::InverseSigmoid})
    {
        Architecture arch = small(d);
        arch.output = form;
        TimeNetwork<double> net(arch);
        std::mt19937 rng(5);
        const Md xs = random(d, 6, rng), xg = random(d, 6, rng);
        expectWeightGradients(net, xs, xg, rng);
    }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, TimeNetworkGradients, ::testing::Values(2u, 3u));

TEST(TimeNetwork, SymmetricAndPositive)
{
    for (const OutputForm form : {OutputForm::Exponential, OutputForm::InverseSigmoid})
    {
        Architecture a = small(2);
        a.frequencies = 32;
        a.output = form;
        const TimeNetwork<float> net(a);
        std::mt19937 rng(6);
        const Matrix<float> xs = random(2, 300, rng, 0.5).cast<float>(),
                            xg = random(2, 300, rng, 0.5).cast<float>();
        TimeNetwork<float>::Workspace w;
        Vector<float> ab, ba;
        Matrix<float> gsab, ggab, gsba, ggba;
        net.forward(xs, xg, w, ab, &gsab, &ggab);
        net.forward(xg, xs, w, ba, &gsba, &ggba);
        EXPECT_EQ(ab, ba);
        EXPECT_EQ(gsab, ggba);
        EXPECT_EQ(ggab, gsba);
        for (Eigen::Index i = 0; i < 300; ++i)
            EXPECT_GE(ab[i], form == OutputForm::InverseSigmoid ? (xs.col(i) - xg.col(i)).norm() : 1e-12f);
        EXPECT_THROW(net.forward(xs.topRows(1), xg, w, ab), ArgumentError);
    }
}

TEST(TimeNetwork, ResidualOnAPriorPassesFiniteDifferencesAndStartsAtThePrior)
{
    Architecture a = small(2);
    a.output = OutputForm::Exponential;
    const auto prior = std::make_shared<const TimeNetwork<double>>(test::tinyArchitecture(2, 5, 7));
    TimeNetwork<double> net(a, prior);
    std::mt19937 rng(8);
    const Md xs = random(2, 6, rng), xg = random(2, 6, rng);
    TimeNetwork<double>::Workspace w, wp;
    Vd T, Tp, back;
    Md gs, gg, gsBack, ggBack;
    prior->forward(xs, xg, wp, Tp);
    net.forward(xs, xg, w, T, &gs, &gg);
    EXPECT_EQ(T, Tp);  // the residual starts at y = 0: T = T_prior

    net.parameters() = random(net.parameters().size(), 1, rng, 0.3).col(0);  // away from the start
    net.forward(xs, xg, w, T, &gs, &gg);
    net.forward(xg, xs, w, back, &gsBack, &ggBack);
    EXPECT_LT((back - T).norm(), 1e-12);
    EXPECT_LT((gsBack - gg).norm(), 1e-12);

    // Input gradients through both networks, then weight gradients of a functional of T and grad T.
    Md x = xs;
    for (Eigen::Index k = 0; k < x.size(); ++k)
    {
        const double keep = x.data()[k], h = 1e-6;
        Vd up, down;
        x.data()[k] = keep + h;
        net.forward(x, xg, w, up);
        x.data()[k] = keep - h;
        net.forward(x, xg, w, down);
        x.data()[k] = keep;
        const Eigen::Index b = k / 2;
        EXPECT_LT(relativeError((up[b] - down[b]) / (2 * h), gs.data()[k]), 1e-6);
    }
    expectWeightGradients(net, xs, xg, rng);

    // The float copy carries the prior along; bad priors are refused.
    EXPECT_TRUE(net.cast<float>().prior());
    EXPECT_THROW(TimeNetwork<double>(small(2), prior), ArgumentError);  // not exponential
    Architecture three = a;
    three.dimension = 3;
    EXPECT_THROW(TimeNetwork<double>(three, prior), ArgumentError);
}

TEST(TimeNetwork, MultiScaleFourierFeaturesAlternateRows)
{
    Architecture a = small(2);
    a.frequencies = 400;
    const TimeNetwork<double> single(a);
    a.fourierSigmaLow = a.fourierSigma;  // the same scale twice draws the same matrix
    EXPECT_EQ(TimeNetwork<double>(a).fourier(), single.fourier());
    a.fourierSigmaLow = a.fourierSigma / 10;
    const Matrix<double> f = TimeNetwork<double>(a).fourier();
    double even = 0, odd = 0;
    for (Eigen::Index r = 0; r < f.rows(); ++r)
        (r % 2 ? odd : even) += f.row(r).squaredNorm();
    EXPECT_NEAR(std::sqrt(odd / even), 0.1, 0.02);  // rows alternate between the two std-devs
    a.fourierSigmaLow = -1;
    EXPECT_THROW(TimeNetwork<double> bad(a), ArgumentError);
}
