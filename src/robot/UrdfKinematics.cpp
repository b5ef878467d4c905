#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "UrdfModel.h"

// The kinematic tree: forward kinematics, Jacobians, which joints are active and their limits.
namespace ompl_hnt
{
    using namespace urdf_model;

    int UrdfRobot::Model::bodyIndex(const std::string& link) const
    {
        for (std::size_t i = 0; i < bodies.size(); ++i)
            if (bodies[i].name == link)
                return static_cast<int>(i);
        return -1;
    }

    std::vector<Eigen::Isometry3d> UrdfRobot::Model::forward(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        std::vector<Eigen::Isometry3d> poses;
        forward(q, poses);
        return poses;
    }

    const std::vector<Eigen::Isometry3d>& UrdfRobot::Model::forwardInThread(
        const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        thread_local std::vector<Eigen::Isometry3d> poses;
        forward(q, poses);
        return poses;
    }

    void UrdfRobot::Model::forward(const Eigen::Ref<const Eigen::VectorXd>& q,
                                   std::vector<Eigen::Isometry3d>& poses) const
    {
        poses.resize(bodies.size());
        for (std::size_t i = 0; i < bodies.size(); ++i)
        {
            const Body& b = bodies[i];
            Eigen::Isometry3d t = b.parent < 0 ? b.origin : poses[b.parent] * b.origin;
            const double v = b.active >= 0 ? q[b.active] : b.value;
            if (b.kind == JointKind::Revolute)
                t.rotate(Eigen::AngleAxisd(v, b.axis));
            else if (b.kind == JointKind::Prismatic)
                t.translate(v * b.axis);
            poses[i] = t;
        }
    }

    // d p / d q for a world point p fixed to a body.
    void UrdfRobot::Model::addJacobianTranspose(const std::vector<Eigen::Isometry3d>& poses, int body,
                                                const Eigen::Vector3d& p, const Eigen::Vector3d& direction,
                                                double weight, Eigen::VectorXd& gradient) const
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

    void UrdfRobot::Model::gradientAt(const Closest& c, const std::vector<Eigen::Isometry3d>& poses,
                                      Eigen::VectorXd& g) const
    {
        g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints.size()));
        const Eigen::Vector3d separation = c.pointA - c.pointB;
        if (c.bodyA < 0 || !(c.distance > 0) || !std::isfinite(c.distance) || separation.norm() == 0.0)
            return;
        const Eigen::Vector3d direction = separation.normalized();
        if (c.bodyB < 0)
            return addJacobianTranspose(poses, c.bodyA, c.pointA, direction, 1.0, g);
        addJacobianTranspose(poses, c.bodyA, c.pointA, direction, 0.5, g);
        addJacobianTranspose(poses, c.bodyB, c.pointB, -direction, 0.5, g);
    }

    namespace
    {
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

    }  // namespace

    namespace urdf_model
    {
        std::pair<double, double> jointLimits(const urdf::ModelInterface& urdf, const Body& b,
                                              const std::string& path)
        {
            if (b.isVirtual)
                return b.virtualLimits;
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

    }  // namespace urdf_model
}  // namespace ompl_hnt
