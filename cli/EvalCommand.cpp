#include <cstdio>
#include <iostream>

#include "Commands.h"
#include "CommonOptions.h"
#include "JsonOutput.h"
#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/train/Evaluation.h"

namespace ompl_hnt::cli
{
    namespace
    {
        struct EvalOptions
        {
            std::string scene, model;
            double robotRadius = 0;  ///< --robot-radius
            std::size_t pairs = 200, goals = 20;
            std::uint64_t seed = 7;
            bool json = false;
        };

        nlohmann::json toJson(const FieldAccuracy& a)
        {
            return {{"pairs", a.pairs},
                    {"median_rel_error", a.medianRelativeError},
                    {"p90_rel_error", a.p90RelativeError},
                    {"median_signed_error", a.medianSignedError},
                    {"direction_agreement", a.directionAgreement},
                    {"straight_line_direction_agreement", a.straightLineAgreement},
                    {"median_gradient_ratio", a.medianGradientRatio}};
        }

        void runEval(const EvalOptions& o)
        {
            const auto scene = loadScene(o.scene, o.robotRadius);
            ModelLoadOptions load;
            load.loadRoadmap = false;
            const LoadedModel model = loadModel(scene, o.model, load);
            const auto& field = model.field;
            const FieldEvaluation e = evaluateField(*field, *model.speed, o.pairs, o.goals, o.seed);
            if (o.json)
            {
                nlohmann::json out = toJson(e.all);
                out["near"] = toJson(e.near);
                out["far"] = toJson(e.far);
                out["mode"] = field->model().mode;
                std::cout << jsonText(out) << "\n";
                return;
            }
            std::printf("%-6s %6s %10s %10s %10s %10s %10s %10s\n", "pairs", "n", "median", "p90", "bias",
                        "direction", "(line)", "S*|gradT|");
            for (const auto& [name, a] :
                 {std::pair<const char*, FieldAccuracy>{"all", e.all}, {"near", e.near}, {"far", e.far}})
                std::printf("%-6s %6zu %9.1f%% %9.1f%% %+9.1f%% %9.1f%% %9.1f%% %10.2f\n", name, a.pairs,
                            100 * a.medianRelativeError, 100 * a.p90RelativeError, 100 * a.medianSignedError,
                            100 * a.directionAgreement, 100 * a.straightLineAgreement, a.medianGradientRatio);
        }
    }  // namespace

    void addEvalCommand(CLI::App& app)
    {
        auto o = std::make_shared<EvalOptions>();
        CLI::App* cmd = app.add_subcommand("eval", "Accuracy of a trained time field against fast marching");
        addSceneArgument(*cmd, o->scene);
        addRobotRadiusOption(*cmd, o->robotRadius);
        cmd->add_option("--model", o->model, "Model file (.hnt)")->required();
        cmd->add_option("--pairs", o->pairs, "Random free pairs")
            ->capture_default_str()
            ->check(CLI::Range(1, 1000000));
        cmd->add_option("--goals", o->goals, "Distinct goals (one FMM solve each)")
            ->capture_default_str()
            ->check(CLI::Range(1, 100000));
        cmd->add_option("--seed", o->seed, "Seed of the pairs")->capture_default_str();
        cmd->add_flag("--json", o->json,
                      "Print JSON (keys: median_rel_error, p90_rel_error, median_signed_error, "
                      "direction_agreement, straight_line_direction_agreement, median_gradient_ratio, "
                      "pairs, near, far)");
        cmd->callback([o] { runEval(*o); });
    }
}  // namespace ompl_hnt::cli
