#include "CommonOptions.h"

#include <sstream>

#include "NumberChecks.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "ompl_hnt/scene/PlanningSceneFile.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/util/Parse.h"

namespace ompl_hnt::cli
{
    Eigen::VectorXd parsePoint(const std::string& text, const std::string& what)
    {
        std::vector<double> values;
        std::stringstream in(text);
        std::string item;
        while (std::getline(in, item, ','))
        {
            const std::optional<double> v = parseNumber(item);
            if (!v)
                throw ArgumentError(what + ": '" + text + "' is not a point like 1.5,2 or 1,2,0.5");
            values.push_back(*v);
        }
        if (values.empty() || text.back() == ',')
            throw ArgumentError(what + ": '" + text + "' is not a point like 1.5,2 or 1,2,0.5");
        return Eigen::Map<Eigen::VectorXd>(values.data(), static_cast<Eigen::Index>(values.size()));
    }

    CLI::Validator seconds()
    {
        return CLI::Validator(
            [](std::string& text)
            {
                const std::optional<double> v = parseNumber(text);
                return v && std::isfinite(*v) && *v > 0 && *v <= 3.2e7
                           ? std::string()
                           : "'" + text + "' is not a number of seconds in (0, 3.2e7] (a year)";
            },
            "SECONDS");
    }

    void addSceneArgument(CLI::App& cmd, std::string& scene)
    {
        cmd.add_option(
               "scene", scene,
               "Scene: a Moving AI .map file, a JSON scene file, an SDF world or model (.sdf, "
               ".world), or a generator string such as gen:rooms2d?rows=3&cols=3&seed=1 (with "
               "--robot: the obstacles, a MoveIt planning-scene YAML, a 3D JSON scene, an SDF file or "
               "'none')")
            ->required();
    }

    void addRobotOptions(CLI::App& cmd, RobotArguments& robot)
    {
        cmd.add_option(
            "--robot", robot.urdf,
            "URDF of an arm to plan for in joint space; SCENE is then a MoveIt planning-scene YAML, a 3D "
            "JSON scene, an SDF file or 'none'");
        cmd.add_option(
               "--srdf", robot.srdf,
               "SRDF whose disable_collisions pairs skip self-collision checks; a virtual_joint of type "
               "planar on the root link adds a mobile base (x, y, theta first in the configuration)")
            ->needs(cmd.get_option("--robot"));
        addRobotRadiusOption(cmd, robot.pointRadius)->excludes(cmd.get_option("--robot"));
    }

    CLI::Option* addRobotRadiusOption(CLI::App& cmd, double& radius)
    {
        return cmd
            .add_option(
                "--robot-radius", radius,
                "Radius of the point robot in a Moving AI map or an SDF world (a ball; in an SDF world "
                "its centre stays this far above the floor and below the top); JSON scenes and "
                "generators give it themselves")
            ->check(nonNegative());
    }

    std::shared_ptr<const Scene> loadCliScene(const std::string& scene, const RobotArguments& robot,
                                              const std::string& motionCheck,
                                              const std::string& motionCheckOption)
    {
        const MotionCheck check = MotionCheck::parse(motionCheck, motionCheckOption);
        if (robot.urdf.empty())
            return loadScene(scene, robot.pointRadius)->withMotionCheck(check);
        UrdfRobotOptions options;
        options.urdf = robot.urdf;
        options.srdf = robot.srdf;
        options.disableDefaultCollisions = true;
        options.sphereModel = robot.sphereModel;
        return loadArmScene(std::make_shared<const UrdfRobot>(options), scene == "none" ? "" : scene)
            ->withMotionCheck(check);
    }

    void addMotionCheckOption(CLI::App& cmd, std::string& motionCheck, const std::string& what)
    {
        cmd.add_option(
               "--motion-check", motionCheck,
               "How " + what +
                   " are checked: exact (certified free steps; never steps over an obstacle) or "
                   "discrete[:RESOLUTION] (OMPL's DiscreteMotionValidator: states every RESOLUTION "
                   "of the space's extent, 0.01 when not given; MoveIt's default is 0.005), or "
                   "discrete/STATES (STATES per unit of C-space distance; VAMP checks its arms at 32)")
            ->capture_default_str();
    }

    void addRoadmapGrowthOptions(CLI::App& cmd, SphereRoadmapOptions& roadmap)
    {
        cmd.add_option("--grow-seconds", roadmap.growSeconds,
                       "Seconds the roadmap may spend joining its components: growing past --nodes (a point "
                       "robot's: doubling it, up to 16 x, while that joins components) and searching for "
                       "connections between them; 0: a fixed budget, no search")
            ->capture_default_str()
            ->check(CLI::Range(0.0, 1e6));
        cmd.add_option(
               "--join-search", roadmap.joinSearchFactor,
               "Where components are left that may join, each but the largest is searched for a "
               "connection to the others by RRT-Connect from their nodes, for this many times --nodes "
               "extensions; 0: off")
            ->capture_default_str()
            ->check(CLI::Range(0.0, 1e6));
    }

    std::string componentsNote(const SphereRoadmap& roadmap)
    {
        const int n = roadmap.componentCount();
        if (n <= 1)
            return "";
        const auto& s = roadmap.stats();
        const std::string components = std::to_string(n) + " roadmap components";
        if (!roadmap.componentsMayJoin())
            return components + ", believed truly separate: " +
                   (s.freeSpacePieces >= 0 ? "as many as the free space's pieces"
                    : s.joinSearches
                        ? "searches for a connection between them found none (--join-search sets how long)"
                        : "the free space was covered without a connection between them");
        const std::string pieces =
            s.freeSpacePieces >= 0 ? "the free space is in " + std::to_string(s.freeSpacePieces) + " piece(s)"
            : s.joinBudgetReached  ? "--grow-seconds ran out before every one was searched for a connection"
                                  : "its free space's pieces were not computed (an arm, or --grow-seconds 0)";
        return components + " (" + std::to_string(roadmap.size()) + " nodes" +
               (s.growthRounds ? " after growing" : "") + "), perhaps merely unjoined: " + pieces +
               "; the field learns no travel times between them (HNTFields' sampling fallback plans across "
               "them), and " +
               (s.freeSpacePieces >= 0 ? "a larger --nodes or --grow-seconds"
                                       : "a larger --grow-seconds or --join-search") +
               " may join them";
    }

    Query loadRequest(const Scene& scene, const std::string& path)
    {
        const auto* robot = dynamic_cast<const UrdfRobot*>(&scene.robot());
        if (!robot)
            throw ArgumentError("--request needs --robot (a motion-plan request gives joint positions)");
        return loadMotionPlanRequest(path, *robot);
    }
}  // namespace ompl_hnt::cli
