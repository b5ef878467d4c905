#include "ompl_hnt/geometry/UrdfRobot.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "FclGeometry.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/SceneLoader.h"
#include "ompl_hnt/util/Fingerprint.h"

namespace ompl_hnt
{
    namespace fs = std::filesystem;

    namespace
    {
        struct Geometry
        {
            std::shared_ptr<fcl::CollisionGeometryd> shape;
            Eigen::Isometry3d local;  // in the link frame
            double reach;             // farthest point from the link frame's origin
        };

        enum class JointKind
        {
            Fixed,
            Revolute,
            Prismatic
        };

        // A link and the joint that carries it (the root's is fixed).
        struct Body
        {
            std::string name, joint;
            int parent = -1;
            Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  // parent frame -> joint frame
            JointKind kind = JointKind::Fixed;
            Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
            int active = -1;           // index in q, or -1
            double value = 0.0;        // position of a movable joint that is not active
            double travel = 0.0;       // largest |position| of a prismatic joint
            std::vector<int> movedBy;  // active joints between the root and this link
            std::vector<Geometry> geometry;
        };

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

            Geometry mesh(const urdf::Mesh& m, const Eigen::Isometry3d& local, const std::string& link)
            {
                const std::string path = resolveMesh(m.filename, urdfPath_, link);
                const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
                std::ostringstream key;
                key << path << '|' << scale.transpose();
                auto& cached = meshes_[key.str()];
                if (!cached.shape)
                {
                    auto triangles =
                        std::make_shared<TriangleMesh>(loadMesh(path, scale, Eigen::Vector3d::Zero()));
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

        // The nearest points of the closest pair found so far, for the gradient.
        struct Closest
        {
            double distance = std::numeric_limits<double>::infinity();
            int bodyA = -1, bodyB = -1;  // bodyB = -1: an obstacle
            Eigen::Vector3d pointA, pointB;
        };
    }  // namespace

    struct UrdfRobot::Model
    {
        std::string name;
        std::vector<Body> bodies;  // parents before children
        std::vector<std::string> joints;
        std::vector<int> carriers;  // the body each active joint moves
        Bounds bounds;
        std::vector<std::pair<int, int>> selfPairs;

        int bodyIndex(const std::string& link) const
        {
            for (std::size_t i = 0; i < bodies.size(); ++i)
                if (bodies[i].name == link)
                    return static_cast<int>(i);
            return -1;
        }

        std::vector<Eigen::Isometry3d> forward(const Eigen::Ref<const Eigen::VectorXd>& q) const
        {
            std::vector<Eigen::Isometry3d> poses(bodies.size());
            for (std::size_t i = 0; i < bodies.size(); ++i)
            {
                const Body& b = bodies[i];
                Eigen::Isometry3d t =
                    b.parent < 0 ? Eigen::Isometry3d::Identity() : poses[b.parent] * b.origin;
                const double v = b.active >= 0 ? q[b.active] : b.value;
                if (b.kind == JointKind::Revolute)
                    t.rotate(Eigen::AngleAxisd(v, b.axis));
                else if (b.kind == JointKind::Prismatic)
                    t.translate(v * b.axis);
                poses[i] = t;
            }
            return poses;
        }

        // d p / d q for a world point p fixed to a body.
        void addJacobianTranspose(const std::vector<Eigen::Isometry3d>& poses, int body,
                                  const Eigen::Vector3d& p, const Eigen::Vector3d& direction, double weight,
                                  Eigen::VectorXd& gradient) const
        {
            for (int j : bodies[body].movedBy)
            {
                const int carrier = carriers[j];
                const Eigen::Vector3d axis = poses[carrier].linear() * bodies[carrier].axis;
                const Eigen::Vector3d velocity =
                    bodies[carrier].kind == JointKind::Revolute
                        ? Eigen::Vector3d(axis.cross(p - poses[carrier].translation()))
                        : axis;
                gradient[j] += weight * direction.dot(velocity);
            }
        }

        void gradientAt(const Closest& c, const std::vector<Eigen::Isometry3d>& poses,
                        Eigen::VectorXd& g) const
        {
            g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints.size()));
            const Eigen::Vector3d separation = c.pointA - c.pointB;
            if (!(c.distance > 0) || !std::isfinite(c.distance) || separation.norm() == 0.0)
                return;
            const Eigen::Vector3d direction = separation.normalized();
            if (c.bodyB < 0)
                return addJacobianTranspose(poses, c.bodyA, c.pointA, direction, 1.0, g);
            addJacobianTranspose(poses, c.bodyA, c.pointA, direction, 0.5, g);
            addJacobianTranspose(poses, c.bodyB, c.pointB, -direction, 0.5, g);
        }

