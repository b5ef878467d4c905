#include "ompl_hnt/train/Trainer.h"

#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/Progress.h"
#include "ompl_hnt/util/Random.h"

namespace ompl_hnt
{
    namespace
    {
        // Each thread's share of a batch goes through the network in pieces of this many pairs: a piece's
        // layer arrays (under a megabyte) stay in the core's cache, where a thousand pairs' do not. The
        // gradient is the same sum, added in another order.
        constexpr std::size_t kPiece = 100;

        void addScaled(LossTerms& to, const LossTerms& from, double share)
        {
            to.total += from.total * share;
            to.eikonal += from.eikonal * share;
            to.td += from.td * share;
            to.normal += from.normal * share;
            to.roadmap += from.roadmap * share;
        }
    }  // namespace

    void TrainerOptions::check() const
    {
        if (batch < 1 || epochs < 1)
            throw ArgumentError("trainer: batch and epochs must be at least 1");
        if (!(learningRate > 0) || !std::isfinite(learningRate))
            throw ArgumentError("trainer: the learning rate must be > 0, got " +
                                std::to_string(learningRate));
        if (!(finalRateShare > 0) || !(finalRateShare <= 1))
            throw ArgumentError("trainer: the final learning-rate share must be in (0, 1], got " +
                                std::to_string(finalRateShare));
        if (!(weightAverage >= 0) || !(weightAverage < 1))
            throw ArgumentError("trainer: the weight-average decay must be in [0, 1), got " +
                                std::to_string(weightAverage));
        if (!(boundsFirst >= 0) || !(boundsFirst < 1))
            throw ArgumentError("trainer: the bounds-first share of epochs must be in [0, 1)");
        if (!(weightDecay >= 0))
            throw ArgumentError("trainer: the weight decay must be >= 0, got " + std::to_string(weightDecay));
        if (!(timeBudget >= 0))
            throw ArgumentError("trainer: the time budget must be >= 0 seconds, got " +
                                std::to_string(timeBudget));
        if (!(divergenceFactor > 1))
            throw ArgumentError("trainer: the divergence factor must be > 1, got " +
                                std::to_string(divergenceFactor));
        if (threads < 0)
            throw ArgumentError("trainer: the thread count must be >= 0 (0: all), got " +
                                std::to_string(threads));
        weights.check();
    }

    Trainer::Trainer(std::shared_ptr<const PairDataset> data, Normalisation normalisation,
                     TrainerOptions options)
        : data_(std::move(data)), norm_(std::move(normalisation)), options_(options)
    {
        options_.check();
        if (!data_ || data_->size() == 0)
            throw ArgumentError("trainer: the dataset has 0 pairs");
        data_->check();
        if (static_cast<std::size_t>(norm_.centre.size()) != data_->dimension() || !(norm_.scale > 0))
            throw ArgumentError("trainer: normalisation does not match the dataset's dimension");
    }

    void Trainer::fill(const std::vector<std::uint32_t>& order, std::size_t first, std::size_t count,
                       LossBatch<float>& b) const
    {
        const auto d = static_cast<Eigen::Index>(data_->dimension()), n = static_cast<Eigen::Index>(count);
        const Eigen::VectorXf centre = norm_.centre.cast<float>();
        const auto inv = static_cast<float>(1.0 / norm_.scale);
        for (nn::Matrix<float>* m : {&b.xs, &b.xg, &b.normalS, &b.normalG})
            m->resize(d, n);
        for (nn::Vector<float>* v : {&b.speedS, &b.speedG, &b.upper, &b.lower})
            v->resize(n);
        auto unit = [](const auto& g) {
            return g.norm() > 0 ? Eigen::VectorXf(g.normalized())
                                : Eigen::VectorXf(Eigen::VectorXf::Zero(g.size()));
        };
        for (Eigen::Index j = 0; j < n; ++j)
        {
            const Eigen::Index i = order[first + static_cast<std::size_t>(j)];
            b.xs.col(j) = (data_->start.col(i) - centre) * inv;
            b.xg.col(j) = (data_->goal.col(i) - centre) * inv;
            b.speedS[j] = data_->speedStart[i];
            b.speedG[j] = data_->speedGoal[i];
            b.normalS.col(j) = unit(data_->gradientStart.col(i));
            b.normalG.col(j) = unit(data_->gradientGoal.col(i));
            b.upper[j] = data_->upper[i] * inv;
            b.lower[j] = data_->lower[i] * inv;
        }
    }

