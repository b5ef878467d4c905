#include "Mppi.h"

#include <cmath>

namespace ompl_hnt
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();

        /** \brief Scales \e v down to at most \e length. */
        Eigen::VectorXd clipped(const Eigen::VectorXd& v, double length)
        {
            const double n = v.norm();
            return n > length ? Eigen::VectorXd(v * (length / n)) : v;
        }
    }  // namespace

    Front::Front(const Eigen::VectorXd& start, std::size_t horizon, SplitMix64 rng)
        : x(start), path{start}, mean(Eigen::MatrixXd::Zero(start.size(), horizon)), random(rng)
    {
    }

    void Front::reset()
    {
        mean.setZero();
        best = kInf;
        sinceBetter = 0;
    }

    void Front::moveTo(const Eigen::VectorXd& q)
    {
        x = q;
        path.push_back(q);
    }

    std::size_t RolloutBatch::add(const Eigen::VectorXd& from, const Eigen::VectorXd& to)
    {
        a.push_back(from);
        b.push_back(to);
        return a.size() - 1;
    }

    void RolloutBatch::evaluate(const TimeField& field, bool withGradients)
    {
        if (a.empty())
            return;
        const Eigen::Index d = a.front().size(), n = static_cast<Eigen::Index>(a.size());
        Eigen::MatrixXd A(d, n), B(d, n);
        for (Eigen::Index i = 0; i < n; ++i)
        {
            A.col(i) = a[static_cast<std::size_t>(i)];
            B.col(i) = b[static_cast<std::size_t>(i)];
        }
        field.timesAndGradients(A, B, times, withGradients ? &gradients : nullptr, nullptr);
    }

    void propose(Front& f, const Eigen::VectorXd& target, RolloutBatch& batch,
                 const InferenceContext& context, std::size_t& rejected)
    {
        const InferenceOptions& o = context.options;
        f.ball = context.clearance ? context.clearance(f.x) : 0.0;
        f.step = std::max(context.step, 0.5 * f.ball);
        const double step = f.step;
        const Eigen::Index d = f.x.size(), h = static_cast<Eigen::Index>(o.horizon);
        f.sequences.assign(o.samples, f.mean);
        f.free.assign(o.samples, false);
        const Eigen::VectorXd toward = clipped((target - f.x).normalized() * step, step);
        for (std::size_t k = 0; k < o.samples; ++k)
        {
            Eigen::MatrixXd& u = f.sequences[k];
            for (Eigen::Index t = 0; t < h; ++t)
            {
                if (k == 1)
                    u.col(t) = toward;
                else if (k > 1)
                    for (Eigen::Index i = 0; i < d; ++i)
                        u(i, t) += o.noise * step * f.random.normal();
                u.col(t) = clipped(u.col(t), step);
            }
        }
        f.offset = batch.a.size();
        for (std::size_t k = 0; k < o.samples; ++k)
        {
            Eigen::VectorXd p = f.x;
            bool free = true;
            for (Eigen::Index t = 0; t < h && free; ++t)
            {
                const Eigen::VectorXd q = p + f.sequences[k].col(t);
                free = context.certainlyValid(f.x, f.ball, p, q);
                p = q;
            }
            f.free[k] = free;
            rejected += !free;
            batch.add(free ? p : f.x, target);  // a placeholder keeps offsets simple
        }
    }

    namespace
    {
        /** The lowest end time among the front's free rollouts and which rollout has it (+inf: none free). */
        std::pair<double, std::size_t> lowestFreeTime(const Front& f, const RolloutBatch& batch)
        {
            double lowest = kInf;
            std::size_t best = 0;
            for (std::size_t k = 0; k < f.free.size(); ++k)
            {
                const double c = batch.times[static_cast<Eigen::Index>(f.offset + k)];
                if (f.free[k] && c < lowest)
                {
                    lowest = c;
                    best = k;
                }
            }
            return {lowest, best};
        }

        /** The free rollouts' softmax-weighted mean at temperature \e lambda around \e lowest. */
        Eigen::MatrixXd weightedPlan(const Front& f, const RolloutBatch& batch, double lowest, double lambda)
        {
            Eigen::MatrixXd plan = Eigen::MatrixXd::Zero(f.mean.rows(), f.mean.cols());
            double total = 0;
            for (std::size_t k = 0; k < f.free.size(); ++k)
                if (f.free[k])
                {
                    const double w =
                        std::exp(-(batch.times[static_cast<Eigen::Index>(f.offset + k)] - lowest) / lambda);
                    plan += w * f.sequences[k];
                    total += w;
                }
            return plan / total;
        }

        /** Counts the steps since T last improved (by 1e-3 of a step) and since it last progressed (by a
            quarter step). */
        void countProgress(Front& f, double lowest)
        {
            if (lowest < f.best - 1e-3 * f.step)
            {
                f.best = lowest;
                f.sinceBetter = 0;
            }
            else
                ++f.sinceBetter;
            if (lowest < f.progress - 0.25 * f.step)
            {
                f.progress = lowest;
                f.sinceProgress = 0;
            }
            else
                ++f.sinceProgress;
        }
    }  // namespace

    std::optional<Eigen::VectorXd> choose(Front& f, const RolloutBatch& batch,
                                          const InferenceContext& context,
                                          const std::function<bool(const Eigen::VectorXd&)>& acceptable)
    {
        const auto [lowest, best] = lowestFreeTime(f, batch);
        if (!std::isfinite(lowest))
        {
            f.reset();
            f.sinceBetter = context.options.patience;
            return std::nullopt;
        }
        Eigen::MatrixXd plan = weightedPlan(f, batch, lowest, context.options.temperature * f.step);
        countProgress(f, lowest);

        std::optional<Eigen::VectorXd> next;
        const Eigen::VectorXd blended = f.x + clipped(plan.col(0), f.step);
        if (context.certainlyValid(f.x, f.ball, f.x, blended) && acceptable(blended))
            next = blended;
        else
        {
            const Eigen::VectorXd direct = f.x + f.sequences[best].col(0);
            if (acceptable(direct))
            {
                next = direct;
                plan = f.sequences[best];
            }
        }
        const Eigen::Index h = plan.cols();
        f.mean.leftCols(h - 1) = plan.rightCols(h - 1);
        f.mean.col(h - 1) = plan.col(h - 1);
        return next;
    }

    std::optional<Eigen::VectorXd> descend(const Front& f, const RolloutBatch& batch,
                                           const InferenceContext& context, std::size_t& rejected)
    {
        const Eigen::VectorXd g = batch.gradients.col(static_cast<Eigen::Index>(f.offset));
        if (!(g.norm() > 0))
            return std::nullopt;
        const Eigen::VectorXd next = f.x - context.step * g.normalized();
        if (!context.valid(f.x, next))
        {
            ++rejected;
            return std::nullopt;
        }
        return next;
    }
}  // namespace ompl_hnt
