#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "UrdfModel.h"
#include "ompl_hnt/geometry/MeshLoader.h"

// A URDF's links as bodies: joints, collision geometry, the mesh cache.
namespace ompl_hnt::urdf_model
{
    namespace fs = std::filesystem;

    namespace
    {
        Eigen::Isometry3d toIsometry(const urdf::Pose& pose)
        {
            Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
            t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
            t.linear() =
                Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                    .normalized()
                    .toRotationMatrix();
            return t;
        }

        bool startsWith(const std::string& s, const std::string& prefix)
        {
            return s.rfind(prefix, 0) == 0;
        }

        std::string resolveMesh(const std::string& uri, const std::string& urdfPath, const std::string& link)
        {
            const fs::path dir = fs::path(urdfPath).parent_path();
            std::vector<fs::path> candidates;
            if (startsWith(uri, "file://"))
                candidates.emplace_back(uri.substr(7));
            else if (startsWith(uri, "package://"))
            {
                const fs::path rest = uri.substr(10);
                candidates = {dir / rest, dir.parent_path() / rest};
                if (auto it = rest.begin(); it != rest.end() && std::next(it) != rest.end())
                    candidates.push_back(dir / rest.lexically_relative(*it));
            }
            else
                candidates.push_back(fs::path(uri).is_absolute() ? fs::path(uri) : dir / uri);
            for (const auto& c : candidates)
                if (fs::is_regular_file(c))
                    return c.string();
            throw FileError(urdfPath, "link '" + link + "': mesh '" + uri + "' not found");
        }

        class GeometryBuilder
        {
          public:
            explicit GeometryBuilder(std::string urdfPath) : urdfPath_(std::move(urdfPath)) {}

            Geometry build(const urdf::Collision& collision, const std::string& link)
            {
                const Eigen::Isometry3d local = toIsometry(collision.origin);
                const double offset = local.translation().norm();
                const urdf::Geometry& g = *collision.geometry;
                switch (g.type)
                {
                    case urdf::Geometry::BOX:
                    {
                        const auto& b = static_cast<const urdf::Box&>(g);
                        const Eigen::Vector3d size(b.dim.x, b.dim.y, b.dim.z);
                        return primitive(Obstacle::box(Eigen::Vector3d::Zero(), size), local,
                                         offset + 0.5 * size.norm(), link);
                    }
                    case urdf::Geometry::CYLINDER:
                    {
                        const auto& c = static_cast<const urdf::Cylinder&>(g);
                        return primitive(Obstacle::cylinder(Eigen::Vector3d::Zero(), c.radius, c.length),
                                         local, offset + std::hypot(c.radius, 0.5 * c.length), link);
                    }
                    case urdf::Geometry::SPHERE:
                    {
                        const auto& s = static_cast<const urdf::Sphere&>(g);
                        return primitive(Obstacle::sphere(Eigen::Vector3d::Zero(), s.radius), local,
                                         offset + s.radius, link);
                    }
                    case urdf::Geometry::MESH:
                        return mesh(static_cast<const urdf::Mesh&>(g), local, link);
                }
                throw FileError(urdfPath_, "link '" + link + "': unknown collision geometry type");
            }

          private:
            Geometry primitive(const Obstacle& o, const Eigen::Isometry3d& local, double reach,
                               const std::string& link) const
            {
                try
                {
                    return {makeFclGeometry(3, o), local, reach};
                }
                catch (const ArgumentError& e)
                {
                    throw FileError(urdfPath_, "link '" + link + "': " + e.what());
                }
            }

            TriangleMesh loadLinkMesh(const std::string& path, const Eigen::Vector3d& scale,
                                      const std::string& link) const
            {
                try
                {
                    return loadMesh(path, scale, Eigen::Vector3d::Zero());
                }
                catch (const FileError& e)
                {
                    throw FileError(urdfPath_, "link '" + link + "': " + e.what());
                }
            }

