#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "ompl_hnt/ompl/HNTFields.h"
#include "ompl_hnt/scene/Scene.h"
#include "ompl_hnt/train/ModelFiles.h"
#include "ompl_hnt/train/Pipeline.h"

namespace ompl_hnt::cli
{
    /** \brief Parses "x,y[,z]"; throws ArgumentError naming \e what on anything else. */
    Eigen::VectorXd parsePoint(const std::string& text, const std::string& what);

    /** \brief \e j as indented JSON text; bytes that are not UTF-8 (a path's, say) become U+FFFD instead of
        an exception. */
    std::string jsonText(const nlohmann::json& j);

    /** \brief A point as a JSON array. */
    nlohmann::json toJson(const Eigen::VectorXd& q);

    /** \brief The scene's bounds as [[lo, hi], ...]. */
    nlohmann::json boundsJson(const Scene& scene);

    /** \brief Seconds since \e start. */
    double secondsSince(std::chrono::steady_clock::time_point start);

    /** \brief A validator for seconds of planning or training: finite, > 0 and at most a year (CLI11's
        PositiveNumber and Range let NaN through, and OMPL's deadline overflows on 1e308 s). */
    CLI::Validator seconds();

    /** \brief The positional SCENE argument every scene command takes. */
    void addSceneArgument(CLI::App& cmd, std::string& scene);

    /** \brief --robot URDF [--srdf FILE]: plan for an arm among SCENE's obstacles. */
    struct RobotArguments
    {
        std::string urdf, srdf;
        bool sphereModel = true;  ///< false: FCL distances even for a sphere model (the reference)
        double pointRadius = 0;   ///< --robot-radius: the point robot's radius in a map or SDF scene
    };

    /** \brief Adds --robot, --srdf and --robot-radius. */
    void addRobotOptions(CLI::App& cmd, RobotArguments& robot);

    /** \brief loadScene(scene), or with --robot the arm (UrdfRobot, SRDF pairs and default collisions left
       out) among the obstacles of \e scene: a planning-scene YAML, a 3D JSON scene, or "none"; checking
       motions by \e motionCheck (--motion-check's text). */
    std::shared_ptr<const Scene> loadCliScene(const std::string& scene, const RobotArguments& robot,
                                              const std::string& motionCheck = "exact");

    /** \brief Adds --motion-check exact|discrete[:RESOLUTION] (MotionCheck::parse; loadCliScene applies it),
        \e what saying which motions it checks. */
    void addMotionCheckOption(CLI::App& cmd, std::string& motionCheck, const std::string& what);

    /** \brief Start and goal of a MoveIt motion-plan request file, for the arm of \e scene; throws
        ArgumentError when the scene has no URDF robot. */
    FieldInference::Query loadRequest(const Scene& scene, const std::string& path);

    /** \brief An HNTFields planner for \e si from a model file and its roadmap
       (TimeFieldModel::roadmapPathFor when \e roadmap is empty), named \e name, with \e inference and the
       "param=value" \e settings, set up (so a mismatch throws here). */
    std::shared_ptr<HNTFields> makeHNTFields(const ompl::base::SpaceInformationPtr& si,
                                             const std::string& model, const std::string& roadmap,
                                             const std::string& inference,
                                             const std::vector<std::string>& settings = {},
                                             const std::string& name = "HNTFields");

    /** \brief What a training run did, as `train --json` prints it (mode, pairs, epochs, steps, train_time_s,
        step_ms, final_loss, final_terms, stop_reason, rollbacks, roadmap_nodes, parameters, validation, out,
        roadmap). */
    nlohmann::json trainingJson(const TrainedField& trained, const std::string& modelPath);

    /** \brief Throws ArgumentError when an output option (--out, --png, --arm-png, --log, --paths-png) names
       the same file as an input (the scene, --model, --roadmap, --robot, --srdf, --request, --extra-model),
       or one of their companions (a model's roadmap beside it): writing it would destroy the input. */
    void refuseOutputsThatAreInputs(const CLI::App& cmd);

    /** \brief Straight-line length of a path. */
    double pathLength(const std::vector<Eigen::VectorXd>& path);

    void addInfoCommand(CLI::App& app);
    void addFmmCommand(CLI::App& app);
    void addRoadmapCommand(CLI::App& app);
    void addTrainCommand(CLI::App& app);
    void addEvalCommand(CLI::App& app);
    void addRenderCommand(CLI::App& app);
    void addDemoCommand(CLI::App& app);
    void addPlanCommand(CLI::App& app);
    void addBenchCommand(CLI::App& app);
}  // namespace ompl_hnt::cli
