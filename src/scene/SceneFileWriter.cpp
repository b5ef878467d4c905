#include <filesystem>
#include <nlohmann/json.hpp>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/robot/Robot.h"
#include "ompl_hnt/scene/SceneLoader.h"
#include "ompl_hnt/util/AtomicFile.h"

// A scene written as the JSON scene file loadSceneFile() reads, so that a generated scene or a map can be
// edited as text (and repaired with train --from: the file loads into a scene of the same fingerprint).
namespace ompl_hnt
{
    namespace
    {
        using json = nlohmann::ordered_json;  // keys in the order a reader expects them

        json coordinates(const Eigen::Vector3d& v, std::size_t dim)
        {
            json out = json::array();
            for (std::size_t i = 0; i < dim; ++i)
                out.push_back(v[static_cast<Eigen::Index>(i)]);
            return out;
        }

        json obstacleJson(const Obstacle& o, std::size_t dim, std::size_t index)
        {
            const std::string which = "obstacle " + std::to_string(index);
            if (o.type == Obstacle::Type::Mesh)
                throw ArgumentError(which + " is a mesh: a JSON scene file names meshes by their files");
            if (dim == 3 && !o.rotation.isIdentity(0.0))
                throw ArgumentError(which + " is rotated: a JSON scene file has no rotations");
            switch (o.type)
            {
                case Obstacle::Type::Box:
                    return {{"type", "box"},
                            {"center", coordinates(o.center, dim)},
                            {"size", coordinates(o.size, dim)}};
                case Obstacle::Type::Sphere:
                    return {{"type", "sphere"}, {"center", coordinates(o.center, dim)}, {"radius", o.radius}};
                default:
                    return {{"type", "cylinder"},
                            {"center", coordinates(o.center, dim)},
                            {"radius", o.radius},
                            {"height", o.height}};
            }
        }
    }  // namespace

    std::string sceneFileText(const Scene& scene)
    {
        const auto* robot = dynamic_cast<const PointRobot*>(&scene.robot());
        if (!robot)
            throw ArgumentError("scene '" + scene.name() +
                                "': only a point robot's scene is written as a JSON scene file");
        const std::size_t dim = scene.dimension();
        json bounds = json::array();
        for (std::size_t i = 0; i < dim; ++i)
            bounds.push_back({scene.bounds().lo()[static_cast<Eigen::Index>(i)],
                              scene.bounds().hi()[static_cast<Eigen::Index>(i)]});
        json obstacles = json::array();
        const auto& list = scene.world().obstacles();
        for (std::size_t i = 0; i < list.size(); ++i)
            obstacles.push_back(obstacleJson(list[i], dim, i));
        // One obstacle a line, to be edited as text.
        const json robotJson{{"type", "point"}, {"radius", robot->radius()}};
        std::string text = "{\n \"dimension\": " + std::to_string(dim) + ",\n \"bounds\": " + bounds.dump() +
                           ",\n \"robot\": " + robotJson.dump() + ",\n \"obstacles\": [";
        for (std::size_t i = 0; i < obstacles.size(); ++i)
            text += (i ? ",\n  " : "\n  ") + obstacles[i].dump();
        return text + "\n ]\n}\n";
    }

    void saveSceneFile(const Scene& scene, const std::string& path)
    {
        std::error_code ec;
        if (std::filesystem::exists(path, ec) && std::filesystem::exists(scene.name(), ec) &&
            std::filesystem::equivalent(path, scene.name(), ec))
            throw ArgumentError("scene file '" + path + "' would overwrite the input scene '" + scene.name() +
                                "'");
        const std::string text = sceneFileText(scene);
        writeStreamAtomically(path, [&](std::ostream& out) { out << text; });
    }
}  // namespace ompl_hnt
