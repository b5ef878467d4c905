#include <gtest/gtest.h>

#include <random>

#include "nn/NetworkTestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/train/Loss.h"

using namespace ompl_hnt;
using namespace ompl_hnt::nn;
using ompl_hnt::test::relativeError;
using Md = Matrix<double>;
using Vd = Vector<double>;

namespace
{
    TimeNetwork<double> network(std::uint32_t d, bool onPrior)
    {
        if (!onPrior)
            return TimeNetwork<double>(test::tinyArchitecture(d, 5, 8));
        Architecture a = test::tinyArchitecture(d, 5, 8);
        a.output = OutputForm::Exponential;
        return TimeNetwork<double>(
            a, std::make_shared<const TimeNetwork<double>>(test::tinyArchitecture(d, 4, 9)));
    }

    struct Problem
    {
        TimeNetwork<double> net;
        LossBatch<double> batch;

        // onPrior: the network is a residual on a frozen prior network, the prior's pass included.
        explicit Problem(std::uint32_t d = 2, bool onPrior = false) : net(network(d, onPrior))
        {
            std::mt19937 rng(11);
            std::uniform_real_distribution<double> u(-0.45, 0.45), s(0.1, 1.0);
            const Eigen::Index B = 9;
            auto fill = [&](Md& m, Eigen::Index rows)
            {
                m.resize(rows, B);
                for (Eigen::Index i = 0; i < m.size(); ++i)
                    m.data()[i] = u(rng);
            };
            fill(batch.xs, d);
            fill(batch.xg, d);
            fill(batch.normalS, d);
            fill(batch.normalG, d);
            batch.normalS.colwise().normalize();
            batch.normalG.colwise().normalize();
            batch.normalG.col(3).setZero();  // a saturated end: no normal term
            batch.speedS.resize(B);
            batch.speedG.resize(B);
            for (Eigen::Index i = 0; i < B; ++i)
            {
                batch.speedS[i] = s(rng);
                batch.speedG[i] = s(rng);
            }
            // Bounds on both sides of the untrained network's T, so both hinges are active somewhere.
            Vd T;
            TimeNetwork<double>::Workspace w;
            net.forward(batch.xs, batch.xg, w, T);
            batch.upper = T * 0.8;
            batch.lower = T * 0.6;
            batch.upper[2] = std::numeric_limits<double>::infinity();
            batch.lower.head(4) = T.head(4) * 1.3;
            batch.upper.head(4) = T.head(4) * 1.5;
        }
    };

    // Central differences of f over every parameter, against grad: relative error below 1e-4, or an
    // absolute one below 1e-6 of the largest gradient entry (differences of O(1) losses cannot resolve less).
    void expectParameterGradient(TimeNetwork<double>& net, const std::function<double()>& f, const Vd& grad)
    {
        const double floor = 1e-6 * grad.cwiseAbs().maxCoeff();
        for (Eigen::Index i = 0; i < net.parameters().size(); ++i)
        {
            const double keep = net.parameters()[i], h = 1e-6;
            net.parameters()[i] = keep + h;
            const double up = f();
            net.parameters()[i] = keep - h;
            const double down = f();
            net.parameters()[i] = keep;
            const double fd = (up - down) / (2 * h);
            ASSERT_TRUE(relativeError(fd, grad[i]) < 1e-4 || std::abs(fd - grad[i]) < floor)
                << "parameter " << i << ": differences " << (up - down) / (2 * h) << ", analytic " << grad[i];
        }
    }
}  // namespace

TEST(Loss, EikonalNormalAndRoadmapTermsPassFiniteDifferences)
{
    for (const TrainingMode mode : {TrainingMode::Eikonal, TrainingMode::Roadmap, TrainingMode::Full})
        for (const bool onPrior : {false, true})
            for (const bool symmetric : {false, true})
            {
                Problem p(2, onPrior);
                LossWeights lw;
                lw.symmetricEikonal = symmetric;
                lw.td = 0;         // TD's fixed target is checked below
                lw.causality = 0;  // the causality weight is not differentiated by design
                lw.normal = 0.7;
                LossWorkspace<double> work;
                Vd grad = Vd::Zero(p.net.parameters().size());
                const LossTerms terms = evaluateLoss(p.net, p.batch, mode, lw, work, &grad);
                EXPECT_GT(terms.total, 0);
                if (mode != TrainingMode::Eikonal)
                {
                    EXPECT_GT(terms.roadmap, 0);
                }
                expectParameterGradient(
                    p.net,
                    [&]
                    { return evaluateLoss(p.net, p.batch, mode, lw, work, static_cast<Vd*>(nullptr)).total; },
                    grad);
            }
}

