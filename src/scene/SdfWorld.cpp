#include "ompl_hnt/scene/SdfWorld.h"

#include <sdf/Box.hh>
#include <sdf/Collision.hh>
#include <sdf/Cylinder.hh>
#include <sdf/Geometry.hh>
#include <sdf/Link.hh>
#include <sdf/Mesh.hh>
#include <sdf/Model.hh>
#include <sdf/ParserConfig.hh>
#include <sdf/Root.hh>
#include <sdf/Sphere.hh>
#include <sdf/World.hh>

#include <Eigen/Geometry>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/CollisionWorld.h"
#include "ompl_hnt/geometry/MeshLoader.h"
#include "ompl_hnt/robot/Robot.h"
#include "util/Utf8.h"

namespace ompl_hnt
{
    namespace
    {
        namespace fs = std::filesystem;
        using Pose = ignition::math::Pose3d;

        Eigen::Isometry3d toEigen(const Pose& p)
        {
            Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
            t.translation() = Eigen::Vector3d(p.Pos().X(), p.Pos().Y(), p.Pos().Z());
            t.linear() =
                Eigen::Quaterniond(p.Rot().W(), p.Rot().X(), p.Rot().Y(), p.Rot().Z()).toRotationMatrix();
            return t;
        }

        /** SDFormat's errors as one message, each with its file and line where it says them. */
        std::string describe(const sdf::Errors& errors)
        {
            std::ostringstream out;
            for (const sdf::Error& e : errors)
            {
                out << (out.tellp() > 0 ? "; " : "") << e.Message();
                if (e.LineNumber())
                    out << " (line " << *e.LineNumber() << ")";
            }
            return out.str();
        }

        /** The folders a `model://` URI is looked up in: \e file's folder and its ancestors, then
            GZ_SIM_RESOURCE_PATH and SDF_PATH. */
        std::vector<fs::path> resourceFolders(const fs::path& file)
        {
            std::vector<fs::path> folders;
            for (fs::path p = fs::absolute(file).parent_path(); !p.empty(); p = p.parent_path())
            {
                folders.push_back(p);
                if (p == p.root_path())
                    break;
            }
            for (const char* variable : {"GZ_SIM_RESOURCE_PATH", "SDF_PATH"})
                if (const char* value = std::getenv(variable))
                {
                    std::stringstream list(value);
                    for (std::string folder; std::getline(list, folder, ':');)
                        if (!folder.empty())
                            folders.emplace_back(folder);
                }
            return folders;
        }

        /** Where a mesh or include URI points, or "" when nothing is there. */
        std::string resolveUri(const std::string& uri, const fs::path& definedIn)
        {
            const std::string model = "model://", file = "file://";
            if (uri.rfind(model, 0) == 0)
            {
                for (const fs::path& folder : resourceFolders(definedIn))
                    if (fs::exists(folder / uri.substr(model.size())))
                        return (folder / uri.substr(model.size())).string();
                return "";
            }
            const fs::path path = uri.rfind(file, 0) == 0 ? fs::path(uri.substr(file.size())) : fs::path(uri);
            const fs::path resolved =
                path.is_absolute() ? path : fs::absolute(definedIn).parent_path() / path;
            return fs::exists(resolved) ? resolved.string() : "";
        }

        /** Reads one file's models into obstacles. */
        class Reader
        {
          public:
            explicit Reader(std::string path) : path_(std::move(path)) {}

            SdfObstacles read()
            {
                sdf::ParserConfig config;
                config.SetFindCallback([this](const std::string& uri) { return resolveUri(uri, path_); });
                sdf::Root root;
                const sdf::Errors errors = withoutOnlineIncludes(root.Load(path_, config));
                if (!errors.empty())
                    throw FileError(path_, "malformed SDF: " + describe(errors));
                for (uint64_t w = 0; w < root.WorldCount(); ++w)
                    for (uint64_t m = 0; m < root.WorldByIndex(w)->ModelCount(); ++m)
                        addModel(*root.WorldByIndex(w)->ModelByIndex(m), Eigen::Isometry3d::Identity(), "");
                if (root.Model())
                    addModel(*root.Model(), Eigen::Isometry3d::Identity(), "");
                if (result_.obstacles.empty())
                    throw FileError(path_, "no collision geometry (an SDF world or model with <collision>s)");
                return std::move(result_);
            }