            Geometry mesh(const urdf::Mesh& m, const Eigen::Isometry3d& local, const std::string& link)
            {
                const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
                if (!isMeshScale(scale))
                    throw FileError(urdfPath_, "link '" + link + "': mesh '" + m.filename +
                                                   "': scale must be finite and non-zero on every axis");
                const std::string path = resolveMesh(m.filename, urdfPath_, link);
                std::ostringstream key;
                key << path << '|' << scale.transpose();
                auto& cached = meshes_[key.str()];
                if (!cached.shape)
                {
                    auto triangles = std::make_shared<TriangleMesh>(loadLinkMesh(path, scale, link));
                    cached.shape = makeFclGeometry(3, Obstacle::triangleMesh(triangles));
                    cached.vertices = triangles->vertices;
                }
                double reach = 0.0;
                for (const auto& v : cached.vertices)
                    reach = std::max(reach, (local * v).norm());
                return {cached.shape, local, reach};
            }

            struct CachedMesh
            {
                std::shared_ptr<fcl::CollisionGeometryd> shape;
                std::vector<Eigen::Vector3d> vertices;
            };
            std::string urdfPath_;
            std::map<std::string, CachedMesh> meshes_;
        };

        Body makeBody(const urdf::Link& link, int parent, GeometryBuilder& builder, const std::string& path)
        {
            Body b;
            b.name = link.name;
            b.parent = parent;
            if (const auto& joint = link.parent_joint)
            {
                b.joint = joint->name;
                b.origin = toIsometry(joint->parent_to_joint_origin_transform);
                b.axis = Eigen::Vector3d(joint->axis.x, joint->axis.y, joint->axis.z);
                switch (joint->type)
                {
                    case urdf::Joint::REVOLUTE:
                    case urdf::Joint::CONTINUOUS:
                        b.kind = JointKind::Revolute;
                        break;
                    case urdf::Joint::PRISMATIC:
                        b.kind = JointKind::Prismatic;
                        break;
                    case urdf::Joint::FIXED:
                        b.kind = JointKind::Fixed;
                        break;
                    default:
                        fail(path, "joint '" + joint->name +
                                       "': unsupported type (floating or planar; a planar base is an SRDF "
                                       "virtual_joint)");
                }
                if (b.kind != JointKind::Fixed && !(b.axis.norm() > 0))
                    fail(path, "joint '" + joint->name + "': zero axis");
                if (b.kind != JointKind::Fixed)
                    b.axis.normalize();
            }
            for (const auto& c : link.collision_array)
                if (c && c->geometry)
                    b.geometry.push_back(builder.build(*c, link.name));
            return b;
        }

        /* Without recursion: every link of the tree under \e root, parents before children (depth first, in
           file order), without recursion (a chain of thousands of links must not exhaust the stack); a link
           met twice (a joint that makes a link its own ancestor) is refused. */
        void addBodies(const urdf::Link& root, GeometryBuilder& builder, std::vector<Body>& bodies,
                       const std::string& path)
        {
            constexpr std::size_t kMaxLinks = UrdfRobot::kMaxLinks;
            std::vector<std::pair<const urdf::Link*, int>> stack{{&root, -1}};
            std::set<const urdf::Link*> seen;
            while (!stack.empty())
            {
                const auto [link, parent] = stack.back();
                stack.pop_back();
                if (!seen.insert(link).second)
                    fail(path, "link '" + link->name + "' is its own ancestor (the joints form a cycle)");
                if (bodies.size() == kMaxLinks)
                    fail(path, "more than " + std::to_string(kMaxLinks) +
                                   " links (UrdfRobot::kMaxLinks: the load grows with their square)");
                bodies.push_back(makeBody(*link, parent, builder, path));
                const int self = static_cast<int>(bodies.size()) - 1;
                for (auto child = link->child_links.rbegin(); child != link->child_links.rend(); ++child)
                    stack.emplace_back(child->get(), self);
            }
        }

    }  // namespace

    std::vector<Body> readBodies(const urdf::Link& root, const std::string& path)
    {
        GeometryBuilder builder(path);
        std::vector<Body> bodies;
        addBodies(root, builder, bodies, path);
        return bodies;
    }
}  // namespace ompl_hnt::urdf_model
