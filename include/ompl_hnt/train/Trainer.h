#pragma once

#include <functional>
#include <memory>
#include <string>

#include "ompl_hnt/geometry/Bounds.h"
#include "ompl_hnt/nn/TimeNetwork.h"
#include "ompl_hnt/roadmap/PairDataset.h"
#include "ompl_hnt/train/Loss.h"

namespace ompl_hnt
{
    class Progress;

    /** \brief The isotropic normalisation of a scene: x = (q - centre) / scale, scale = the longest side. */
    struct Normalisation
    {
        Eigen::VectorXd centre;
        double scale = 1.0;

        static Normalisation of(const Bounds& bounds) { return {bounds.center(), bounds.maxExtent()}; }
    };

    struct TrainerOptions
    {
        TrainingMode mode = TrainingMode::Full;
        LossWeights weights;
        std::size_t batch = 2000;
        /// Passes over the dataset: 100 = 10,000 steps of the default 200,000 pairs, about 4 minutes on 2
        /// cores (docs/RESULTS.md, "Costs"); more steps keep helping, slowly
        std::size_t epochs = 100;
        double learningRate = 1e-3;   ///< AdamW, cosine-decayed to learningRate * finalRateShare over the run
        double finalRateShare = 0.1;  ///< in (0, 1]: where the cosine schedule ends
        /// In [0, 1): the decay of an exponential moving average of the weights, which the network gets at
        /// the end instead of the last step's (Polyak averaging; 0: off)
        double weightAverage = 0;
        double weightDecay = 1e-4;
        double timeBudget = 0;        ///< seconds; 0 = none. Stops cleanly after the step that crosses it
        std::uint64_t seed = 1;       ///< batch order
        int threads = 0;              ///< 0 = all OpenMP threads
        double divergenceFactor = 5;  ///< a step whose loss exceeds this x the running mean is rolled back
        double boundsFirst = 0;       ///< share of the epochs trained on the roadmap bounds alone, first
        /// Asked after every step (null: never): true stops the run cleanly after that step, as the time
        /// budget does (an interrupt, a caller's own deadline)
        std::function<bool()> stop;

        /** \brief Throws ArgumentError on values that cannot train. */
        void check() const;
    };

    /** \brief What a training run did. */
    struct TrainingReport
    {
        std::size_t epochs = 0, steps = 0, rollbacks = 0;
        double seconds = 0, stepMilliseconds = 0, finalLoss = 0;
        LossTerms lastTerms;
        std::string stopReason;  ///< "epochs", "time budget", "stopped" (TrainerOptions::stop), "diverged"
    };

    /** \brief Mini-batch AdamW training of a TimeNetwork<float> on a PairDataset: epochs of shuffled
        batches, the batch split over threads (each with its own workspace, gradients summed), a cosine
        learning-rate schedule, and a divergence guard that restores the last good weights (and halves the
        learning rate) when the loss jumps or turns NaN; three rollbacks in a row end the run with the last
        good weights in place. Seeded: the same seed and one thread give the same weights. */
    class Trainer
    {
      public:
        /** \brief Throws ArgumentError on an empty dataset or a dimension that differs from the network's. */
        Trainer(std::shared_ptr<const PairDataset> data, Normalisation normalisation, TrainerOptions options);

        /** \brief Trains \e net in place. \e onEpoch (if set) sees each finished epoch's report so far; its
            time is left out of the report's seconds and the time budget. */
        TrainingReport train(nn::TimeNetwork<float>& net, Progress* progress = nullptr,
                             const std::function<void(const TrainingReport&)>& onEpoch = {}) const;

      private:
        void fill(const std::vector<std::uint32_t>& order, std::size_t first, std::size_t count,
                  LossBatch<float>& batch) const;

        std::shared_ptr<const PairDataset> data_;
        Normalisation norm_;
        TrainerOptions options_;
    };
}  // namespace ompl_hnt
