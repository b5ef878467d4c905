#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/MeshLoader.h"
#include "ompl_hnt/scene/SceneLoader.h"

namespace ompl_hnt
{
    namespace
    {
        using nlohmann::json;

        // Every check names the field by its path in the document, e.g. "obstacles[2].size".
        class Fields
        {
          public:
            explicit Fields(std::string path) : path_(std::move(path)) {}

            [[noreturn]] void fail(const std::string& field, const std::string& what) const
            {
                throw FileError(path_, field + ": " + what);
            }

            const json& member(const json& object, const std::string& key, const std::string& field) const
            {
                if (!object.contains(key))
                    fail(field, "missing");
                return object.at(key);
            }

            double number(const json& value, const std::string& field) const
            {
                if (!value.is_number())
                    fail(field, "expected a number");
                const double v = value.get<double>();
                if (!std::isfinite(v))
                    fail(field, "not finite");
                return v;
            }

            double positive(const json& value, const std::string& field) const
            {
                const double v = number(value, field);
                if (!(v > 0))
                    fail(field, "must be > 0");
                return v;
            }

            Eigen::Vector3d vector(const json& value, std::size_t n, const std::string& field) const
            {
                if (!value.is_array() || value.size() != n)
                    fail(field, "expected an array of " + std::to_string(n) + " numbers");
                Eigen::Vector3d v = Eigen::Vector3d::Zero();
                for (std::size_t i = 0; i < n; ++i)
                    v[static_cast<Eigen::Index>(i)] = number(value[i], field + "[" + std::to_string(i) + "]");
                return v;
            }

            void onlyKeys(const json& object, const std::set<std::string>& known,
                          const std::string& field) const
            {
                for (const auto& item : object.items())
                    if (!known.count(item.key()))
                        fail(field + "." + item.key(), "unknown field");
            }

            const std::string& path() const { return path_; }

          private:
            std::string path_;
        };

        json parseDocument(const std::string& path)
        {
            std::ifstream in(path);
            if (!in)
                throw FileError(path, "cannot open scene file");
            // Nesting deeper than any scene needs is refused while parsing (a hostile file could nest a
            // million arrays, and the parsed value would be destroyed recursively).
            constexpr int kMaxDepth = 32;
            const json::parser_callback_t depthLimit = [&](int depth, json::parse_event_t, json&)
            {
                if (depth > kMaxDepth)
                    throw FileError(
                        path, "malformed JSON: nested deeper than " + std::to_string(kMaxDepth) + " levels");
                return true;
            };
            try
            {
                return json::parse(in, depthLimit);
            }
            catch (const json::exception& e)  // syntax errors, and numbers out of range such as 1e400
            {
                throw FileError(path, std::string("malformed JSON: ") + e.what());
            }
        }

        Bounds parseBounds(const Fields& f, const json& value, std::size_t dim)
        {
            if (!value.is_array() || value.size() != dim)
                f.fail("bounds", "expected " + std::to_string(dim) + " [lo, hi] pairs");
            Eigen::VectorXd lo(dim), hi(dim);
            for (std::size_t i = 0; i < dim; ++i)
            {
                const std::string field = "bounds[" + std::to_string(i) + "]";
                const Eigen::Vector3d pair = f.vector(value[i], 2, field);
                if (!(pair[0] < pair[1]))
                    f.fail(field, "empty or inverted interval");
                if (std::abs(pair[0]) > Bounds::kLargestCoordinate ||
                    std::abs(pair[1]) > Bounds::kLargestCoordinate)
                    f.fail(field, Bounds::kBeyondTheLargestCoordinate);
                lo[static_cast<Eigen::Index>(i)] = pair[0];
                hi[static_cast<Eigen::Index>(i)] = pair[1];
            }
            return Bounds(lo, hi);
        }

        double parseRobotRadius(const Fields& f, const json& doc)
        {
            if (!doc.contains("robot"))
                return 0.0;
            const json& robot = doc.at("robot");
            if (!robot.is_object())
                f.fail("robot", "expected an object");
            f.onlyKeys(robot, {"type", "radius"}, "robot");
            if (robot.contains("type") && robot.at("type") != "point")
                f.fail("robot.type", "only \"point\" robots are described in scene files");
            if (!robot.contains("radius"))
                return 0.0;
            const double r = f.number(robot.at("radius"), "robot.radius");
            if (r < 0)
                f.fail("robot.radius", "must be >= 0");
            return r;
        }

