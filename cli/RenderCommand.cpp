#include <cstdio>
#include <iostream>

#include "Commands.h"
#include "CommonOptions.h"
#include "OutputFiles.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/model/ModelLoader.h"
#include "ompl_hnt/nn/TimeField.h"
#include "ompl_hnt/render/FieldPictures.h"
#include "ompl_hnt/scene/SceneLoader.h"

namespace ompl_hnt::cli
{
    namespace
    {
        struct RenderOptions
        {
            std::string scene, model, goal, png;
            double robotRadius = 0;  ///< --robot-radius
            int resolution = 256;
        };

        void runRender(const RenderOptions& o)
        {
            const auto scene = loadScene(o.scene, o.robotRadius);
            ModelLoadOptions load;
            load.loadRoadmap = false;
            const LoadedModel model = loadModel(scene, o.model, load);
            const Eigen::VectorXd goal = parsePoint(o.goal, "--goal");
            scene->checkFreeState(goal, "goal");
            const auto picture = drawLearnedBesideFmm(*model.field, *model.speed, goal, o.resolution);
            picture->save(o.png);
            std::printf("picture %s\n", o.png.c_str());
        }
    }  // namespace

    void addRenderCommand(CLI::App& app)
    {
        auto o = std::make_shared<RenderOptions>();
        CLI::App* cmd = app.add_subcommand(
            "render",
            "Picture of a learned field (speed 1/|grad T|, T contours) beside FMM's S* and T for one goal");
        addSceneArgument(*cmd, o->scene);
        addRobotRadiusOption(*cmd, o->robotRadius);
        cmd->add_option("--model", o->model, "Model file (.hnt)")->required();
        cmd->add_option("--goal", o->goal,
                        "Goal X,Y[,Z] (in 3D the picture is the slice at the goal's height)")
            ->required();
        cmd->add_option("--png", o->png, "Output PNG")->required();
        cmd->add_option("--resolution", o->resolution, "Grid of learned-field queries along the longest side")
            ->capture_default_str()
            ->check(CLI::Range(16, 2048));
        cmd->callback(
            [o, cmd]
            {
                refuseOutputsThatAreInputs(*cmd);
                runRender(*o);
            });
    }
}  // namespace ompl_hnt::cli
