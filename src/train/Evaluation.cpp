#include "ompl_hnt/train/Evaluation.h"

#include <algorithm>
#include <cmath>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/FastMarching.h"
#include "ompl_hnt/scene/FreeStateSampler.h"
#include "ompl_hnt/util/Statistics.h"

namespace ompl_hnt
{
    namespace
    {
        struct Sample
        {
            double relative, signedError, gradientRatio;
            bool agrees, lineAgrees, far;
        };

        FieldAccuracy summarise(const std::vector<Sample>& samples, int which)
        {
            std::vector<double> rel, sgn, ratio;
            std::size_t agree = 0, lineAgree = 0;
            for (const Sample& s : samples)
                if (which < 0 || s.far == (which == 1))
                {
                    rel.push_back(s.relative);
                    sgn.push_back(s.signedError);
                    ratio.push_back(s.gradientRatio);
                    agree += s.agrees;
                    lineAgree += s.lineAgrees;
                }
            FieldAccuracy a;
            a.pairs = rel.size();
            a.medianRelativeError = quantile(rel, 0.5);
            a.p90RelativeError = quantile(rel, 0.9);
            a.medianSignedError = quantile(sgn, 0.5);
            auto share = [&](std::size_t k)
            { return rel.empty() ? 0.0 : static_cast<double>(k) / static_cast<double>(rel.size()); };
            a.directionAgreement = share(agree);
            a.straightLineAgreement = share(lineAgree);
            a.medianGradientRatio = quantile(ratio, 0.5);
            return a;
        }
    }  // namespace

    TimePredictor fastMarchingPredictor(const FastMarching& fm)
    {
        return [&fm](const Eigen::MatrixXd& starts, const Eigen::VectorXd& goal, Eigen::VectorXd& T,
                     Eigen::MatrixXd& grad)
        {
            const TimeGrid times = *fm.solve(goal);
            T.resize(starts.cols());
            grad.resize(starts.rows(), starts.cols());
            for (Eigen::Index k = 0; k < starts.cols(); ++k)
            {
                T[k] = times.time(starts.col(k));
                grad.col(k) = times.gradient(starts.col(k));
            }
        };
    }

    FieldEvaluation evaluateField(const TimeField& field, const SpeedField& speed, std::size_t pairs,
                                  std::size_t goals, std::uint64_t seed)
    {
        const Scene& scene = speed.scene();
        const Bounds& fb = field.model().bounds;
        if (fb.dimension() != scene.dimension() || !fb.lo().isApprox(scene.bounds().lo()) ||
            !fb.hi().isApprox(scene.bounds().hi()))
            throw ArgumentError("the model was trained for other bounds than scene '" + scene.name() + "'");
        return evaluatePredictor(
            [&](const Eigen::MatrixXd& starts, const Eigen::VectorXd& goal, Eigen::VectorXd& T,
                Eigen::MatrixXd& grad)
            { field.timesAndGradients(starts, goal.replicate(1, starts.cols()), T, &grad, nullptr); },
            speed, pairs, goals, seed);
    }

    FieldEvaluation evaluatePredictor(const TimePredictor& predict, const SpeedField& speed,
                                      std::size_t pairs, std::size_t goals, std::uint64_t seed)
    {
        const Scene& scene = speed.scene();
        if (pairs == 0 || goals == 0)
            throw ArgumentError("evaluation needs at least one pair and one goal");
        goals = std::min(goals, pairs);
        const FastMarching fm(speed, defaultFmmResolution(scene));
        FreeStateSampler sampler(speed.scenePtr(), seed, speed.dMin());
        std::vector<Sample> samples;
        for (std::size_t g = 0; g < goals; ++g)
        {
            const Eigen::VectorXd goal = sampler.sample();
            const TimeGrid truth = *fm.solve(goal);
            const std::size_t count = pairs / goals + (g < pairs % goals);
            Eigen::MatrixXd starts(static_cast<Eigen::Index>(scene.dimension()),
                                   static_cast<Eigen::Index>(count));
            for (std::size_t k = 0; k < count;)
            {
                const Eigen::VectorXd s = sampler.sample();
                if (std::isfinite(truth.time(s)) && truth.time(s) > 0)
                    starts.col(static_cast<Eigen::Index>(k++)) = s;
            }
            Eigen::VectorXd T;
            Eigen::MatrixXd grad;
            predict(starts, goal, T, grad);
            if (T.size() != starts.cols() || grad.rows() != starts.rows() || grad.cols() != starts.cols())
                throw ArgumentError("evaluation: the predictor returned other shapes than its starts'");
            for (Eigen::Index k = 0; k < starts.cols(); ++k)
            {
                const double t = truth.time(starts.col(k));
                const Eigen::VectorXd g = truth.gradient(starts.col(k));
                auto cosine = [&](const Eigen::VectorXd& v)
                { return v.dot(g) / std::max(1e-300, v.norm() * g.norm()); };
                const Eigen::VectorXd line = starts.col(k) - goal;
                samples.push_back({std::abs(T[k] - t) / t, (T[k] - t) / t,
                                   speed.speed(starts.col(k)) * grad.col(k).norm(), cosine(grad.col(k)) > 0.9,
                                   cosine(line) > 0.9, t >= 1.5 * line.norm()});
            }
        }
        return {summarise(samples, -1), summarise(samples, 0), summarise(samples, 1)};
    }
}  // namespace ompl_hnt
