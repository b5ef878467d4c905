#include <chrono>
#include <cstdio>
#include <iostream>

#include "Commands.h"
#include "CommonOptions.h"
#include "JsonOutput.h"
#include "Measures.h"
#include "NumberChecks.h"
#include "OutputFiles.h"
#include "TrainingOptions.h"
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
            std::string scene, out, from;
            RobotArguments robot;
            std::string motionCheck = "exact";
            TrainingOptions training;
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
                std::fprintf(stderr,
                             "ompl-hnt: %s was trained in this scene: nothing changed, nothing retrained\n",
                             from.c_str());
                return repaired;
            }
            const auto& s = repaired.roadmap->stats();
            std::fprintf(
                stderr,
                "ompl-hnt: repaired %s for %s: roadmap %zu of %zu nodes kept (%zu of them resized by the "
                "edit; %zu dropped, %zu new), %zu edges kept (%zu dropped); the network fine-tuned for %zu "
                "epochs\n",
                from.c_str(), scene->name().c_str(), s.keptNodes, s.keptNodes + s.droppedNodes,
                s.resizedNodes, s.droppedNodes, repaired.roadmap->size() - s.keptNodes, s.keptEdges,
                s.droppedEdges, repaired.report.epochs);
            return repaired;
        }

        void runTrain(TrainOptions o)
        {
            PipelineOptions p = o.training.resolved();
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
                o.training.mode.c_str(), scene->name().c_str(), trained.pairs, report.epochs, report.steps,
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
               "its network fine-tuned for --repair-share of --epochs, instead of training afresh")
            ->check(CLI::ExistingFile);
        addTrainingOptions(*cmd, o->training);
        cmd->add_flag("!--no-checkpoints", o->checkpoints,
                      "Write the model once, at the end; by default it is written after the roadmap and 100 "
                      "steps of training (guided inference plans on it) and then every --checkpoint-every "
                      "seconds, each time atomically, so planning can start while training goes on");
        cmd->add_option("--checkpoint-every", o->training.pipeline.checkpointSeconds,
                        "Seconds of training between the model's checkpoints")
            ->capture_default_str()
            ->check(positive());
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