        // One FCL object per link geometry, placed at the given link poses.
        std::vector<std::vector<fcl::CollisionObjectd>> place(
            const std::vector<Eigen::Isometry3d>& poses) const
        {
            std::vector<std::vector<fcl::CollisionObjectd>> objects(bodies.size());
            for (std::size_t i = 0; i < bodies.size(); ++i)
                for (const auto& g : bodies[i].geometry)
                {
                    objects[i].emplace_back(g.shape, fcl::Transform3d(poses[i] * g.local));
                    objects[i].back().computeAABB();
                }
            return objects;
        }

        // Half the distance between two links: both move, so half keeps freeRadius() a guarantee.
        static Closest pairDistance(std::vector<std::vector<fcl::CollisionObjectd>>& objects, int a, int b,
                                    const fcl::DistanceRequestd& request)
        {
            Closest closest;
            for (auto& oa : objects[a])
                for (auto& ob : objects[b])
                {
                    fcl::DistanceResultd r;
                    fcl::distance(&oa, &ob, request, r);
                    if (0.5 * r.min_distance < closest.distance)
                        closest = {0.5 * r.min_distance, a, b, r.nearest_points[0], r.nearest_points[1]};
                }
            return closest;
        }

        // Pairs to leave out: those touching at the default configuration (every joint at 0, clamped into
        // its limits; MoveIt's setup assistant's "Default" rule: sphere models overlap there by design), and
        // those whose distance never changes over sampled configurations (a sphere on the axis between
        // them): they cannot collide, and keeping them would cap every clearance at their gap.
        void dropStaticPairs()
        {
            constexpr int kSamples = 32;
            const Eigen::VectorXd lo = bounds.lo(), hi = bounds.hi();
            const fcl::DistanceRequestd request;
            auto defaultObjects = place(forward(Eigen::VectorXd::Zero(lo.size()).cwiseMax(lo).cwiseMin(hi)));
            std::vector<std::vector<std::vector<fcl::CollisionObjectd>>> samples;
            std::mt19937_64 rng(1);
            std::uniform_real_distribution<double> unit(0.0, 1.0);
            for (int k = 0; k < kSamples; ++k)
            {
                Eigen::VectorXd q(lo.size());
                for (Eigen::Index i = 0; i < q.size(); ++i)
                    q[i] = lo[i] + unit(rng) * (hi[i] - lo[i]);
                samples.push_back(place(forward(q)));
            }
            auto isStatic = [&](const std::pair<int, int>& p)
            {
                const double d0 = pairDistance(defaultObjects, p.first, p.second, request).distance;
                if (!(d0 > 0))
                    return true;
                for (auto& objects : samples)
                    if (std::abs(pairDistance(objects, p.first, p.second, request).distance - d0) > 1e-9)
                        return false;
                return true;
            };
            selfPairs.erase(std::remove_if(selfPairs.begin(), selfPairs.end(), isStatic), selfPairs.end());
        }
    };

    namespace
    {
        [[noreturn]] void fail(const std::string& urdf, const std::string& what)
        {
            throw ArgumentError(urdf + ": " + what);
        }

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
                        fail(path, "joint '" + joint->name + "': unsupported type (floating or planar)");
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

        /** Every link of the tree under \e root, parents before children (depth first, in file order),
           without recursion (a chain of thousands of links must not exhaust the stack); a link met twice (a
           joint that makes a link its own ancestor) is refused. */
        void addBodies(const urdf::Link& root, GeometryBuilder& builder, std::vector<Body>& bodies,
                       const std::string& path)
        {
            constexpr std::size_t kMaxLinks = 10000;
            std::vector<std::pair<const urdf::Link*, int>> stack{{&root, -1}};
            std::set<const urdf::Link*> seen;
            while (!stack.empty())
            {
                const auto [link, parent] = stack.back();
                stack.pop_back();
                if (!seen.insert(link).second)
                    fail(path, "link '" + link->name + "' is its own ancestor (the joints form a cycle)");
                if (bodies.size() == kMaxLinks)
                    fail(path, "more than " + std::to_string(kMaxLinks) + " links");
                bodies.push_back(makeBody(*link, parent, builder, path));
                const int self = static_cast<int>(bodies.size()) - 1;
                for (auto child = link->child_links.rbegin(); child != link->child_links.rend(); ++child)
                    stack.emplace_back(child->get(), self);
            }
        }