        Obstacle parseMesh(const Fields& f, const json& o, const std::string& field, std::size_t dim)
        {
            if (dim != 3)
                f.fail(field + ".type", "mesh obstacles need dimension 3");
            f.onlyKeys(o, {"type", "path", "scale", "position"}, field);
            const json& pathValue = f.member(o, "path", field + ".path");
            if (!pathValue.is_string())
                f.fail(field + ".path", "expected a string");
            std::filesystem::path meshPath = pathValue.get<std::string>();
            if (meshPath.is_relative())
                meshPath = std::filesystem::path(f.path()).parent_path() / meshPath;
            Eigen::Vector3d scale = Eigen::Vector3d::Ones();
            if (o.contains("scale"))
                scale = o.at("scale").is_array()
                            ? f.vector(o.at("scale"), 3, field + ".scale")
                            : Eigen::Vector3d::Constant(f.positive(o.at("scale"), field + ".scale"));
            if (!isMeshScale(scale))
                f.fail(field + ".scale", "must be finite and non-zero on every axis");
            const Eigen::Vector3d position = o.contains("position")
                                                 ? f.vector(o.at("position"), 3, field + ".position")
                                                 : Eigen::Vector3d::Zero();
            try
            {
                return Obstacle::triangleMesh(
                    std::make_shared<const TriangleMesh>(loadMesh(meshPath.string(), scale, position)));
            }
            catch (const FileError& e)
            {
                f.fail(field + ".path", e.what());
            }
        }

        Obstacle parseObstacle(const Fields& f, const json& o, const std::string& field, std::size_t dim)
        {
            if (!o.is_object())
                f.fail(field, "expected an object");
            const json& typeValue = f.member(o, "type", field + ".type");
            const std::string type = typeValue.is_string() ? typeValue.get<std::string>() : "";
            if (type == "box")
            {
                f.onlyKeys(o, {"type", "center", "size"}, field);
                const Eigen::Vector3d size =
                    f.vector(f.member(o, "size", field + ".size"), dim, field + ".size");
                if ((size.head(dim).array() <= 0).any())
                    f.fail(field + ".size", "every side must be > 0");
                return Obstacle::box(
                    f.vector(f.member(o, "center", field + ".center"), dim, field + ".center"), size);
            }
            if (type == "sphere" || type == "cylinder")
            {
                const bool cylinder = type == "cylinder";
                f.onlyKeys(o,
                           cylinder ? std::set<std::string>{"type", "center", "radius", "height"}
                                    : std::set<std::string>{"type", "center", "radius"},
                           field);
                const Eigen::Vector3d center =
                    f.vector(f.member(o, "center", field + ".center"), dim, field + ".center");
                const double radius = f.positive(f.member(o, "radius", field + ".radius"), field + ".radius");
                if (!cylinder)
                    return Obstacle::sphere(center, radius);
                const bool needsHeight = dim == 3;
                const double height =
                    needsHeight || o.contains("height")
                        ? f.positive(f.member(o, "height", field + ".height"), field + ".height")
                        : 1.0;
                return Obstacle::cylinder(center, radius, height);
            }
            if (type == "mesh")
                return parseMesh(f, o, field, dim);
            f.fail(field + ".type",
                   "unknown obstacle type '" + typeValue.dump() + "' (box, sphere, cylinder, mesh)");
        }
    }  // namespace

    std::shared_ptr<const Scene> loadSceneFile(const std::string& path)
    {
        const json doc = parseDocument(path);
        const Fields f(path);
        if (!doc.is_object())
            f.fail("(document)", "expected a JSON object");
        f.onlyKeys(doc, {"dimension", "bounds", "robot", "obstacles"}, "(document)");
        const json& dimValue = f.member(doc, "dimension", "dimension");
        if (!dimValue.is_number_integer() || (dimValue != 2 && dimValue != 3))
            f.fail("dimension", "must be 2 or 3");
        const auto dim = dimValue.get<std::size_t>();
        Bounds bounds = parseBounds(f, f.member(doc, "bounds", "bounds"), dim);
        const double radius = parseRobotRadius(f, doc);
        std::vector<Obstacle> obstacles;
        if (doc.contains("obstacles"))
        {
            const json& list = doc.at("obstacles");
            if (!list.is_array())
                f.fail("obstacles", "expected an array");
            for (std::size_t i = 0; i < list.size(); ++i)
            {
                const std::string field = "obstacles[" + std::to_string(i) + "]";
                obstacles.push_back(parseObstacle(f, list[i], field, dim));
                if (!(obstacles.back().reach() <= Bounds::kLargestCoordinate))
                    f.fail(field, Bounds::kBeyondTheLargestCoordinate);
            }
        }
        return std::make_shared<Scene>(
            path, std::move(bounds),
            std::make_shared<CollisionWorld>(static_cast<int>(dim), std::move(obstacles)),
            std::make_shared<PointRobot>(dim, radius));
    }
}  // namespace ompl_hnt
