#include "ompl_hnt/train/Pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/train/Evaluation.h"
#include "ompl_hnt/util/Progress.h"

namespace ompl_hnt
{
    namespace
    {
        /** trainTimeField(), afresh or (\e from) repairing an earlier training for an edited scene. */
        TrainedField runPipeline(const std::shared_ptr<const Scene>& scene, PipelineOptions o,
                                 const TrainedField* from);
    }  // namespace

    TrainedField trainTimeField(const std::shared_ptr<const Scene>& scene, PipelineOptions options)
    {
        return runPipeline(scene, std::move(options), nullptr);
    }

    TrainedField trainTimeField(const std::shared_ptr<const Scene>& scene, PipelineOptions options,
                                const TrainedField& from)
    {
        if (!from.roadmap)
            throw ArgumentError("pipeline: the training to start from has no roadmap");
        if (from.model.bounds.dimension() != scene->dimension() ||
            from.model.bounds.firstDifferingAxis(scene->bounds()) >= 0)
            throw ArgumentError(
                "pipeline: the model to start from was trained for other bounds than scene '" +
                scene->name() + "'s: a repair needs the same dimension and bounds");
        if (!(options.repairEpochShare > 0 && options.repairEpochShare <= 1))
            throw ArgumentError("pipeline: the repair's share of the epochs must be in (0, 1]");
        if (from.model.sceneFingerprint == scene->fingerprint())
            return from;  // nothing changed: nothing to repair
        return runPipeline(scene, std::move(options), &from);
    }

    namespace
    {
        TrainedField runPipeline(const std::shared_ptr<const Scene>& scene, PipelineOptions o,
                                 const TrainedField* from)
        {
            // The TD step's linear speed needs S*'s slope and clip in the trainer's normalised units, which
            // only the scene gives: set before the check, which refuses a linear speed without them.
            const auto speed = std::make_shared<const SpeedField>(scene);
            o.trainer.weights.speedSlope = Normalisation::of(scene->bounds()).scale / speed->dMax();
            o.trainer.weights.speedMin = speed->dMin() / speed->dMax();
            o.trainer.check();
            if (!(o.priorSigma >= 0) || !std::isfinite(o.priorSigma))
                throw ArgumentError(
                    "pipeline: the prior's Fourier sigma must be finite and >= 0 (0: the network's)");
            o.roadmap.seed = o.pairs.seed = o.architecture.seed = o.trainer.seed;
            o.architecture.dimension = static_cast<std::uint32_t>(scene->dimension());
            o.architecture.check();  // before the roadmap and pairs are built for a network that cannot be
            TrainedField out;
            {
                Progress progress("roadmap", o.roadmap.maxNodes, o.progress);
                out.roadmap = from ? SphereRoadmap::repair(*from->roadmap, speed, o.roadmap, &progress)
                                   : SphereRoadmap::build(speed, o.roadmap, &progress);
            }
            std::shared_ptr<PairDataset> data;
            {
                const auto start = std::chrono::steady_clock::now();
                Progress progress("pairs", o.pairs.pairs, o.progress);
                if (from)  // most pairs where the field must change, the rest keeping it elsewhere
                {
                    o.pairs.focusNodes = out.roadmap->editedNodes();
                    o.pairs.focusShare = o.repairFocusShare;
                }
                const PairGenerator generator(out.roadmap);
                out.freeEnds = generator.freeEnds(o.pairs);
                data = std::make_shared<PairDataset>(generator.generate(o.pairs, &progress));
                out.pairSeconds =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            }
            out.pairs = data->size();
            // The model of a network, as the final one is saved.
            auto modelOf = [&](const nn::TimeNetwork<float>& net, const TrainingReport& report)
            {
                TimeFieldModel m =
                    TimeFieldModel::fromNetwork(net, scene->bounds(), speed->dMin(), speed->dMax());
                m.scene = scene->name();
                m.sceneFingerprint = scene->fingerprint();
                m.mode = toString(o.trainer.mode);
                m.pairs = out.pairs;
                m.epochs = report.epochs;
                m.trainSeconds = report.seconds + out.priorReport.seconds;
                return m;
            };
            // One training run with its progress bar; validation and checkpoints (when asked) only for the
            // final network.
            auto train = [&](nn::TimeNetwork<float>& net, const TrainerOptions& options, bool final)
            {
                const Trainer trainer(data, Normalisation::of(scene->bounds()), options);
                const std::size_t steps =
                    options.epochs * ((data->size() + options.batch - 1) / options.batch);
                Progress progress("train (" + toString(options.mode) + ")", steps, o.progress);
                double lastCheckpoint = -1;  // the training's seconds at the last checkpoint (-1: none yet)
                auto onEpoch = [&](const TrainingReport& r)
                {
                    if (!final)
                        return;
                    if (o.onEpoch)
                        o.onEpoch(r);
                    if (o.validateEvery && r.epochs % o.validateEvery == 0)
                    {
                        const TimeField current(modelOf(net, r));
                        const FieldAccuracy a = evaluateField(current, *speed, o.validationPairs, 10).all;
                        out.validation.push_back({r.epochs, a.medianRelativeError, a.directionAgreement});
                    }
                    const bool due = lastCheckpoint < 0 ? r.steps >= PipelineOptions::kFirstCheckpointSteps
                                                        : r.seconds - lastCheckpoint >= o.checkpointSeconds;
                    if (o.onCheckpoint && due && r.steps < steps)  // the end is the caller's to save
                    {
                        TrainedField sofar = out;
                        sofar.report = r;
                        sofar.model = modelOf(net, r);
                        o.onCheckpoint(sofar);
                        lastCheckpoint = r.seconds;
                    }
                };
                return trainer.train(net, &progress, onEpoch);
            };
            if (from)
            {
                // The old weights fine-tuned: most of the field stays right after a local edit.
                nn::TimeNetwork<float> net = from->model.network();
                TrainerOptions tuning = o.trainer;
                tuning.epochs = std::max<std::size_t>(
                    1, static_cast<std::size_t>(
                           std::lround(o.repairEpochShare * static_cast<double>(o.trainer.epochs))));
                out.report = train(net, tuning, true);
                out.model = modelOf(net, out.report);
                return out;
            }
            nn::Architecture architecture = o.architecture;
            std::shared_ptr<const nn::TimeNetwork<float>> prior;
            if (o.priorEpochs > 0)
            {
                TrainerOptions bounds = o.trainer;
                bounds.mode = TrainingMode::Roadmap;
                bounds.epochs = o.priorEpochs;
                bounds.boundsFirst = 0;
                nn::Architecture priorArchitecture = o.architecture;
                if (o.priorSigma > 0)
                    priorArchitecture.fourierSigma = o.priorSigma;
                nn::TimeNetwork<float> priorNet(priorArchitecture);
                out.priorReport = train(priorNet, bounds, false);
                prior = std::make_shared<const nn::TimeNetwork<float>>(std::move(priorNet));
                architecture.output = nn::OutputForm::Exponential;
                ++architecture.seed;  // other Fourier features than the prior's
            }
            nn::TimeNetwork<float> net =
                prior ? nn::TimeNetwork<float>(architecture, prior) : nn::TimeNetwork<float>(architecture);
            out.report = train(net, o.trainer, true);
            out.model = modelOf(net, out.report);
            return out;
        }
    }  // namespace
}  // namespace ompl_hnt