        std::pair<double, double> jointLimits(const urdf::ModelInterface& urdf, const Body& b,
                                              const std::string& path)
        {
            const auto joint = urdf.getJoint(b.joint);
            if (joint->type == urdf::Joint::CONTINUOUS)
                return {-M_PI, M_PI};
            if (!joint->limits)
                fail(path, "joint '" + b.joint + "': no <limit>");
            const double lo = joint->limits->lower, hi = joint->limits->upper;
            if (!(lo < hi) || !std::isfinite(lo) || !std::isfinite(hi))
                fail(path, "joint '" + b.joint + "': limits inverted or empty (lower " + std::to_string(lo) +
                               ", upper " + std::to_string(hi) + ")");
            return {lo, hi};
        }

        std::vector<int> chainJoints(const std::vector<Body>& bodies, int base, int tip)
        {
            std::vector<int> chain;
            for (int b = tip; b != base; b = bodies[b].parent)
            {
                if (b < 0)
                    return {};
                chain.push_back(b);
            }
            std::reverse(chain.begin(), chain.end());
            return chain;
        }

        std::vector<int> pickActive(const UrdfRobotOptions& o, const std::vector<Body>& bodies,
                                    const std::function<int(const std::string&)>& bodyIndex)
        {
            std::vector<int> picked;
            if (!o.activeJoints.empty())
            {
                for (const auto& name : o.activeJoints)
                {
                    auto it = std::find_if(bodies.begin(), bodies.end(),
                                           [&](const Body& b) { return b.joint == name; });
                    if (it == bodies.end())
                        fail(o.urdf, "unknown joint '" + name + "'");
                    if (it->kind == JointKind::Fixed)
                        fail(o.urdf, "joint '" + name + "' is fixed and cannot be active");
                    picked.push_back(static_cast<int>(it - bodies.begin()));
                }
                return picked;
            }
            std::vector<int> candidates(bodies.size());
            std::iota(candidates.begin(), candidates.end(), 0);
            if (!o.tipLink.empty())
            {
                const int tip = bodyIndex(o.tipLink), base = o.baseLink.empty() ? 0 : bodyIndex(o.baseLink);
                if (tip < 0 || base < 0)
                    fail(o.urdf, "unknown link '" + (tip < 0 ? o.tipLink : o.baseLink) + "'");
                candidates = chainJoints(bodies, base, tip);
                if (candidates.empty())
                    fail(o.urdf, "no chain from '" + bodies[base].name + "' to '" + o.tipLink + "'");
            }
            for (int b : candidates)
                if (bodies[b].kind != JointKind::Fixed)
                    picked.push_back(b);
            if (picked.empty())
                fail(o.urdf, "no movable joints to plan for");
            return picked;
        }

        // Pairs of links with geometry that can move relative to each other, are not parent and child, and
        // are not disabled by the SRDF.
        std::vector<std::pair<int, int>> selfPairs(
            const std::vector<Body>& bodies, const std::vector<std::pair<std::string, std::string>>& disabled)
        {
            std::set<std::pair<std::string, std::string>> skip;
            for (const auto& [a, b] : disabled)
                skip.insert(std::minmax(a, b));
            std::vector<std::pair<int, int>> pairs;
            for (int a = 0; a < static_cast<int>(bodies.size()); ++a)
                for (int b = a + 1; b < static_cast<int>(bodies.size()); ++b)
                {
                    const Body &A = bodies[a], &B = bodies[b];
                    if (A.geometry.empty() || B.geometry.empty() || A.movedBy == B.movedBy || B.parent == a ||
                        skip.count(std::minmax(A.name, B.name)))
                        continue;
                    pairs.emplace_back(a, b);
                }
            return pairs;
        }

