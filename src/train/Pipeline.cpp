#include "ompl_hnt/train/Pipeline.h"

#include <chrono>

#include "ompl_hnt/train/Evaluation.h"
#include "ompl_hnt/util/Progress.h"

namespace ompl_hnt
{
    TrainedField trainTimeField(const std::shared_ptr<const Scene>& scene, PipelineOptions o)
    {
        o.trainer.check();
        const auto speed = std::make_shared<const SpeedField>(scene);
        o.roadmap.seed = o.pairs.seed = o.architecture.seed = o.trainer.seed;
        o.architecture.dimension = static_cast<std::uint32_t>(scene->dimension());
        TrainedField out;
        {
            Progress progress("roadmap", o.roadmap.maxNodes, o.progress && Progress::stderrIsTerminal());
            out.roadmap = SphereRoadmap::build(speed, o.roadmap, &progress);
        }
        std::shared_ptr<PairDataset> data;
        {
            const auto start = std::chrono::steady_clock::now();
            Progress progress("pairs", o.pairs.pairs, o.progress && Progress::stderrIsTerminal());
            data = std::make_shared<PairDataset>(PairGenerator(out.roadmap).generate(o.pairs, &progress));
            out.pairSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
        nn::TimeNetwork<float> net(o.architecture);
        const Trainer trainer(data, Normalisation::of(scene->bounds()), o.trainer);
        {
            const std::size_t steps =
                o.trainer.epochs * ((data->size() + o.trainer.batch - 1) / o.trainer.batch);
            Progress progress("train (" + toString(o.trainer.mode) + ")", steps,
                              o.progress && Progress::stderrIsTerminal());
            auto validate = [&](const TrainingReport& r)
            {
                if (!o.validateEvery || r.epochs % o.validateEvery)
                    return;
                const TimeField current(
                    TimeFieldModel::fromNetwork(net, scene->bounds(), speed->dMin(), speed->dMax()));
                const FieldAccuracy a = evaluateField(current, *speed, o.validationPairs, 10).all;
                out.validation.push_back({r.epochs, a.medianRelativeError, a.directionAgreement});
            };
            out.report = trainer.train(net, &progress, validate);
        }
        out.model = TimeFieldModel::fromNetwork(net, scene->bounds(), speed->dMin(), speed->dMax());
        out.model.scene = scene->name();
        out.model.mode = toString(o.trainer.mode);
        out.model.pairs = out.pairs = data->size();
        out.model.epochs = out.report.epochs;
        out.model.trainSeconds = out.report.seconds;
        return out;
    }
}  // namespace ompl_hnt
