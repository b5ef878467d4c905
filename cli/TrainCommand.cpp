#include <chrono>
#include <cstdio>
#include <iostream>
#include <tuple>

#include "Commands.h"
#include "CommonOptions.h"
#include "JsonOutput.h"
#include "Measures.h"
#include "NumberChecks.h"
#include "OutputFiles.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/train/ModelFiles.h"
#include "ompl_hnt/train/Pipeline.h"

namespace ompl_hnt::cli
{
    namespace
    {
        struct TrainOptions
        {
            std::string scene, out, from, mode = "full", weighting = "mixed", output = "sigmoid",
                                          eikonal = "paper", tdSpeed = "start";
            RobotArguments robot;
            std::string motionCheck = "exact";
            PipelineOptions pipeline;
            bool json = false;
            bool checkpoints = true;  // --no-checkpoints: write the model once, at the end
        };

        /** The training of model file \e from (and its roadmap) repaired for \e scene, an edit of its scene.
         */
        TrainedField repairFrom(const std::shared_ptr<const Scene>& scene, const PipelineOptions& p,
                                const std::string& from)
        {
            TrainedField old;
            old.model = TimeFieldModel::load(from);
            const auto speed = std::make_shared<const SpeedField>(scene);
            old.roadmap = SphereRoadmap::load(TimeFieldModel::roadmapPathFor(from), speed, true);
            const TrainedField repaired = trainTimeField(scene, p, old);
            if (old.model.sceneFingerprint == scene->fingerprint())
            {
                std::fprintf(stderr, "ompl-hnt: %s was trained in this scene: nothing changed, nothing retrained\n",
                             from.c_str());
                return repaired;
            }
            const auto& s = repaired.roadmap->stats();
            std::fprintf(
                stderr,
                "ompl-hnt: repaired %s for %s: roadmap %zu of %zu nodes kept (%zu dropped, %zu new), "
                "%zu edges kept (%zu dropped); the network fine-tuned for %zu epochs\n",
                from.c_str(), scene->name().c_str(), s.keptNodes, s.keptNodes + s.droppedNodes,
                s.droppedNodes, repaired.roadmap->size() - s.keptNodes, s.keptEdges, s.droppedEdges,
                repaired.report.epochs);
            return repaired;
        }

        void runTrain(TrainOptions o)
        {
            PipelineOptions& p = o.pipeline;
            p.trainer.mode = parseTrainingMode(o.mode);
            p.pairs.weighting = o.weighting == "volume"  ? NodeWeighting::Volume
                                : o.weighting == "mixed" ? NodeWeighting::Mixed
                                                         : NodeWeighting::Uniform;
            p.architecture.output =
                o.output == "exp" ? nn::OutputForm::Exponential : nn::OutputForm::InverseSigmoid;
            p.trainer.weights.symmetricEikonal = o.eikonal == "symmetric";
            p.trainer.weights.linearTdSpeed = o.tdSpeed == "linear";
            p.progress = true;
            const auto start = std::chrono::steady_clock::now();
            if (o.checkpoints)
                p.onCheckpoint = [&](const TrainedField& sofar)
                {
                    // Each save is atomic, roadmap then model: a planner started now plans on this one.
                    saveModel(sofar, o.out);
                    std::fprintf(stderr,
                                 "ompl-hnt: %s: a usable model after %zu steps, %.1f s from the start; "
                                 "training goes on and replaces it\n",
                                 o.out.c_str(), sofar.report.steps, secondsSince(start));
                };
            const auto scene = loadCliScene(o.scene, o.robot, o.motionCheck);
            const TrainedField trained =
                o.from.empty() ? trainTimeField(scene, p) : repairFrom(scene, p, o.from);
            const TrainingReport& report = trained.report;
            saveModel(trained, o.out);
            for (const TrainingReport* r : {&trained.priorReport, &report})
                if (r->stopReason == "diverged")
                    std::fprintf(
                        stderr,
                        "ompl-hnt: warning: training %sdiverged after %zu steps; saved the last good "
                        "weights to %s\n",
                        r == &report ? "" : "the prior ", r->steps, o.out.c_str());
            // Between the components of a roadmap the field learns no travel-time bounds.
            if (const std::string note = componentsNote(*trained.roadmap); !note.empty())
                std::fprintf(stderr, "ompl-hnt: warning: %s\n", note.c_str());
            if (trained.roadmap->stats().sampleBudgetReached)
                std::fprintf(
                    stderr,
                    "ompl-hnt: warning: the roadmap stopped at its sample budget (%zu draws): the free "
                    "space is too small a share of the bounds (%.3g %%) to cover; tighter bounds help\n",
                    trained.roadmap->stats().samples, 100 * trained.freeEnds.freeShare);
            if (trained.freeEnds.insideSpheres)
                std::fprintf(
                    stderr,
                    "ompl-hnt: warning: the free pairs' ends were drawn inside the roadmap's spheres, not "
                    "uniformly: the free space is %.3g %% of the bounds\n",
                    100 * trained.freeEnds.freeShare);
            if (o.json)
            {
                std::cout << jsonText(trainingJson(trained, o.out)) << "\n";
                return;
            }
            for (const auto& v : trained.validation)
                std::printf("epoch %zu: median error %.1f %%, direction agreement %.1f %% (against FMM)\n",
                            v.epoch, 100 * v.medianRelativeError, 100 * v.directionAgreement);
            std::printf(
                "trained %s on %s: %zu pairs, %zu epochs (%zu steps, %s) in %.1f s, %.2f ms/step, "
                "final loss %.5g\nsaved %s and its roadmap %s\n",
                o.mode.c_str(), scene->name().c_str(), trained.pairs, report.epochs, report.steps,
                report.stopReason.c_str(), report.seconds, report.stepMilliseconds, report.finalLoss,
                o.out.c_str(), TimeFieldModel::roadmapPathFor(o.out).c_str());
        }
    }  // namespace

