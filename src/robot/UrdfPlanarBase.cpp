#include <cmath>
#include <limits>

#include "UrdfModel.h"

// A planar base (MoveIt's SRDF virtual_joint type="planar"): three joints above the root link.
namespace ompl_hnt::urdf_model
{
    namespace
    {
        /** The lowest z of the geometry of the links rigidly attached to the root (bodies[0] at the origin):
            what the robot stands on. */
        double lowestRigidPoint(const std::vector<Body>& bodies)
        {
            std::vector<Eigen::Isometry3d> pose(bodies.size(), Eigen::Isometry3d::Identity());
            std::vector<bool> rigid(bodies.size(), true);
            double lowest = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < bodies.size(); ++i)
            {
                const Body& b = bodies[i];
                if (b.parent >= 0)
                {
                    rigid[i] = rigid[b.parent] && b.kind == JointKind::Fixed;
                    pose[i] = pose[b.parent] * b.origin;
                }
                if (!rigid[i])
                    continue;
                for (const Geometry& g : b.geometry)
                {
                    fcl::CollisionObjectd placed(g.shape, pose[i] * g.local);
                    placed.computeAABB();
                    lowest = std::min(lowest, placed.getAABB().min_[2]);
                }
            }
            return std::isfinite(lowest) ? lowest : 0.0;
        }

        Body virtualBody(const std::string& name, int parent, JointKind kind, const Eigen::Vector3d& axis,
                         std::pair<double, double> limits)
        {
            Body b;
            b.name = b.joint = name;
            b.parent = parent;
            b.kind = kind;
            b.axis = axis;
            b.isVirtual = true;
            b.virtualLimits = limits;
            return b;
        }
    }  // namespace

    void addPlanarBase(std::vector<Body>& bodies, const SrdfVirtualJoint& joint, double reach,
                       const std::string& path)
    {
        if (bodies.empty() || joint.childLink != bodies.front().name)
            fail(path, "virtual joint '" + joint.name + "': child link '" + joint.childLink +
                           "' is not the URDF's root link '" + (bodies.empty() ? "" : bodies.front().name) +
                           "'");
        const double lift = -lowestRigidPoint(bodies);
        std::vector<Body> base{virtualBody(joint.name + "/x", -1, JointKind::Prismatic,
                                           Eigen::Vector3d::UnitX(), {-reach, reach}),
                               virtualBody(joint.name + "/y", 0, JointKind::Prismatic,
                                           Eigen::Vector3d::UnitY(), {-reach, reach}),
                               virtualBody(joint.name + "/theta", 1, JointKind::Revolute,
                                           Eigen::Vector3d::UnitZ(), {-M_PI, M_PI})};
        base.front().origin = Eigen::Translation3d(0, 0, lift);  // above the prismatic joints: not in reach
        const int shift = static_cast<int>(base.size());
        for (Body& b : bodies)
            b.parent = b.parent < 0 ? shift - 1 : b.parent + shift;
        bodies.insert(bodies.begin(), base.begin(), base.end());
    }
}  // namespace ompl_hnt::urdf_model
