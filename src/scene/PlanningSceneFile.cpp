#include "ompl_hnt/scene/PlanningSceneFile.h"

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/Bounds.h"
#include "ompl_hnt/robot/UrdfRobot.h"

namespace ompl_hnt
{
    namespace
    {
        YAML::Node loadYaml(const std::string& path)
        {
            if (!std::filesystem::is_regular_file(path))
                throw FileError(path, "file not found");
            try
            {
                return YAML::LoadFile(path);
            }
            catch (const YAML::Exception& e)
            {
                throw FileError(path, "malformed YAML: " + e.msg, e.mark.line + 1);
            }
        }

        // Reads a node, turning yaml-cpp's conversion errors into FileErrors that say what was expected.
        class Reader
        {
          public:
            explicit Reader(std::string path) : path_(std::move(path)) {}

            /** A copy (a YAML::Node is a handle): callers pass temporaries such as root["a"]["b"]. */
            YAML::Node need(const YAML::Node& node, const std::string& what) const
            {
                if (!node)
                    throw FileError(path_, "missing " + what);
                return node;
            }

            std::vector<double> numbers(const YAML::Node& node, std::size_t count,
                                        const std::string& what) const
            {
                need(node, what);
                try
                {
                    auto values = node.as<std::vector<double>>();
                    if (values.size() == count &&
                        std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); }))
                        return values;
                }
                catch (const YAML::Exception&)
                {
                }
                throw FileError(path_, what + ": expected " + std::to_string(count) + " finite numbers",
                                node.Mark().line + 1);
            }

            double number(const YAML::Node& node, const std::string& what) const
            {
                need(node, what);
                try
                {
                    const double value = node.as<double>();
                    if (std::isfinite(value))
                        return value;
                }
                catch (const YAML::Exception&)
                {
                }
                throw FileError(path_, what + ": expected a finite number", node.Mark().line + 1);
            }

            std::string text(const YAML::Node& node, const std::string& what) const
            {
                need(node, what);
                try
                {
                    return node.as<std::string>();
                }
                catch (const YAML::Exception&)
                {
                    throw FileError(path_, what + ": expected a string", node.Mark().line + 1);
                }
            }

            Eigen::Isometry3d pose(const YAML::Node& node, const std::string& what) const
            {
                const auto p = numbers(node["position"], 3, what + " position");
                const auto o = numbers(node["orientation"], 4, what + " orientation");
                const Eigen::Quaterniond rotation(o[3], o[0], o[1], o[2]);
                if (!(rotation.norm() > 0))
                    throw FileError(path_, what + ": zero orientation quaternion", node.Mark().line + 1);
                Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
                t.translation() = Eigen::Vector3d(p[0], p[1], p[2]);
                t.linear() = rotation.normalized().toRotationMatrix();
                return t;
            }

            [[noreturn]] void fail(const YAML::Node& node, const std::string& what) const
            {
                throw FileError(path_, what, node.Mark().line + 1);
            }

          private:
            std::string path_;
        };

        Obstacle primitive(const Reader& r, const YAML::Node& shape, const Eigen::Isometry3d& pose,
                           const std::string& id)
        {
            const std::string type = r.text(shape["type"], "object '" + id + "' primitive type");
            const std::string what = "object '" + id + "' " + type + " dimensions";
            const std::size_t count = type == "box" ? 3 : type == "cylinder" ? 2 : type == "sphere" ? 1 : 0;
            if (count == 0)
                r.fail(shape,
                       "object '" + id + "': unknown shape type '" + type + "' (box, cylinder or sphere)");
            const auto d = r.numbers(shape["dimensions"], count, what);
            for (const double v : d)
                if (!(v > 0))  // every one: a cylinder's radius alone would let a negative height through
                    r.fail(shape, what + " must be positive");
            Obstacle o = count == 3
                             ? Obstacle::box(Eigen::Vector3d::Zero(), Eigen::Vector3d(d[0], d[1], d[2]))
                         : count == 2 ? Obstacle::cylinder(Eigen::Vector3d::Zero(), d[1], d[0])
                                      : Obstacle::sphere(Eigen::Vector3d::Zero(), d[0]);
            o.center = pose.translation();
            o.rotation = pose.linear();
            if (!(o.reach() <= Bounds::kLargestCoordinate))
                r.fail(shape, "object '" + id + "': " + Bounds::kBeyondTheLargestCoordinate);
            return o;
        }

        Eigen::VectorXd configuration(const std::string& path, const UrdfRobot& robot,
                                      const std::vector<std::pair<std::string, double>>& positions,
                                      const std::string& what)
        {
            try
            {
                return robot.configuration(positions);
            }
            catch (const ArgumentError& e)
            {
                throw FileError(path, what + ": " + e.what());
            }
        }

        /** Runs \e read, turning yaml-cpp's complaints about a document of the wrong shape (a scalar where a
            map belongs, ...) into a FileError naming the file. */
        template <typename Read>
        auto readingYaml(const std::string& path, Read&& read)
        {
            try
            {
                return read();
            }
            catch (const YAML::Exception& e)
            {
                throw FileError(path, std::string("not the expected MoveIt YAML: ") + e.what());
            }
        }

        std::vector<Obstacle> readPlanningScene(const std::string& path)
        {
            const YAML::Node root = loadYaml(path);
            const Reader r(path);
            if (!root.IsMap())
                r.fail(root, "expected a planning scene: a map with 'world: {collision_objects: [...]}'");
            std::vector<Obstacle> obstacles;
            const YAML::Node world = root["world"];
            if (!world)
                return obstacles;
            if (!world.IsMap())
                r.fail(world, "world: expected a map with collision_objects");
            const YAML::Node objects = world["collision_objects"];
            if (!objects)
                return obstacles;
            if (!objects.IsSequence())
                r.fail(objects, "world.collision_objects: expected a list of objects");
            for (const auto& object : objects)
            {
                const std::string id = object["id"] ? r.text(object["id"], "object id") : "?";
                if (object["meshes"] && object["meshes"].size() > 0)
                    r.fail(object, "object '" + id + "': meshes are not supported (box, cylinder or sphere)");
                const Eigen::Isometry3d base = object["pose"]
                                                   ? r.pose(object["pose"], "object '" + id + "' pose")
                                                   : Eigen::Isometry3d::Identity();
                const YAML::Node shapes = r.need(object["primitives"], "object '" + id + "' primitives");
                const YAML::Node poses =
                    r.need(object["primitive_poses"], "object '" + id + "' primitive_poses");
                if (shapes.size() != poses.size())
                    r.fail(object, "object '" + id + "': " + std::to_string(shapes.size()) +
                                       " primitives but " + std::to_string(poses.size()) +
                                       " primitive_poses");
                for (std::size_t i = 0; i < shapes.size(); ++i)
                    obstacles.push_back(
                        primitive(r, shapes[i], base * r.pose(poses[i], "object '" + id + "' pose"), id));
            }
            return obstacles;
        }

        Query readMotionPlanRequest(const std::string& path, const UrdfRobot& robot)
        {
            const YAML::Node root = loadYaml(path);
            const Reader r(path);
            if (!root.IsMap())
                r.fail(root, "expected a motion-plan request: a map with start_state and goal_constraints");
            const YAML::Node state = r.need(root["start_state"]["joint_state"], "start_state.joint_state");
            const auto names = r.need(state["name"], "start_state.joint_state.name");
            const auto positions =
                r.numbers(state["position"], names.size(), "start_state.joint_state.position");
            std::vector<std::pair<std::string, double>> start, goal;
            for (std::size_t i = 0; i < names.size(); ++i)
                start.emplace_back(r.text(names[i], "joint name"), positions[i]);
            const YAML::Node goals = r.need(root["goal_constraints"], "goal_constraints");
            if (!goals.IsSequence() || goals.size() == 0)
                r.fail(goals, "goal_constraints: expected at least one constraint set");
            for (const auto& c :
                 r.need(goals[0]["joint_constraints"], "goal_constraints[0].joint_constraints"))
                goal.emplace_back(r.text(c["joint_name"], "joint_constraints joint_name"),
                                  r.number(c["position"], "joint_constraints position"));
            return {configuration(path, robot, start, "start"), configuration(path, robot, goal, "goal")};
        }
    }  // namespace

    std::vector<Obstacle> loadPlanningScene(const std::string& path)
    {
        return readingYaml(path, [&] { return readPlanningScene(path); });
    }

    Query loadMotionPlanRequest(const std::string& path, const UrdfRobot& robot)
    {
        return readingYaml(path, [&] { return readMotionPlanRequest(path, robot); });
    }
}  // namespace ompl_hnt