    void addTrainCommand(CLI::App& app)
    {
        auto o = std::make_shared<TrainOptions>();
        CLI::App* cmd =
            app.add_subcommand("train", "Build the roadmap and pairs of a scene and train a time field");
        addSceneArgument(*cmd, o->scene);
        addRobotOptions(*cmd, o->robot);
        addMotionCheckOption(*cmd, o->motionCheck, "the roadmap's edges");
        cmd->add_option("--out", o->out, "Model file to write (.hnt); its roadmap goes beside it (.hntr)")
            ->required();
        cmd->add_option(
               "--from", o->from,
               "Model file (.hnt, its roadmap beside it) of this scene before an edit (obstacles added, "
               "removed or moved; the same bounds): its roadmap is repaired where the edit touched it and "
               "its network fine-tuned for a tenth of --epochs, instead of training afresh")
            ->check(CLI::ExistingFile);
        cmd->add_option("--mode", o->mode, "Losses: full, pde, roadmap or eikonal")->capture_default_str();
        cmd->add_option("--pairs", o->pipeline.pairs.pairs, "Training pairs")
            ->capture_default_str()
            ->check(CLI::Range(1, 100000000));
        cmd->add_option("--weighting", o->weighting,
                        "Roadmap nodes for pairs: uniform, volume (by sphere volume) or mixed (half of each)")
            ->capture_default_str()
            ->check(CLI::IsMember({"uniform", "volume", "mixed"}));
        cmd->add_option("--free-share", o->pipeline.pairs.freeShare,
                        "Share of pairs with both ends uniform in free space (bounds by joining the roadmap)")
            ->capture_default_str()
            ->check(CLI::Range(0.0, 1.0));
        cmd->add_option("--output", o->output, "Output form: exp (T = D e^y) or sigmoid (T = D / sigmoid(y))")
            ->capture_default_str()
            ->check(CLI::IsMember({"exp", "sigmoid"}));
        cmd->add_option("--nodes", o->pipeline.roadmap.maxNodes, "Roadmap node budget")
            ->capture_default_str()
            ->check(CLI::Range(1, 10000000));
        addRoadmapGrowthOptions(*cmd, o->pipeline.roadmap);
        cmd->add_option("--epochs", o->pipeline.trainer.epochs, "Passes over the pairs")
            ->capture_default_str()
            ->check(CLI::Range(1, 1000000));
        cmd->add_option("--batch", o->pipeline.trainer.batch, "Mini-batch size")
            ->capture_default_str()
            ->check(CLI::Range(1, 1000000));
        cmd->add_option("--lr", o->pipeline.trainer.learningRate, "AdamW learning rate")
            ->capture_default_str();
        cmd->add_option("--lr-end", o->pipeline.trainer.finalRateShare,
                        "Share of --lr where the cosine schedule ends, in (0, 1]")
            ->capture_default_str();
        cmd->add_option("--average", o->pipeline.trainer.weightAverage,
                        "Decay of a moving average of the weights that the model keeps, in [0, 1) (0: the "
                        "last step's)")
            ->capture_default_str();
        cmd->add_option("--time-budget", o->pipeline.trainer.timeBudget,
                        "Stop after this many seconds (0: none)")
            ->capture_default_str();
        cmd->add_option("--threads", o->pipeline.trainer.threads, "Threads (0: all)")
            ->check(CLI::Range(0, 1024))
            ->capture_default_str();
        cmd->add_flag("!--no-checkpoints", o->checkpoints,
                      "Write the model once, at the end; by default it is written after the roadmap and 100 "
                      "steps of training (guided inference plans on it) and then every --checkpoint-every "
                      "seconds, each time atomically, so planning can start while training goes on");
        cmd->add_option("--checkpoint-every", o->pipeline.checkpointSeconds,
                        "Seconds of training between the model's checkpoints")
            ->capture_default_str()
            ->check(positive());
        cmd->add_option("--seed", o->pipeline.trainer.seed, "Seed of roadmap, pairs, weights and batches")
            ->capture_default_str();
        cmd->add_option("--width", o->pipeline.architecture.frequencies,
                        "Fourier frequencies (network width / 2)")
            ->capture_default_str();
        cmd->add_option("--blocks", o->pipeline.architecture.blocks, "Gated residual blocks")
            ->capture_default_str();
        cmd->add_option("--sigma", o->pipeline.architecture.fourierSigma,
                        "Std-dev of the Fourier frequencies")
            ->capture_default_str();
        cmd->add_option("--sigma-low", o->pipeline.architecture.fourierSigmaLow,
                        "Draw every second Fourier frequency with this std-dev (0: one scale)")
            ->capture_default_str();
        LossWeights& w = o->pipeline.trainer.weights;
        for (const auto& [name, weight, what] :
             {std::tuple{"--lambda-eikonal", &w.eikonal, "the Eikonal loss"},
              std::tuple{"--lambda-td", &w.td, "the temporal-difference loss"},
              std::tuple{"--lambda-normal", &w.normal, "the normal-alignment loss"},
              std::tuple{"--lambda-roadmap", &w.roadmap, "the roadmap-bounds loss"},
              std::tuple{"--lambda-causality", &w.causality, "T in the causality weight exp(-lambda T)"}})
            cmd->add_option(name, *weight, std::string("Weight of ") + what)
                ->capture_default_str()
                ->check(CLI::Range(0.0, 1e6));
        cmd->add_option("--td-step", w.tdStep,
                        "Step of the temporal-difference target down -grad T, in normalised units (at most "
                        "half the pair's distance)")
            ->capture_default_str()
            ->check(positive());
        cmd->add_option("--td-speed", o->tdSpeed,
                        "Speed over the TD step: start (its length over S* at its start) or linear (S* taken "
                        "linear along the step, integrated exactly)")
            ->capture_default_str()
            ->check(CLI::IsMember({"start", "linear"}));
        cmd->add_option("--lower-stretch", o->pipeline.pairs.lowerStretch,
                        "Divide roadmap graph times by this in the lower bounds (graph routes run longer "
                        "than geodesics; 1: the paper's bound)")
            ->capture_default_str()
            ->check(CLI::Range(1.0, 1e6));
        cmd->add_option("--eikonal", o->eikonal,
                        "Eikonal loss of x = S* |grad T|: paper ((sqrt x - 1)^2) or symmetric (sqrt x + "
                        "1 / sqrt x - 2: a too flat field costs as much as a too steep one)")
            ->capture_default_str()
            ->check(CLI::IsMember({"paper", "symmetric"}));
        cmd->add_option("--bounds-first", o->pipeline.trainer.boundsFirst,
                        "Share of the epochs spent on the roadmap bounds alone before the chosen losses")
            ->capture_default_str();
        cmd->add_option("--prior-epochs", o->pipeline.priorEpochs,
                        "Train a roadmap-bounds field for this many epochs first, then the chosen losses as "
                        "a residual on it (T = T_prior e^y; 0: no prior)")
            ->capture_default_str();
        cmd->add_option("--prior-sigma", o->pipeline.priorSigma,
                        "Std-dev of the prior's Fourier frequencies (0: --sigma's)")
            ->capture_default_str()
            ->check(nonNegative())
            ->needs("--prior-epochs");
        cmd->add_option("--validate-every", o->pipeline.validateEvery,
                        "Check the field against FMM every K epochs (0: never; 200 pairs, 10 FMM solves)")
            ->capture_default_str();
        cmd->add_flag("--json", o->json,
                      "Print JSON (keys: mode, pairs, epochs, train_time_s, step_ms, final_loss)");
        cmd->callback(
            [o, cmd]
            {
                refuseOutputsThatAreInputs(*cmd);
                runTrain(*o);
            });
    }
}  // namespace ompl_hnt::cli