TEST(Loss, TemporalDifferenceWithFixedTargetPassesFiniteDifferences)
{
    // On a prior, the shifted targets also take the prior's shortcut pass (forwardAgainst on its encoding);
    // with a linear speed, each step's time integrates S* along it (held fixed like the targets).
    for (const auto& [onPrior, linearSpeed] : {std::pair{false, false}, {true, false}, {false, true}})
    {
        const bool linear = linearSpeed;  // a lambda may not capture a structured binding before C++20
        Problem p(3, onPrior);
        LossWeights lw;
        lw.eikonal = lw.normal = lw.roadmap = lw.causality = 0;
        lw.linearTdSpeed = linear;
        lw.speedSlope = 20;
        lw.speedMin = 0.1;
        LossWorkspace<double> work;
        Vd grad = Vd::Zero(p.net.parameters().size());
        evaluateLoss(p.net, p.batch, TrainingMode::Pde, lw, work, &grad);

        // The targets, computed once at the current weights and then held fixed.
        TimeNetwork<double>::Workspace w;
        Vd T, targetG, targetS;
        Md gs, gg;
        p.net.forward(p.batch.xs, p.batch.xg, w, T, &gs, &gg);
        const Vd dt = ((p.batch.xs - p.batch.xg).colwise().norm().transpose() * 0.5).cwiseMin(lw.tdStep);
        const Md xg2 = p.batch.xg - gg * dt.cwiseQuotient(gg.colwise().norm().transpose()).asDiagonal();
        const Md xs2 = p.batch.xs - gs * dt.cwiseQuotient(gs.colwise().norm().transpose()).asDiagonal();
        p.net.forward(p.batch.xs, xg2, w, targetG);
        p.net.forward(xs2, p.batch.xg, w, targetS);
        auto stepTimes = [&](const Md& from, const Md& to, const Vd& speed, const Md& normal)
        {
            Vd t = dt.cwiseQuotient(speed);
            for (Eigen::Index i = 0; linear && i < t.size(); ++i)
            {
                const double end =
                    std::clamp(speed[i] + 20 * normal.col(i).dot(to.col(i) - from.col(i)), 0.1, 1.0);
                t[i] = linearSpeedTime(dt[i], speed[i], end);  // checked against a sum below
            }
            return t;
        };
        const Vd timeG = stepTimes(p.batch.xg, xg2, p.batch.speedG, p.batch.normalG),
                 timeS = stepTimes(p.batch.xs, xs2, p.batch.speedS, p.batch.normalS);
        if (linear)
        {
            EXPECT_GT((timeG - dt.cwiseQuotient(p.batch.speedG)).norm(), 1e-3);  // the speed model matters
        }
        auto frozen = [&]
        {
            Vd t;
            p.net.forward(p.batch.xs, p.batch.xg, w, t);
            const Vd rg = t - timeG - targetG, rs = t - timeS - targetS;
            return (rg.squaredNorm() + rs.squaredNorm()) / static_cast<double>(t.size());
        };
        EXPECT_NEAR(frozen(),
                    evaluateLoss(p.net, p.batch, TrainingMode::Pde, lw, work, static_cast<Vd*>(nullptr)).td,
                    1e-12);
        expectParameterGradient(p.net, frozen, grad);
    }
}

TEST(Loss, LinearSpeedTimeIntegratesTheInverseSpeed)
{
    // Midpoint sums of 1 / S over a step of length 0.3 while S goes linearly from 0.2 to 0.9, and back.
    for (const auto& [from, to] : {std::pair{0.2, 0.9}, {0.9, 0.2}, {0.5, 0.5}})
    {
        double sum = 0;
        const int n = 100000;
        for (int k = 0; k < n; ++k)
            sum += 0.3 / n / (from + (to - from) * (k + 0.5) / n);
        EXPECT_NEAR(linearSpeedTime(0.3, from, to), sum, 1e-8);
    }
    LossWeights lw;
    lw.speedMin = 1.0;
    EXPECT_THROW(lw.check(), ArgumentError);
    lw.speedMin = 0.1;
    lw.speedSlope = -1;
    EXPECT_THROW(lw.check(), ArgumentError);
    lw.speedSlope = 0;
    lw.linearTdSpeed = true;
    EXPECT_THROW(lw.check(), ArgumentError);  // it would silently use the start's speed
    lw.speedSlope = 20;
    EXPECT_NO_THROW(lw.check());
}

TEST(Loss, CausalityWeightsLongTimesDown)
{
    Problem p;
    LossWeights lw;
    LossWorkspace<double> work;
    lw.causality = 0;
    const LossTerms plain =
        evaluateLoss(p.net, p.batch, TrainingMode::Full, lw, work, static_cast<Vd*>(nullptr));
    lw.causality = 2;
    const LossTerms weighted =
        evaluateLoss(p.net, p.batch, TrainingMode::Full, lw, work, static_cast<Vd*>(nullptr));
    EXPECT_EQ(plain.eikonal, weighted.eikonal);  // terms are reported unweighted
    EXPECT_LT(weighted.total, plain.total);
    EXPECT_THROW(parseTrainingMode("physics"), ArgumentError);
    EXPECT_EQ(parseTrainingMode("pde"), TrainingMode::Pde);
}