          private:
            /** \e errors less the includes of online models (Gazebo Fuel's ground plane and sun, say), which
                cannot be fetched here: each is said once on stderr and left out. */
            std::vector<sdf::Error> withoutOnlineIncludes(const sdf::Errors& errors) const
            {
                std::vector<sdf::Error> kept;
                for (const sdf::Error& e : errors)
                {
                    const bool online = e.Code() == sdf::ErrorCode::URI_LOOKUP &&
                                        (e.Message().find("http://") != std::string::npos ||
                                         e.Message().find("https://") != std::string::npos);
                    if (!online)
                        kept.push_back(e);
                    else
                        std::cerr << "ompl-hnt: " << path_ << ": left out an online include: " << e.Message()
                                  << "\n";
                }
                return kept;
            }

            Eigen::Isometry3d resolved(const sdf::SemanticPose& pose, const std::string& what) const
            {
                Pose p;
                const sdf::Errors errors = pose.Resolve(p);
                if (!errors.empty())
                    throw FileError(path_, what + ": pose: " + describe(errors));
                return toEigen(p);
            }

            void addModel(const sdf::Model& model, const Eigen::Isometry3d& parent, const std::string& scope)
            {
                const std::string name = scope + model.Name();
                const Eigen::Isometry3d pose =
                    parent * resolved(model.SemanticPose(), "model '" + name + "'");
                for (uint64_t l = 0; l < model.LinkCount(); ++l)
                {
                    const sdf::Link& link = *model.LinkByIndex(l);
                    const std::string linkName = "model '" + name + "' link '" + link.Name() + "'";
                    const Eigen::Isometry3d linkPose = pose * resolved(link.SemanticPose(), linkName);
                    for (uint64_t c = 0; c < link.CollisionCount(); ++c)
                    {
                        const sdf::Collision& collision = *link.CollisionByIndex(c);
                        const std::string what = linkName + " collision '" + collision.Name() + "'";
                        addGeometry(*collision.Geom(), linkPose * resolved(collision.SemanticPose(), what),
                                    what);
                    }
                }
                for (uint64_t m = 0; m < model.ModelCount(); ++m)
                    addModel(*model.ModelByIndex(m), pose, name + "::");
            }

            void addGeometry(const sdf::Geometry& geometry, const Eigen::Isometry3d& pose,
                             const std::string& what)
            {
                const Eigen::Vector3d at = pose.translation();
                switch (geometry.Type())
                {
                    case sdf::GeometryType::BOX:
                    {
                        const auto& size = geometry.BoxShape()->Size();
                        Obstacle box = Obstacle::box(at, Eigen::Vector3d(size.X(), size.Y(), size.Z()));
                        box.rotation = pose.linear();
                        add(box, what);
                        return;
                    }
                    case sdf::GeometryType::CYLINDER:
                    {
                        Obstacle cylinder = Obstacle::cylinder(at, geometry.CylinderShape()->Radius(),
                                                               geometry.CylinderShape()->Length());
                        cylinder.rotation = pose.linear();
                        add(cylinder, what);
                        return;
                    }
                    case sdf::GeometryType::SPHERE:
                        add(Obstacle::sphere(at, geometry.SphereShape()->Radius()), what);
                        return;
                    case sdf::GeometryType::PLANE:
                        ++result_.planes;
                        return;
                    case sdf::GeometryType::MESH:
                        add(mesh(*geometry.MeshShape(), pose, what), what);
                        return;
                    default:
                        throw FileError(path_,
                                        what +
                                            ": unsupported geometry (boxes, cylinders, spheres, meshes "
                                            "and planes are read)");
                }
            }

