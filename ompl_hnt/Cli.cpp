#include "Cli.h"

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "Suggestions.h"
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

    std::string jsonText(const nlohmann::json& j)
    {
        return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
    }

    nlohmann::json toJson(const Eigen::VectorXd& q)
    {
        return std::vector<double>(q.data(), q.data() + q.size());
    }

    nlohmann::json boundsJson(const Scene& scene)
    {
        nlohmann::json bounds = nlohmann::json::array();
        for (std::size_t i = 0; i < scene.dimension(); ++i)
        {
            const auto k = static_cast<Eigen::Index>(i);
            bounds.push_back({scene.bounds().lo()[k], scene.bounds().hi()[k]});
        }
        return bounds;
    }

    double secondsSince(std::chrono::steady_clock::time_point start)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
        cmd.add_option(
               "--robot-radius", robot.pointRadius,
               "Radius of the point robot in a Moving AI map or an SDF world (a ball; in an SDF world "
               "its centre stays this far above the floor and below the top); JSON scenes and "
               "generators give it themselves")
            ->check(CLI::NonNegativeNumber)
            ->excludes(cmd.get_option("--robot"));
    }

    std::shared_ptr<const Scene> loadCliScene(const std::string& scene, const RobotArguments& robot,
                                              const std::string& motionCheck)
    {
        const MotionCheck check = MotionCheck::parse(motionCheck, "--motion-check");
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
        cmd.add_option("--motion-check", motionCheck,
                       "How " + what +
                           " are checked: exact (certified free steps; never steps over an obstacle) or "
                           "discrete[:RESOLUTION] (OMPL's DiscreteMotionValidator: states every RESOLUTION "
                           "of the space's extent, 0.01 when not given; MoveIt's default is 0.005)")
            ->capture_default_str();
    }

    FieldInference::Query loadRequest(const Scene& scene, const std::string& path)
    {
        const auto* robot = dynamic_cast<const UrdfRobot*>(&scene.robot());
        if (!robot)
            throw ArgumentError("--request needs --robot (a motion-plan request gives joint positions)");
        const JointQuery q = loadMotionPlanRequest(path, *robot);
        return {q.start, q.goal};
    }

    std::shared_ptr<HNTFields> makeHNTFields(const ompl::base::SpaceInformationPtr& si,
                                             const std::string& model, const std::string& roadmap,
                                             const std::string& inference,
                                             const std::vector<std::string>& settings,
                                             const std::string& name)
    {
        auto planner = std::make_shared<HNTFields>(si);
        planner->setName(name);
        planner->setInference(inference);
        for (const std::string& setting : settings)
        {
            const std::size_t eq = setting.find('=');
            if (eq == std::string::npos)
                throw ArgumentError("--set '" + setting +
                                    "': expected PARAM=VALUE with an HNTFields parameter");
            if (!planner->params().hasParam(setting.substr(0, eq)))
            {
                std::vector<std::string> names;
                planner->params().getParamNames(names);
                throw ArgumentError("--set: " +
                                    unknownNameMessage("HNTFields parameter", setting.substr(0, eq), names));
            }
            bool set = false;
            try
            {
                set = planner->params().setParam(setting.substr(0, eq), setting.substr(eq + 1));
            }
            catch (const std::exception&)  // OMPL's conversion refuses "nan" and the like by throwing
            {
            }
            if (!set)
                throw ArgumentError("--set '" + setting + "': value out of range or malformed");
        }
        planner->setModelPath(model);
        planner->setRoadmapPath(roadmap.empty() ? TimeFieldModel::roadmapPathFor(model) : roadmap);
        planner->setup();
        planner->rethrowSetupError();
        return planner;
    }

    namespace
    {
        bool sameFile(const std::string& a, const std::string& b)
        {
            std::error_code ec;
            if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec))
                return std::filesystem::equivalent(a, b, ec);
            return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
        }

        /** The files an input option's value stands for: the file, a model's roadmap, a LABEL=PATH's path. */
        std::vector<std::string> inputFiles(const std::string& option, const std::string& value)
        {
            std::string path = value;
            if (option == "--extra-model")
                path = value.substr(value.find('=') + 1);
            if (option == "--model" || option == "--extra-model")
                return {path, TimeFieldModel::roadmapPathFor(path)};
            return {path};
        }
    }  // namespace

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

    void refuseOutputsThatAreInputs(const CLI::App& cmd)
    {
        const std::vector<std::string> outputs{"--out", "--png", "--arm-png", "--log", "--paths-png"},
            inputs{"scene", "--model", "--roadmap", "--robot", "--srdf", "--request", "--extra-model"};
        std::vector<std::pair<std::string, std::string>> read;  // (option, file)
        for (const CLI::Option* opt : cmd.get_options())
            if (std::find(inputs.begin(), inputs.end(), opt->get_name()) != inputs.end())
                for (const std::string& value : opt->results())
                    for (const std::string& file : inputFiles(opt->get_name(), value))
                        read.emplace_back(opt->get_name(), file);
        for (const CLI::Option* opt : cmd.get_options())
        {
            if (std::find(outputs.begin(), outputs.end(), opt->get_name()) == outputs.end())
                continue;
            for (const std::string& value : opt->results())
            {
                std::vector<std::string> written{value};
                if (cmd.get_name() == "train")
                    written.push_back(TimeFieldModel::roadmapPathFor(value));  // train writes both
                for (const std::string& out : written)
                    for (const auto& [option, in] : read)
                        if (sameFile(out, in))
                            throw ArgumentError(opt->get_name() + " '" + value +
                                                "' would overwrite the input " + option + " '" + in + "'");
            }
        }
    }

    double pathLength(const std::vector<Eigen::VectorXd>& path)
    {
        double length = 0;
        for (std::size_t i = 1; i < path.size(); ++i)
            length += (path[i] - path[i - 1]).norm();
        return length;
    }

    nlohmann::json trainingJson(const TrainedField& trained, const std::string& modelPath)
    {
        const TrainingReport& r = trained.report;
        nlohmann::json validation = nlohmann::json::array();
        for (const auto& v : trained.validation)
            validation.push_back({{"epoch", v.epoch},
                                  {"median_rel_error", v.medianRelativeError},
                                  {"direction_agreement", v.directionAgreement}});
        return {{"mode", trained.model.mode},
                {"pairs", trained.pairs},
                {"epochs", r.epochs},
                {"steps", r.steps},
                {"train_time_s", r.seconds},
                {"step_ms", r.stepMilliseconds},
                {"final_loss", r.finalLoss},
                {"final_terms",
                 {{"eikonal", r.lastTerms.eikonal},
                  {"td", r.lastTerms.td},
                  {"normal", r.lastTerms.normal},
                  {"roadmap", r.lastTerms.roadmap}}},
                {"stop_reason", r.stopReason},
                {"rollbacks", r.rollbacks},
                {"roadmap_nodes", trained.roadmap->size()},
                {"roadmap_components", trained.roadmap->componentCount()},
                {"motion_check", trained.roadmap->field().scene().motionCheck().name()},
                {"roadmap_time_s", trained.roadmap->stats().seconds},
                {"pairs_time_s", trained.pairSeconds},
                {"prior_epochs", trained.priorReport.epochs},
                {"prior_train_time_s", trained.priorReport.seconds},
                {"parameters", trained.model.parameters.size()},
                {"validation", validation},
                {"out", modelPath},
                {"roadmap", TimeFieldModel::roadmapPathFor(modelPath)}};
    }
}  // namespace ompl_hnt::cli
