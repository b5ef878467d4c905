#include "ompl_hnt/robot/UrdfRobot.h"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>

#include "UrdfModel.h"
#include "ompl_hnt/util/Fingerprint.h"
#include "util/Utf8.h"

namespace ompl_hnt
{
    using namespace urdf_model;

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

        /** \brief Collects urdfdom's error messages while it parses, instead of printing them. */
        class UrdfMessages : public console_bridge::OutputHandler
        {
          public:
            void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override
            {
                if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
                    errors.push_back(text);
            }
            std::vector<std::string> errors;
        };

        /** \brief The parsed URDF. urdfdom drops a collision element it cannot read (a NaN radius, a
           malformed origin) and carries on with a smaller robot; that is refused here, with urdfdom's own
           words. */
        urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& path)
        {
            checkUtf8File(path);
            static std::mutex consoleHandler;  // console_bridge's handler is global
            UrdfMessages messages;
            urdf::ModelInterfaceSharedPtr urdf;
            {
                std::lock_guard<std::mutex> lock(consoleHandler);
                struct Listening  // restores the previous handler however parsing ends
                {
                    explicit Listening(UrdfMessages& m) { console_bridge::useOutputHandler(&m); }
                    ~Listening() { console_bridge::restorePreviousOutputHandler(); }
                } listening(messages);
                urdf = urdf::parseURDFFile(path);
            }
            std::string said;
            bool droppedCollision = false;
            for (const std::string& e : messages.errors)
            {
                said += (said.empty() ? "" : "; ") + e;
                droppedCollision = droppedCollision || e.find("collision") != std::string::npos;
            }
            if (!urdf || !urdf->getRoot())
                throw FileError(path,
                                "not a valid URDF (urdfdom: " + (said.empty() ? "no root link" : said) + ")");
            if (droppedCollision)
                throw FileError(path, "a collision element cannot be read (urdfdom: " + said + ")");
            return urdf;
        }
        /** Refuses links that urdfdom parsed but that hang from no path to the root (a link that is its own
            parent, a loop of joints cut off from the root): urdfdom leaves them out of the tree, and the
           robot would silently be smaller than its file says. */
        void refuseDetachedLinks(const urdf::ModelInterface& urdf, const std::vector<Body>& bodies,
                                 const std::string& path)
        {
            if (urdf.links_.size() == bodies.size())
                return;
            std::set<std::string> attached;
            for (const Body& b : bodies)
                attached.insert(b.name);
            std::string detached;
            std::size_t count = 0;
            for (const auto& [name, link] : urdf.links_)
                if (!attached.count(name) && ++count <= 5)
                    detached += (detached.empty() ? "'" : ", '") + name + "'";
            if (count > 5)
                detached += " and " + std::to_string(count - 5) + " more";
            throw FileError(path, std::string(count == 1 ? "link " : "links ") + detached +
                                      (count == 1 ? " is" : " are") + " not attached to the root link '" +
                                      urdf.getRoot()->name +
                                      "' (a link that is its own parent, or a loop of joints cut off from "
                                      "the root)");
        }

        /** The SRDF's virtual joints above the root: a planar one adds the base's joints (true); a fixed or
            floating one changes nothing (the base stays where it is, as in MoveIt's arm groups, which leave a
            floating joint out); a second planar one is refused. */
        bool addVirtualJoints(std::vector<Body>& bodies, const UrdfRobotOptions& o)
        {
            bool planar = false;
            for (const SrdfVirtualJoint& j : loadVirtualJoints(o.srdf))
            {
                if (j.type != "planar")
                    continue;
                if (planar)
                    throw FileError(o.srdf, "virtual_joint '" + j.name + "': a second planar base", j.line);
                addPlanarBase(bodies, j, UrdfRobot::kPlanarBaseReach, o.srdf);
                planar = true;
            }
            return planar;
        }
    }  // namespace

    UrdfRobot::UrdfRobot(const UrdfRobotOptions& o) : model_(std::make_unique<Model>())
    {
        if (!std::filesystem::is_regular_file(o.urdf))
            throw FileError(o.urdf, "URDF file not found");
        const auto urdf = parseUrdf(o.urdf);
        Model& m = *model_;
        m.name = urdf->getName();
        m.bodies = readBodies(*urdf->getRoot(), o.urdf);
        refuseDetachedLinks(*urdf, m.bodies, o.urdf);
        if (!o.srdf.empty())
            m.planarBase = addVirtualJoints(m.bodies, o);

        const std::vector<int> active =
            pickActive(o, m.bodies, [&](const std::string& l) { return m.bodyIndex(l); });
        if (active.size() > kMaxMovableJoints)
            throw FileError(o.urdf, std::to_string(active.size()) +
                                        " movable joints to plan with, more than " +
                                        std::to_string(kMaxMovableJoints) +
                                        " (UrdfRobot::kMaxMovableJoints); name the joints to plan with");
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
        for (const auto& fixed : o.fixedPositions)
        {
            auto it = std::find_if(m.bodies.begin(), m.bodies.end(),
                                   [&](const Body& b) { return b.joint == fixed.first; });
            if (it == m.bodies.end() || it->kind == JointKind::Fixed)
                fail(o.urdf, "fixed position for unknown or fixed joint '" + fixed.first + "'");
            it->value = fixed.second;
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
        if (m.selfPairs.size() > kMaxSelfCollisionPairs)
            throw FileError(o.urdf, std::to_string(m.selfPairs.size()) +
                                        " link pairs for self-collision, more than " +
                                        std::to_string(kMaxSelfCollisionPairs) +
                                        " (UrdfRobot::kMaxSelfCollisionPairs); an SRDF's disable_collisions "
                                        "leaves pairs out");
        if (o.disableDefaultCollisions)
            m.dropStaticPairs();
        m.setPairPaths();
        jointReach_ = urdf_model::jointReach(m.bodies, active.size());
        lipschitz_ = std::max(jointReach_.norm(), 1e-12);
        if (o.sphereModel && !m.buildSphereModel())
            if (const int body = m.mixedSphereModelBody(); body >= 0)
                std::fprintf(
                    stderr,
                    "ompl_hnt: warning: %s: link '%s' has a collision shape that is not a sphere, so "
                    "the robot's distances come from FCL, not from the sphere model's closed forms\n",
                    o.urdf.c_str(), m.bodies[static_cast<std::size_t>(body)].name.c_str());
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
               std::to_string(model_->selfPairs.size()) + " self-collision pairs, " +
               (isSphereModel() ? "sphere model (closed-form distances among primitives)"
                                : "FCL distances (not every link shape is a sphere)");
    }

    bool UrdfRobot::hasPlanarBase() const
    {
        return model_->planarBase;
    }

    bool UrdfRobot::isSphereModel() const
    {
        return !model_->spheres.empty();
    }

    double UrdfRobot::freeStep(double clearance, const Eigen::Ref<const Eigen::VectorXd>& direction) const
    {
        return clearance / std::max(jointReach_.dot(direction.cwiseAbs()), 1e-12);
    }

    bool UrdfRobot::isFree(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        if (!isSphereModel() || !world.primitives())
            return clearance(world, q) > 0.0;
        checkConfiguration(q);
        return model_->spheresFree(*world.primitives(), model_->forwardInThread(q));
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
        for (const auto& p : model_->selfPairs)
            names.emplace_back(model_->bodies[p.a].name, model_->bodies[p.b].name);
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

    std::vector<UrdfRobot::PosedLink> UrdfRobot::posedLinks(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        checkConfiguration(q);
        const std::vector<Eigen::Isometry3d> poses = model_->forward(q);
        std::vector<PosedLink> links;
        for (std::size_t b = 0; b < model_->bodies.size(); ++b)
        {
            PosedLink link{model_->bodies[b].name, model_->bodies[b].parent, poses[b], {}};
            if (!model_->spheres.empty())
                for (std::size_t s = model_->firstSphere[b]; s < model_->firstSphere[b + 1]; ++s)
                    link.spheres.emplace_back(poses[b] * model_->spheres[s].local, model_->spheres[s].radius);
            links.push_back(std::move(link));
        }
        return links;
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
        return distance(world, q, gradient, true, std::numeric_limits<double>::infinity());
    }

    double UrdfRobot::obstacleClearance(const CollisionWorld& world,
                                        const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::VectorXd* gradient,
                                        double cap) const
    {
        return distance(world, q, gradient, false, cap);
    }

    bool UrdfRobot::checksSelfCollision() const
    {
        return !model_->selfPairs.empty();
    }

    double UrdfRobot::distance(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                               Eigen::VectorXd* gradient, bool withSelf, double cap) const
    {
        checkConfiguration(q);
        const Model& m = *model_;
        const std::vector<Eigen::Isometry3d>& poses = m.forwardInThread(q);
        if (isSphereModel() && world.primitives())
            return m.sphereClearance(*world.primitives(), poses, gradient, withSelf, cap);
        auto objects = m.place(poses);
        const fcl::DistanceRequestd request(gradient != nullptr);
        Closest closest = m.closestObstacle(world, objects, request);
        static const std::vector<SelfPair> kNone;
        for (const auto& p : withSelf ? m.selfPairs : kNone)
            if (const Closest c = m.pairDistance(objects, p, request); c.distance < closest.distance)
                closest = c;
        if (gradient)
            m.gradientAt(closest, poses, *gradient);
        return closest.distance;
    }

    Closest UrdfRobot::Model::closestObstacle(const CollisionWorld& world,
                                              std::vector<std::vector<fcl::CollisionObjectd>>& objects,
                                              const fcl::DistanceRequestd& request)
    {
        Closest closest;
        if (world.fcl().objects.empty())
            return closest;
        for (std::size_t i = 0; i < objects.size(); ++i)
            for (auto& object : objects[i])
            {
                fcl::DefaultDistanceData<double> data;
                data.request = request;
                world.fcl().manager.distance(&object, &data, fcl::DefaultDistanceFunction);
                const auto& r = data.result;
                const bool robotFirst = r.o1 == object.collisionGeometry().get();
                if (r.min_distance < closest.distance)
                    closest = {r.min_distance, static_cast<int>(i), -1, r.nearest_points[robotFirst ? 0 : 1],
                               r.nearest_points[robotFirst ? 1 : 0]};
            }
        return closest;
    }

    double UrdfRobot::freeStepAt(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 const Eigen::Ref<const Eigen::VectorXd>& direction) const
    {
        checkConfiguration(q);
        const Model& m = *model_;
        const Eigen::VectorXd rates = jointReach_.cwiseProduct(direction.cwiseAbs());
        const std::vector<Eigen::Isometry3d>& poses = m.forwardInThread(q);
        if (isSphereModel() && world.primitives())
            return m.sphereFreeStep(*world.primitives(), poses, rates);
        return m.fclFreeStep(world, poses, rates);
    }

    const std::vector<FlatObstacle>* UrdfRobot::rakeObstacles(const CollisionWorld& world) const
    {
        return isSphereModel() && world.primitives() ? world.primitives()->flat() : nullptr;
    }

    std::size_t UrdfRobot::batchWidth(const CollisionWorld& world) const
    {
        return rakeObstacles(world) ? rake::width() : 1;
    }

    std::size_t UrdfRobot::firstNotFree(const CollisionWorld& world, const double* states, std::size_t count,
                                        bool inOrder) const
    {
        const std::vector<FlatObstacle>* obstacles = rakeObstacles(world);
        if (!obstacles)
            return Robot::firstNotFree(world, states, count, inOrder);
        return rake::firstCollision(model_->rake, *obstacles, states, dimension(), count, inOrder);
    }

    void UrdfRobot::freeStepsAt(const CollisionWorld& world, const double* states, std::size_t count,
                                const Eigen::Ref<const Eigen::VectorXd>& direction, double* steps) const
    {
        const std::vector<FlatObstacle>* obstacles = rakeObstacles(world);
        if (!obstacles)
            return Robot::freeStepsAt(world, states, count, direction, steps);
        thread_local Eigen::VectorXd rates;
        rates = jointReach_.cwiseProduct(direction.cwiseAbs());
        rake::freeSteps(model_->rake, *obstacles, states, dimension(), count, rates.data(), steps);
    }

    void UrdfRobot::obstacleClearances(const CollisionWorld& world, const double* states, std::size_t count,
                                       double cap, double* distances) const
    {
        const std::vector<FlatObstacle>* obstacles = rakeObstacles(world);
        if (!obstacles)
            return Robot::obstacleClearances(world, states, count, cap, distances);
        rake::obstacleDistances(model_->rake, *obstacles, states, dimension(), count, distances);
    }
}  // namespace ompl_hnt