    TrainingReport Trainer::train(nn::TimeNetwork<float>& net, Progress* progress,
                                  const std::function<void(const TrainingReport&)>& onEpoch) const
    {
        if (net.architecture().dimension != data_->dimension())
            throw ArgumentError("trainer: network dimension " + std::to_string(net.architecture().dimension) +
                                " differs from the dataset's " + std::to_string(data_->dimension()));
        auto start = std::chrono::steady_clock::now();
        const int threads = options_.threads > 0 ? options_.threads : omp_get_max_threads();
        const std::size_t n = data_->size(), batch = std::min(options_.batch, n);
        const std::size_t perEpoch = (n + batch - 1) / batch, total = perEpoch * options_.epochs;

        using V = nn::Vector<float>;
        V& p = net.parameters();
        V m = V::Zero(p.size()), v = V::Zero(p.size()), lastGood = p, average = p;
        V decay(p.size());
        for (Eigen::Index i = 0; i < p.size(); ++i)
            decay[i] = net.decayMask()[static_cast<std::size_t>(i)] ? 1.0f : 0.0f;
        std::vector<LossWorkspace<float>> work(static_cast<std::size_t>(threads));
        std::vector<LossBatch<float>> parts(static_cast<std::size_t>(threads));
        std::vector<V> grads(static_cast<std::size_t>(threads));
        std::vector<LossTerms> partTerms(static_cast<std::size_t>(threads));

        std::vector<std::uint32_t> order(n);
        std::iota(order.begin(), order.end(), 0u);
        SplitMix64 rng(options_.seed);
        TrainingReport report;
        report.stopReason = "epochs";
        double running = -1, lrScale = 1;
        int consecutive = 0;    // rollbacks since the last update that held
        bool restored = false;  // the current weights are restored ones: accepting them proves nothing
        std::size_t t = 0;
        bool stop = false;
        const auto boundsEpochs =
            static_cast<std::size_t>(options_.boundsFirst * static_cast<double>(options_.epochs));
        for (std::size_t epoch = 0; epoch < options_.epochs && !stop; ++epoch)
        {
            const TrainingMode mode = epoch < boundsEpochs ? TrainingMode::Roadmap : options_.mode;
            if (epoch == boundsEpochs && epoch > 0)
                running = -1;  // the physics terms join: the loss is a new quantity
            for (std::size_t i = n; i > 1; --i)
                std::swap(order[i - 1],
                          order[static_cast<std::size_t>(rng.uniform() * static_cast<double>(i))]);
            for (std::size_t first = 0; first < n && !stop; first += batch)
            {
                const std::size_t count = std::min(batch, n - first);
                const std::size_t chunk =
                    (count + static_cast<std::size_t>(threads) - 1) / static_cast<std::size_t>(threads);
#pragma omp parallel for num_threads(threads) schedule(static, 1)
                for (int k = 0; k < threads; ++k)
                {
                    // With one thread the region is inactive and Eigen would thread each product itself:
                    // 8x slower per step when another process holds a core (spinning on its barriers).
                    omp_set_num_threads(1);
                    const auto kk = static_cast<std::size_t>(k);
                    const std::size_t from = first + kk * chunk,
                                      size = std::min(chunk, first + count - std::min(from, first + count));
                    grads[kk].setZero(p.size());
                    partTerms[kk] = {};
                    if (size == 0)
                        continue;
                    for (std::size_t at = 0; at < size; at += kPiece)
                    {
                        const std::size_t piece = std::min(kPiece, size - at);
                        fill(order, from + at, piece, parts[kk]);
                        const double share = static_cast<double>(piece) / static_cast<double>(count);
                        addScaled(
                            partTerms[kk],
                            evaluateLoss(net, parts[kk], mode, options_.weights, work[kk], &grads[kk], share),
                            share);
                    }
                }
                LossTerms terms;
                for (int k = 1; k < threads; ++k)
                    grads[0] += grads[static_cast<std::size_t>(k)];
                for (const LossTerms& part : partTerms)
                    addScaled(terms, part, 1);
                if (!std::isfinite(terms.total) || !grads[0].allFinite() ||
                    (running > 0 && terms.total > options_.divergenceFactor * running))
                {
                    p = lastGood;
                    restored = true;
                    lrScale *= 0.5;
                    ++report.rollbacks;
                    if (++consecutive >= 3)
                    {
                        report.stopReason = "diverged";
                        stop = true;
                    }
                    continue;
                }
                if (!restored)
                    consecutive = 0;
                restored = false;
                running = running < 0 ? terms.total : 0.95 * running + 0.05 * terms.total;
                lastGood = p;
                ++t;
                const double progressShare = static_cast<double>(t) / static_cast<double>(total),
                             end = options_.finalRateShare;
                const auto lr = static_cast<float>(
                    options_.learningRate * lrScale *
                    (end + (1 - end) * 0.5 * (1 + std::cos(3.141592653589793 * progressShare))));
                constexpr float b1 = 0.9f, b2 = 0.999f, eps = 1e-8f;
                const V& g = grads[0];
                m = b1 * m + (1 - b1) * g;
                v = b2 * v + (1 - b2) * g.cwiseProduct(g);
                const float c1 = 1 - std::pow(b1, static_cast<float>(t)),
                            c2 = 1 - std::pow(b2, static_cast<float>(t));
                p.array() -= lr * ((m.array() / c1) / ((v.array() / c2).sqrt() + eps) +
                                   static_cast<float>(options_.weightDecay) * decay.array() * p.array());
                if (options_.weightAverage > 0)
                {
                    // The warm-up keeps the random initial weights from lingering in the average.
                    const auto keep = static_cast<float>(
                        std::min(options_.weightAverage,
                                 (1.0 + static_cast<double>(t)) / (10.0 + static_cast<double>(t))));
                    average = keep * average + (1 - keep) * p;
                }
                report.steps = t;
                report.lastTerms = terms;
                report.finalLoss = terms.total;
                report.seconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                if (progress)
                {
                    char status[160];
                    std::snprintf(status, sizeof status, " loss %.4g (E %.3g TD %.3g N %.3g R %.3g)",
                                  terms.total, terms.eikonal, terms.td, terms.normal, terms.roadmap);
                    progress->setStatus(status);
                    progress->add();
                }
                if (options_.timeBudget > 0 && report.seconds >= options_.timeBudget)
                {
                    report.stopReason = "time budget";
                    stop = true;
                }
                else if (options_.stop && options_.stop())
                {
                    report.stopReason = "stopped";
                    stop = true;
                }
            }
            report.epochs = epoch + 1;
            if (onEpoch)
            {
                // The callback's time (validation, say) is not training time.
                const auto before = std::chrono::steady_clock::now();
                onEpoch(report);
                start += std::chrono::steady_clock::now() - before;
            }
        }
        if (options_.weightAverage > 0 && t > 0)
            p = average;
        report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        report.stepMilliseconds =
            report.steps ? 1000.0 * report.seconds / static_cast<double>(report.steps) : 0.0;
        return report;
    }
}  // namespace ompl_hnt
