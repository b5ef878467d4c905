#include <cstdio>
#include <iostream>

#include "Cli.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/SceneLoader.h"
#include "ompl_hnt/nn/TimeFieldModel.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/roadmap/PairGenerator.h"
#include "ompl_hnt/train/Trainer.h"
#include "ompl_hnt/util/Progress.h"

namespace ompl_hnt::cli
{
    namespace
    {
        struct TrainOptions
        {
            std::string scene, out, mode = "full", weighting = "uniform", output = "sigmoid";
            std::size_t pairs = 50000, nodes = 5000;
            TrainerOptions trainer;
            nn::Architecture architecture;
            bool json = false;
        };

        void runTrain(TrainOptions o)
        {
            o.trainer.mode = parseTrainingMode(o.mode);
            o.trainer.check();
            const auto scene = loadScene(o.scene);
            const auto field = std::make_shared<const SpeedField>(scene);
            SphereRoadmapOptions ro;
            ro.maxNodes = o.nodes;
            ro.seed = o.trainer.seed;
            std::shared_ptr<const SphereRoadmap> roadmap;
            {
                Progress progress("roadmap", ro.maxNodes);
                roadmap = SphereRoadmap::build(field, ro, &progress);
            }
            PairOptions po;
            po.pairs = o.pairs;
            po.seed = o.trainer.seed;
            if (o.weighting != "uniform" && o.weighting != "volume")
                throw ArgumentError("--weighting must be uniform or volume, not '" + o.weighting + "'");
            po.weighting = o.weighting == "volume" ? NodeWeighting::Volume : NodeWeighting::Uniform;
            std::shared_ptr<PairDataset> data;
            {
                Progress progress("pairs", po.pairs);
                data = std::make_shared<PairDataset>(PairGenerator(roadmap).generate(po, &progress));
            }
            if (o.output != "exp" && o.output != "sigmoid")
                throw ArgumentError("--output must be exp or sigmoid, not '" + o.output + "'");
            o.architecture.output =
                o.output == "exp" ? nn::OutputForm::Exponential : nn::OutputForm::InverseSigmoid;
            o.architecture.dimension = static_cast<std::uint32_t>(scene->dimension());
            o.architecture.seed = o.trainer.seed;
            nn::TimeNetwork<float> net(o.architecture);
            const Trainer trainer(data, Normalisation::of(scene->bounds()), o.trainer);
            const std::size_t steps =
                o.trainer.epochs * ((data->size() + o.trainer.batch - 1) / o.trainer.batch);
            TrainingReport report;
            {
                Progress progress("train (" + o.mode + ")", steps);
                report = trainer.train(net, &progress);
            }
            TimeFieldModel model =
                TimeFieldModel::fromNetwork(net, scene->bounds(), field->dMin(), field->dMax());
            model.scene = scene->name();
            model.mode = o.mode;
            model.pairs = data->size();
            model.epochs = report.epochs;
            model.trainSeconds = report.seconds;
            model.save(o.out);
            roadmap->save(HNTFields::roadmapPathFor(o.out));
            if (report.stopReason == "diverged")
                std::fprintf(stderr,
                             "ompl-hnt: warning: training diverged after %zu steps; saved the last good "
                             "weights to %s\n",
                             report.steps, o.out.c_str());
            if (o.json)
            {
                const nlohmann::json out{{"mode", o.mode},
                                         {"pairs", data->size()},
                                         {"epochs", report.epochs},
                                         {"steps", report.steps},
                                         {"train_time_s", report.seconds},
                                         {"step_ms", report.stepMilliseconds},
                                         {"final_loss", report.finalLoss},
                                         {"final_terms",
                                          {{"eikonal", report.lastTerms.eikonal},
                                           {"td", report.lastTerms.td},
                                           {"normal", report.lastTerms.normal},
                                           {"roadmap", report.lastTerms.roadmap}}},
                                         {"stop_reason", report.stopReason},
                                         {"rollbacks", report.rollbacks},
                                         {"roadmap_nodes", roadmap->size()},
                                         {"parameters", net.parameters().size()},
                                         {"out", o.out},
                                         {"roadmap", HNTFields::roadmapPathFor(o.out)}};
                std::cout << out.dump(2) << "\n";
                return;
            }
            std::printf(
                "trained %s on %s: %zu pairs, %zu epochs (%zu steps, %s) in %.1f s, %.2f ms/step, "
                "final loss %.5g\nsaved %s and its roadmap %s\n",
                o.mode.c_str(), scene->name().c_str(), data->size(), report.epochs, report.steps,
                report.stopReason.c_str(), report.seconds, report.stepMilliseconds, report.finalLoss,
                o.out.c_str(), HNTFields::roadmapPathFor(o.out).c_str());
        }
    }  // namespace

    void addTrainCommand(CLI::App& app)
    {
        auto o = std::make_shared<TrainOptions>();
        CLI::App* cmd =
            app.add_subcommand("train", "Build the roadmap and pairs of a scene and train a time field");
        addSceneArgument(*cmd, o->scene);
        cmd->add_option("--out", o->out, "Model file to write (.hnt); its roadmap goes beside it (.hntr)")
            ->required();
        cmd->add_option("--mode", o->mode, "Losses: full, pde, roadmap or eikonal")->capture_default_str();
        cmd->add_option("--pairs", o->pairs, "Training pairs")
            ->capture_default_str()
            ->check(CLI::Range(1, 100000000));
        cmd->add_option("--weighting", o->weighting,
                        "Roadmap nodes for pairs: uniform, or volume (by sphere volume)")
            ->capture_default_str();
        cmd->add_option("--output", o->output, "Output form: exp (T = D e^y) or sigmoid (T = D / sigmoid(y))")
            ->capture_default_str();
        cmd->add_option("--nodes", o->nodes, "Roadmap node budget")
            ->capture_default_str()
            ->check(CLI::Range(1, 10000000));
        cmd->add_option("--epochs", o->trainer.epochs, "Passes over the pairs")
            ->capture_default_str()
            ->check(CLI::Range(1, 1000000));
        cmd->add_option("--batch", o->trainer.batch, "Mini-batch size")
            ->capture_default_str()
            ->check(CLI::Range(1, 1000000));
        cmd->add_option("--lr", o->trainer.learningRate, "AdamW learning rate")->capture_default_str();
        cmd->add_option("--time-budget", o->trainer.timeBudget, "Stop after this many seconds (0: none)")
            ->capture_default_str();
        cmd->add_option("--threads", o->trainer.threads, "Threads (0: all)")->capture_default_str();
        cmd->add_option("--seed", o->trainer.seed, "Seed of roadmap, pairs, weights and batches")
            ->capture_default_str();
        cmd->add_option("--width", o->architecture.frequencies, "Fourier frequencies (network width / 2)")
            ->capture_default_str();
        cmd->add_option("--blocks", o->architecture.blocks, "Gated residual blocks")->capture_default_str();
        cmd->add_option("--sigma", o->architecture.fourierSigma, "Std-dev of the Fourier frequencies")
            ->capture_default_str();
        cmd->add_flag("--json", o->json,
                      "Print JSON (keys: mode, pairs, epochs, train_time_s, step_ms, final_loss)");
        cmd->callback([o] { runTrain(*o); });
    }
}  // namespace ompl_hnt::cli