            Obstacle mesh(const sdf::Mesh& mesh, const Eigen::Isometry3d& pose, const std::string& what) const
            {
                if (!mesh.Submesh().empty())
                    throw FileError(path_, what + ": submesh '" + mesh.Submesh() + "' is not supported");
                const auto& s = mesh.Scale();
                const Eigen::Vector3d scale(s.X(), s.Y(), s.Z());
                if (!isMeshScale(scale))
                    throw FileError(path_, what + ": mesh '" + mesh.Uri() +
                                               "': scale must be finite and non-zero on every axis");
                const std::string file =
                    resolveUri(mesh.Uri(), mesh.FilePath().empty() ? path_ : mesh.FilePath());
                if (file.empty())
                    throw FileError(path_,
                                    what + ": mesh '" + mesh.Uri() +
                                        "' not found (model:// URIs are looked "
                                        "up beside the file, in its parent folders, GZ_SIM_RESOURCE_PATH and "
                                        "SDF_PATH)");
                try
                {
                    TriangleMesh triangles = loadMesh(file, scale, Eigen::Vector3d::Zero());
                    for (Eigen::Vector3d& v : triangles.vertices)
                        v = pose * v;
                    return Obstacle::triangleMesh(std::make_shared<const TriangleMesh>(std::move(triangles)));
                }
                catch (const FileError& e)
                {
                    throw FileError(path_, what + ": " + e.what());
                }
            }

            void add(const Obstacle& o, const std::string& what)
            {
                const bool finite = o.center.allFinite() && o.size.allFinite() && std::isfinite(o.radius) &&
                                    std::isfinite(o.height) && o.rotation.allFinite();
                if (!finite)
                    throw FileError(path_, what + ": a pose or size that is not finite");
                if (!(o.reach() <= Bounds::kLargestCoordinate))
                    throw FileError(path_, what + ": " + Bounds::kBeyondTheLargestCoordinate);
                result_.obstacles.push_back(o);
            }

            std::string path_;
            SdfObstacles result_;
        };

        /** The axis-aligned box around every obstacle (FCL's bounding boxes), from the floor z = 0 when all
            is above it, less the robot's radius at the bottom and the top: a ball there touches neither the
            floor nor the ceiling that the highest obstacle stands for. */
        Bounds boundsAround(const CollisionWorld& world, double robotRadius, const std::string& path)
        {
            Eigen::Vector3d lo, hi;
            world.boundingBox(lo, hi);
            lo.z() = std::min(lo.z(), 0.0) + robotRadius;
            hi.z() -= robotRadius;
            if (!(lo.z() < hi.z()))
            {
                std::ostringstream what;
                what << "scene '" << path << "': a robot of radius " << robotRadius
                     << " does not fit between its floor and its top";
                throw ArgumentError(what.str());
            }
            return Bounds(lo, hi);
        }
    }  // namespace

    SdfObstacles loadSdfObstacles(const std::string& path)
    {
        if (!fs::is_regular_file(path))
            throw FileError(path, "not a readable file");
        checkUtf8File(path);  // an XML parser, like URDF's
        try
        {
            return Reader(path).read();
        }
        catch (const Error&)
        {
            throw;
        }
        catch (const std::exception& e)  // SDFormat's own exceptions
        {
            throw FileError(path, std::string("SDFormat: ") + e.what());
        }
    }

    std::shared_ptr<const Scene> loadSdfScene(const std::string& path, double robotRadius)
    {
        auto world = std::make_shared<CollisionWorld>(3, loadSdfObstacles(path).obstacles);
        Bounds bounds = boundsAround(*world, robotRadius, path);
        return std::make_shared<Scene>(path, std::move(bounds), std::move(world),
                                       std::make_shared<PointRobot>(3, robotRadius));
    }
}  // namespace ompl_hnt
