#include "ompl_hnt/train/Loss.h"

#include <algorithm>
#include <cmath>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    std::string toString(TrainingMode mode)
    {
        switch (mode)
        {
            case TrainingMode::Full:
                return "full";
            case TrainingMode::Pde:
                return "pde";
            case TrainingMode::Roadmap:
                return "roadmap";
            case TrainingMode::Eikonal:
                return "eikonal";
        }
        return "?";
    }

    TrainingMode parseTrainingMode(const std::string& name)
    {
        for (TrainingMode m :
             {TrainingMode::Full, TrainingMode::Pde, TrainingMode::Roadmap, TrainingMode::Eikonal})
            if (toString(m) == name)
                return m;
        throw ArgumentError("unknown training mode '" + name + "' (full, pde, roadmap, eikonal)");
    }

    void LossWeights::check() const
    {
        for (const double w : {eikonal, td, normal, roadmap, causality})
            if (!(w >= 0) || !std::isfinite(w))
                throw ArgumentError("loss weights must be finite and >= 0, got " + std::to_string(w));
        if (!(tdStep > 0) || !std::isfinite(tdStep))
            throw ArgumentError("the TD step must be finite and > 0, got " + std::to_string(tdStep));
        if (!(speedSlope >= 0) || !std::isfinite(speedSlope) || !(speedMin >= 0) || !(speedMin < 1))
            throw ArgumentError("the speed's slope must be finite and >= 0 and its minimum in [0, 1)");
        // Without a slope the linear speed would silently be the start's (trainTimeField sets it).
        if (linearTdSpeed && !(speedSlope > 0))
            throw ArgumentError("a linear TD speed needs the speed's slope (1 / d_max in normalised units)");
    }

    namespace
    {
        struct Active
        {
            bool eikonal, td, normal, roadmap;
        };

        Active activeTerms(TrainingMode mode)
        {
            switch (mode)
            {
                case TrainingMode::Full:
                    return {true, true, true, true};
                case TrainingMode::Pde:
                    return {true, true, true, false};
                case TrainingMode::Roadmap:
                    return {false, false, false, true};
                case TrainingMode::Eikonal:
                    return {true, false, false, false};
            }
            return {};
        }
    }  // namespace

    template <typename S>
    LossTerms evaluateLoss(const nn::TimeNetwork<S>& net, const LossBatch<S>& b, TrainingMode mode,
                           const LossWeights& lw, LossWorkspace<S>& work, nn::Vector<S>* grad, double scale)
    {
        using M = nn::Matrix<S>;
        using V = nn::Vector<S>;
        const Active on = activeTerms(mode);
        const Eigen::Index B = b.xs.cols(), d = b.xs.rows();
        V T;
        M gs, gg;
        net.forward(b.xs, b.xg, work.main, T, &gs, &gg);

        // TD targets: one step of each end down its own gradient, values only.
        V dt, targetG, targetS, stepTimeG, stepTimeS;
        if (on.td)
        {
            dt = ((b.xs - b.xg).colwise().norm().transpose() * S(0.5)).cwiseMin(S(lw.tdStep));
            auto step = [&](const M& g)
            {
                const V norm = g.colwise().norm().transpose().cwiseMax(S(1e-12));
                return M(-g * (dt.cwiseQuotient(norm)).asDiagonal());
            };
            // How long each step takes, from its start's speed or from the speed taken linear along it.
            auto stepTime = [&](const M& move, const V& speed, const M& normal)
            {
                V t = dt.cwiseQuotient(speed);
                if (lw.linearTdSpeed)
                    for (Eigen::Index i = 0; i < t.size(); ++i)
                    {
                        const S end = std::clamp(speed[i] + S(lw.speedSlope) * normal.col(i).dot(move.col(i)),
                                                 S(lw.speedMin), S(1));
                        t[i] = linearSpeedTime(dt[i], speed[i], std::max(end, S(1e-6)));
                    }
                return t;
            };
            const M moveG = step(gg), moveS = step(gs);
            stepTimeG = stepTime(moveG, b.speedG, b.normalG);
            stepTimeS = stepTime(moveS, b.speedS, b.normalS);
            net.forwardAgainst(work.main, true, M(b.xg + moveG), work.shifted, targetG);
            net.forwardAgainst(work.main, false, M(b.xs + moveS), work.shifted, targetS);
        }

        LossTerms terms;
        V dT = V::Zero(B);
        M dgs = M::Zero(d, B), dgg = M::Zero(d, B);
        const S inv = S(1) / static_cast<S>(B);
        for (Eigen::Index i = 0; i < B; ++i)
        {
            const S weight = std::exp(-S(lw.causality) * T[i]);  // causality: small times first
            double e = 0, td = 0, n = 0, r = 0;
            S dTi = 0;
            auto ends = [&](auto&& f)
            {
                f(gs.col(i), dgs.col(i), b.speedS[i], b.normalS.col(i));
                f(gg.col(i), dgg.col(i), b.speedG[i], b.normalG.col(i));
            };
            if (on.eikonal)
                ends(
                    [&](auto g, auto dg, S speed, auto)
                    {
                        const S norm = std::max(g.norm(), S(1e-12));
                        const S root = std::sqrt(speed * norm);  // sqrt(x)
                        // de/d|g| = S* de/dx, and de/dx = (1 - 1/x) / (2 sqrt x) or (sqrt x - 1) / sqrt x
                        S slope;
                        if (lw.symmetricEikonal)
                        {
                            e += root + 1 / root - 2;
                            slope = speed * (1 - 1 / (root * root)) / (2 * root);
                        }
                        else
                        {
                            e += (root - 1) * (root - 1);
                            slope = speed * (root - 1) / root;
                        }
                        dg += (S(lw.eikonal) * weight * inv * slope / norm) * g;
                    });
            if (on.normal)
                ends(
                    [&](auto g, auto dg, S speed, auto normal)
                    {
                        if (normal.squaredNorm() == 0)
                            return;
                        const auto v = (speed * g + normal).eval();
                        n += (1 - speed) * v.squaredNorm();
                        dg += (S(lw.normal) * weight * inv * 2 * (1 - speed) * speed) * v;
                    });
            if (on.td)
            {
                const S rg = T[i] - stepTimeG[i] - targetG[i];
                const S rs = T[i] - stepTimeS[i] - targetS[i];
                td = rg * rg + rs * rs;
                dTi += S(lw.td) * 2 * (rg + rs);
            }
            if (on.roadmap)
            {
                if (T[i] > b.upper[i])
                {
                    r += T[i] - b.upper[i];
                    dTi += S(lw.roadmap);
                }
                if (T[i] < b.lower[i])
                {
                    r += b.lower[i] - T[i];
                    dTi -= S(lw.roadmap);
                }
            }
            dT[i] = dTi * weight * inv;
            terms.eikonal += e / B;
            terms.td += td / B;
            terms.normal += n / B;
            terms.roadmap += r / B;
            terms.total += weight * (lw.eikonal * e + lw.td * td + lw.normal * n + lw.roadmap * r) / B;
        }
        if (grad)
        {
            const S s = static_cast<S>(scale);
            dT *= s;
            dgs *= s;
            dgg *= s;
            net.backward(dT, dgs, dgg, work.main, *grad);
        }
        return terms;
    }

    template LossTerms evaluateLoss<float>(const nn::TimeNetwork<float>&, const LossBatch<float>&,
                                           TrainingMode, const LossWeights&, LossWorkspace<float>&,
                                           nn::Vector<float>*, double);
    template LossTerms evaluateLoss<double>(const nn::TimeNetwork<double>&, const LossBatch<double>&,
                                            TrainingMode, const LossWeights&, LossWorkspace<double>&,
                                            nn::Vector<double>*, double);
}  // namespace ompl_hnt
