#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <memory>
#include <string>

#include "ompl_hnt/roadmap/SphereRoadmap.h"
#include "ompl_hnt/scene/Query.h"
#include "ompl_hnt/scene/Scene.h"

// The arguments several subcommands share, parsed and checked the same way everywhere.
namespace ompl_hnt::cli
{
    /** \brief Parses "x,y[,z]"; throws ArgumentError naming \e what on anything else. */
    Eigen::VectorXd parsePoint(const std::string& text, const std::string& what);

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

    /** \brief Adds --robot-radius alone: the point robot's radius in a map or SDF scene (for the commands
       whose fast marching has no arm). */
    CLI::Option* addRobotRadiusOption(CLI::App& cmd, double& radius);

    /** \brief loadScene(scene), or with --robot the arm (UrdfRobot, SRDF pairs and default collisions left
       out) among the obstacles of \e scene: a planning-scene YAML, a 3D JSON scene, or "none"; checking
       motions by \e motionCheck (--motion-check's text; errors name \e motionCheckOption). */
    std::shared_ptr<const Scene> loadCliScene(const std::string& scene, const RobotArguments& robot,
                                              const std::string& motionCheck = "exact",
                                              const std::string& motionCheckOption = "--motion-check");

    /** \brief Adds --motion-check exact|discrete[:RESOLUTION] (MotionCheck::parse; loadCliScene applies it),
        \e what saying which motions it checks. */
    void addMotionCheckOption(CLI::App& cmd, std::string& motionCheck, const std::string& what);

    /** \brief Adds --grow-seconds and --join-search: how long the roadmap may spend joining its components
        and how long each search for a connection may run (SphereRoadmapOptions::growSeconds,
        joinSearchFactor). */
    void addRoadmapGrowthOptions(CLI::App& cmd, SphereRoadmapOptions& roadmap);

    /** \brief What a roadmap's components say, for a warning: empty for one component; else whether they are
        believed truly separate or may be merely unjoined (and which options would join them). */
    std::string componentsNote(const SphereRoadmap& roadmap);

    /** \brief Start and goal of a MoveIt motion-plan request file, for the arm of \e scene; throws
        ArgumentError when the scene has no URDF robot. */
    Query loadRequest(const Scene& scene, const std::string& path);
}  // namespace ompl_hnt::cli