        // L = |r| where r_j bounds the distance of any link point from active joint j's axis (1 for a
        // prismatic joint): |dp| <= sum_j r_j |dq_j| <= |r| |dq|.
        double lipschitzBound(const std::vector<Body>& bodies, std::size_t joints)
        {
            Eigen::VectorXd r = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints));
            for (const Body& leaf : bodies)
            {
                double reach = 0.0;
                for (const auto& g : leaf.geometry)
                    reach = std::max(reach, g.reach);
                if (leaf.geometry.empty())
                    continue;
                for (const Body* b = &leaf; b; b = b->parent < 0 ? nullptr : &bodies[b->parent])
                {
                    if (b->active >= 0)
                        r[b->active] = std::max(r[b->active], b->kind == JointKind::Revolute ? reach : 1.0);
                    reach += b->origin.translation().norm() + b->travel;
                }
            }
            return std::max(r.norm(), 1e-12);
        }
    }  // namespace

    namespace
    {
        void addFileBytes(Fingerprint& f, const std::string& path)
        {
            std::ifstream in(path, std::ios::binary);
            f.add(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
        }

        /** \brief The robot's files and the options that pick its joints and self-collision pairs. */
        std::uint64_t robotFingerprint(const UrdfRobotOptions& o)
        {
            Fingerprint f;
            f.add(std::string("URDF robot"));
            addFileBytes(f, o.urdf);
            if (!o.srdf.empty())
                addFileBytes(f, o.srdf);
            for (const std::string& j : o.activeJoints)
                f.add(j);
            f.add(o.baseLink).add(o.tipLink);
            for (const auto& [joint, position] : o.fixedPositions)
                f.add(joint).add(position);
            return f.add(o.selfCollision).add(o.disableDefaultCollisions).value();
        }
    }  // namespace

    UrdfRobot::UrdfRobot(const UrdfRobotOptions& o) : model_(std::make_unique<Model>())
    {
        if (!fs::is_regular_file(o.urdf))
            throw FileError(o.urdf, "URDF file not found");
        // urdfdom warns on stderr about visual-only details (undefined materials); errors still show.
        const auto level = console_bridge::getLogLevel();
        console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
        const auto urdf = urdf::parseURDFFile(o.urdf);
        console_bridge::setLogLevel(level);
        if (!urdf || !urdf->getRoot())
            throw FileError(o.urdf, "not a valid URDF (urdfdom could not parse it)");
        Model& m = *model_;
        m.name = urdf->getName();
        GeometryBuilder builder(o.urdf);
        addBodies(*urdf->getRoot(), builder, m.bodies, o.urdf);

        const std::vector<int> active =
            pickActive(o, m.bodies, [&](const std::string& l) { return m.bodyIndex(l); });
        Eigen::VectorXd lo(active.size()), hi(active.size());
        for (std::size_t i = 0; i < active.size(); ++i)
        {
            Body& b = m.bodies[active[i]];
            b.active = static_cast<int>(i);
            m.joints.push_back(b.joint);
            m.carriers.push_back(active[i]);
            std::tie(lo[i], hi[i]) = jointLimits(*urdf, b, o.urdf);
        }
        m.bounds = Bounds(lo, hi);
        for (const auto& [name, value] : o.fixedPositions)
        {
            auto it = std::find_if(m.bodies.begin(), m.bodies.end(),
                                   [&](const Body& b) { return b.joint == name; });
            if (it == m.bodies.end() || it->kind == JointKind::Fixed)
                fail(o.urdf, "fixed position for unknown or fixed joint '" + name + "'");
            it->value = value;
        }
        for (Body& b : m.bodies)
        {
            if (b.parent >= 0)
                b.movedBy = m.bodies[b.parent].movedBy;
            if (b.active >= 0)
                b.movedBy.push_back(b.active);
            if (b.kind == JointKind::Prismatic)
            {
                const auto [l, h] =
                    b.active >= 0 ? std::pair(lo[b.active], hi[b.active]) : std::pair(b.value, b.value);
                b.travel = std::max(std::abs(l), std::abs(h));
            }
        }
        if (o.selfCollision)
            m.selfPairs =
                selfPairs(m.bodies, o.srdf.empty() ? std::vector<std::pair<std::string, std::string>>{}
                                                   : loadDisabledCollisions(o.srdf));
        if (o.disableDefaultCollisions)
            m.dropStaticPairs();
        lipschitz_ = lipschitzBound(m.bodies, active.size());
        fingerprint_ = robotFingerprint(o);
    }

    UrdfRobot::~UrdfRobot() = default;

    std::size_t UrdfRobot::dimension() const
    {
        return model_->joints.size();
    }
    const std::string& UrdfRobot::name() const
    {
        return model_->name;
    }
    const std::vector<std::string>& UrdfRobot::jointNames() const
    {
        return model_->joints;
    }
    const Bounds& UrdfRobot::jointBounds() const
    {
        return model_->bounds;
    }

    std::string UrdfRobot::description() const
    {
        return "URDF robot '" + model_->name + "', " + std::to_string(dimension()) + " joints, " +
               std::to_string(model_->selfPairs.size()) + " self-collision pairs";
    }

    std::vector<std::string> UrdfRobot::linkNames() const
    {
        std::vector<std::string> names;
        for (const Body& b : model_->bodies)
            names.push_back(b.name);
        return names;
    }

    std::vector<std::pair<std::string, std::string>> UrdfRobot::selfCollisionPairs() const
    {
        std::vector<std::pair<std::string, std::string>> names;
        for (const auto& [a, b] : model_->selfPairs)
            names.emplace_back(model_->bodies[a].name, model_->bodies[b].name);
        return names;
    }

    Eigen::Isometry3d UrdfRobot::linkPose(const std::string& link,
                                          const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        checkConfiguration(q);
        const int i = model_->bodyIndex(link);
        if (i < 0)
            throw ArgumentError("robot '" + model_->name + "' has no link '" + link + "'");
        return model_->forward(q)[i];
    }

    Eigen::VectorXd UrdfRobot::configuration(
        const std::vector<std::pair<std::string, double>>& positions) const
    {
        Eigen::VectorXd q(dimension());
        for (std::size_t i = 0; i < model_->joints.size(); ++i)
        {
            auto it = std::find_if(positions.begin(), positions.end(),
                                   [&](const auto& p) { return p.first == model_->joints[i]; });
            if (it == positions.end())
                throw ArgumentError("no position for joint '" + model_->joints[i] + "'");
            q[static_cast<Eigen::Index>(i)] = it->second;
        }
        return q;
    }

    void UrdfRobot::checkConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        if (static_cast<std::size_t>(q.size()) != dimension())
            throw ArgumentError("robot '" + model_->name + "': configuration has " +
                                std::to_string(q.size()) + " values, not " + std::to_string(dimension()));
    }

    double UrdfRobot::clearance(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                                Eigen::VectorXd* gradient) const
    {
        checkConfiguration(q);
        const Model& m = *model_;
        const auto poses = m.forward(q);
        auto objects = m.place(poses);
        const fcl::DistanceRequestd request(gradient != nullptr);
        Closest closest;
        auto consider = [&](const Closest& c)
        {
            if (c.distance < closest.distance)
                closest = c;
        };
        if (!world.fcl().objects.empty())
            for (std::size_t i = 0; i < m.bodies.size(); ++i)
                for (auto& object : objects[i])
                {
                    fcl::DefaultDistanceData<double> data;
                    data.request = request;
                    world.fcl().manager.distance(&object, &data, fcl::DefaultDistanceFunction);
                    const auto& r = data.result;
                    const bool robotFirst = r.o1 == object.collisionGeometry().get();
                    consider({r.min_distance, static_cast<int>(i), -1, r.nearest_points[robotFirst ? 0 : 1],
                              r.nearest_points[robotFirst ? 1 : 0]});
                }
        for (const auto& [a, b] : m.selfPairs)
            consider(m.pairDistance(objects, a, b, request));
        if (gradient)
            m.gradientAt(closest, poses, *gradient);
        return closest.distance;
    }

    std::vector<std::pair<std::string, std::string>> loadDisabledCollisions(const std::string& path)
    {
        TiXmlDocument doc;
        if (!fs::is_regular_file(path))
            throw FileError(path, "SRDF file not found");
        if (!doc.LoadFile(path))
            throw FileError(path, std::string("not XML: ") + doc.ErrorDesc(), doc.ErrorRow());
        const TiXmlElement* robot = doc.RootElement();
        if (!robot || std::string(robot->Value()) != "robot")
            throw FileError(path, "no <robot> root element");
        std::vector<std::pair<std::string, std::string>> pairs;
        for (const TiXmlElement* e = robot->FirstChildElement("disable_collisions"); e;
             e = e->NextSiblingElement("disable_collisions"))
        {
            const char *a = e->Attribute("link1"), *b = e->Attribute("link2");
            if (!a || !b)
                throw FileError(path, "disable_collisions without link1 and link2", e->Row());
            pairs.emplace_back(a, b);
        }
        return pairs;
    }
}  // namespace ompl_hnt
