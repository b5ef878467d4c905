#pragma once

#include <functional>

#include <memory>
#include <vector>

#include "ompl_hnt/nn/TimeFieldModel.h"
#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/train/Trainer.h"

namespace ompl_hnt
{
    struct TrainedField;

    /** \brief Everything trainTimeField() does, with the library's defaults. The seeds of the roadmap, the
        pairs and the network follow \c trainer.seed. */
    struct PipelineOptions
    {
        SphereRoadmapOptions roadmap;
        PairOptions pairs;
        nn::Architecture architecture;  ///< its dimension is taken from the scene
        TrainerOptions trainer;
        bool progress =
            false;  ///< progress on stderr (roadmap, pairs, training): bars on a terminal, else lines
        /// Called after every epoch of the (main) network's training with its report so far; null: never.
        std::function<void(const TrainingReport&)> onEpoch;
        std::size_t validateEvery = 0;      ///< check the field against FMM every K epochs (0: never)
        std::size_t validationPairs = 200;  ///< pairs per check (the same ones each time, 10 goals)
        /// If > 0, a residual field: first a field on the roadmap bounds alone for this many epochs (the
        /// prior), then the chosen losses train a network that corrects it, T = T_prior e^y; the model file
        /// keeps both.
        std::size_t priorEpochs = 0;
        double priorSigma = 0;  ///< Fourier std-dev of the prior (0: the architecture's): smoother priors
        /// Called with the field so far, so that a model is usable long before training ends (guided
        /// inference plans as well on a field of 100 steps): first after kFirstCheckpointSteps steps of the
        /// (main) network's training, then every checkpointSeconds; null: never.
        std::function<void(const TrainedField&)> onCheckpoint;
        double checkpointSeconds = 60;
        /// A repair (trainTimeField() from an earlier training) fine-tunes the old network for this share of
        /// trainer.epochs (at least one), in (0, 1].
        double repairEpochShare = 0.1;
        /// A repair's share of the pairs' start nodes drawn where the edit is (PairOptions::focusShare over
        /// SphereRoadmap::editedNodes()), in [0, 1]
        double repairFocusShare = 0.1;
        static constexpr std::size_t kFirstCheckpointSteps = 100;
    };

    /** \brief One check of the field against FMM during training. */
    struct ValidationPoint
    {
        std::size_t epoch = 0;
        double medianRelativeError = 0, directionAgreement = 0;
    };

    /** \brief What trainTimeField() produced: the model (ready to save or to wrap in a TimeField), the
        roadmap it was trained with (the planner's guide) and the training report. */
    struct TrainedField
    {
        TimeFieldModel model;
        std::shared_ptr<const SphereRoadmap> roadmap;
        std::size_t pairs = 0;
        double pairSeconds =
            0;  ///< generating the pairs and their bounds (the roadmap's time is roadmap->stats())
        PairGenerator::FreeEnds freeEnds;  ///< how the free pairs' ends were drawn
        TrainingReport report;
        TrainingReport priorReport;  ///< the prior's training (empty unless priorEpochs > 0)
        std::vector<ValidationPoint> validation;
    };

    /** \brief The whole H-NTFields training pipeline on a scene: sphere roadmap, training pairs with their
        roadmap bounds, then the network. Throws ArgumentError on bad options (see the parts). */
    TrainedField trainTimeField(const std::shared_ptr<const Scene>& scene, PipelineOptions options);

    /** \brief trainTimeField() for an edited scene from \e from, a training in the scene before the edit (the
        same dimension and bounds; a loaded model and its roadmap will do): the roadmap repaired
        (SphereRoadmap::repair: what the edit did not touch kept), the pairs drawn again on it, and \e from's
        network fine-tuned for PipelineOptions::repairEpochShare of the epochs (its architecture and prior
       kept, options.architecture and priorEpochs not used). The model records the new scene: an ordinary
       model afterwards. When \e from was trained in this very scene (the same fingerprint), \e from itself is
       returned: nothing changed, nothing is retrained. Throws ArgumentError for other bounds or no roadmap.
     */
    TrainedField trainTimeField(const std::shared_ptr<const Scene>& scene, PipelineOptions options,
                                const TrainedField& from);
}  // namespace ompl_hnt
