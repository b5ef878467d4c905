#pragma once

// The parsed robot behind UrdfRobot: its links as bodies of a kinematic tree, with their collision geometry.
// Shared by the files that build and query it; library-internal.

#include <Eigen/Geometry>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "geometry/FclGeometry.h"
#include "geometry/PrimitiveDistance.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/robot/UrdfRobot.h"
#include "robot/SphereRake.h"

namespace urdf
{
    class Link;
    class ModelInterface;
}  // namespace urdf

namespace ompl_hnt
{
    namespace urdf_model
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
            bool isVirtual = false;                         // an SRDF virtual joint's, not in the URDF
            std::pair<double, double> virtualLimits{0, 0};  // a virtual joint's limits
        };

        /** A link pair checked for self-collision, with the pairs of their geometries (indices into each
            Body::geometry) that are checked: every pair, less those that cannot collide. */
        struct SelfPair
        {
            int a, b;
            std::vector<std::pair<int, int>> geometries;
            /** The active joints that move one link of the pair and not the other: only they change its
                distance (the joints above both move the two rigidly together). */
            std::vector<int> path;
        };

        // The nearest points of the closest pair found so far, for the gradient.
        struct Closest
        {
            double distance = std::numeric_limits<double>::infinity();
            int bodyA = -1, bodyB = -1;  // bodyB = -1: an obstacle
            Eigen::Vector3d pointA, pointB;
        };

        [[noreturn]] inline void fail(const std::string& urdf, const std::string& what)
        {
            throw ArgumentError(urdf + ": " + what);
        }

        /** Every link of the tree under \e root as a body, parents before children (depth first, in file
            order), with its collision geometry; each mesh file is loaded once. Throws FileError or
            ArgumentError naming \e path. */
        std::vector<Body> readBodies(const urdf::Link& root, const std::string& path);

        /** A planar base above the root link \e bodies[0] (the SRDF's virtual joint \e joint, of type
            planar): bodies \e joint/x, \e joint/y (prismatic, in [-reach, reach]) and \e joint/theta
            (revolute about z, in [-pi, pi]), lifting the root so that the lowest point of the links rigidly
            attached to it is at z = 0: the robot stands on the floor. Throws ArgumentError naming \e path
            unless the joint's child link is the root. */
        void addPlanarBase(std::vector<Body>& bodies, const SrdfVirtualJoint& joint, double reach,
                           const std::string& path);

        /** The joint's limits; a continuous joint gets [-pi, pi]. */
        std::pair<double, double> jointLimits(const urdf::ModelInterface& urdf, const Body& b,
                                              const std::string& path);

        /** The bodies whose joints are planned for: the options' joints, else the movable joints of the
            base-to-tip chain, else every movable joint. */
        std::vector<int> pickActive(const UrdfRobotOptions& o, const std::vector<Body>& bodies,
                                    const std::function<int(const std::string&)>& bodyIndex);

        /** Pairs of links with geometry that can move relative to each other, are not parent and child,
            and are not disabled (by the SRDF), each with all its geometry pairs. */
        std::vector<SelfPair> selfPairs(const std::vector<Body>& bodies,
                                        const std::vector<std::pair<std::string, std::string>>& disabled);

        /** Per active joint, how far any link point lies from the joint's axis (1 for a prismatic joint): no
            link point moves farther than sum_j r_j |dq_j|, nor than |r| |dq|. */
        Eigen::VectorXd jointReach(const std::vector<Body>& bodies, std::size_t joints);
    }  // namespace urdf_model

    struct UrdfRobot::Model
    {
        std::string name;
        std::vector<urdf_model::Body> bodies;  // parents before children
        std::vector<std::string> joints;
        std::vector<int> carriers;  // the body each active joint moves
        Bounds bounds;
        std::vector<urdf_model::SelfPair> selfPairs;
        bool planarBase = false;  // bodies 0, 1, 2 are the base's x, y and theta

        int bodyIndex(const std::string& link) const;
        /** Every body's world pose at \e q. */
        std::vector<Eigen::Isometry3d> forward(const Eigen::Ref<const Eigen::VectorXd>& q) const;
        /** forward() into \e poses, reusing its storage: no allocation once it has held them. */
        void forward(const Eigen::Ref<const Eigen::VectorXd>& q, std::vector<Eigen::Isometry3d>& poses) const;
        /** forward() into this thread's buffer, the collision queries' poses without an allocation each. */
        const std::vector<Eigen::Isometry3d>& forwardInThread(
            const Eigen::Ref<const Eigen::VectorXd>& q) const;
        /** Adds weight * direction . d p / d q for a world point p fixed to \e body. */
        void addJacobianTranspose(const std::vector<Eigen::Isometry3d>& poses, int body,
                                  const Eigen::Vector3d& p, const Eigen::Vector3d& direction, double weight,
                                  Eigen::VectorXd& gradient) const;
        /** d clearance / d q of the closest pair \e c. */
        void gradientAt(const urdf_model::Closest& c, const std::vector<Eigen::Isometry3d>& poses,
                        Eigen::VectorXd& g) const;
        /** One FCL object per link geometry, placed at the given link poses. */
        std::vector<std::vector<fcl::CollisionObjectd>> place(
            const std::vector<Eigen::Isometry3d>& poses) const;
        /** Half the distance between two links over the pair's geometries: both move, so half keeps
            freeRadius() a guarantee. */
        static urdf_model::Closest pairDistance(std::vector<std::vector<fcl::CollisionObjectd>>& objects,
                                                const urdf_model::SelfPair& pair,
                                                const fcl::DistanceRequestd& request);
        /** Leaves out the self-collision pairs that touch at the default configuration, and the geometry
            pairs (then link pairs left with none) that never change distance. */
        void dropStaticPairs();
        /** Fills every self pair's path. */
        void setPairPaths();
        /** The nearest link-obstacle pair by FCL, the links placed as \e objects. */
        static urdf_model::Closest closestObstacle(const CollisionWorld& world,
                                                   std::vector<std::vector<fcl::CollisionObjectd>>& objects,
                                                   const fcl::DistanceRequestd& request);
        /** UrdfRobot::freeStepAt() by FCL; \e rates: per joint, how fast its motion moves a link point. */
        double fclFreeStep(const CollisionWorld& world, const std::vector<Eigen::Isometry3d>& poses,
                           const Eigen::VectorXd& rates) const;

        // The sphere model: every link shape a sphere (UrdfSphereModel.cpp).
        struct Sphere
        {
            Eigen::Vector3d local;  // centre in the link frame
            double radius;
        };
        std::vector<Sphere> spheres;  // every body's, in body order; empty unless all shapes are spheres
        std::vector<std::size_t> firstSphere;  // per body and one past the last: its range in spheres
        std::vector<double> sphereReach;       // per body: a ball about the link origin holding its spheres
        /** Fills spheres (and the rake) when every geometry is an FCL sphere; \e false otherwise. */
        bool buildSphereModel();
        /** The sphere model for the SIMD core (UrdfSphereRake.cpp): the tree, its spheres and the
            self-collision sphere pairs in float, with a margin above the float rounding of its reach. */
        rake::Model buildRake() const;
        rake::Model rake;
        /** The first body holding a shape that is not a sphere, when others are spheres (a sphere model
            with a box or mesh left in it); -1 otherwise. */
        int mixedSphereModelBody() const;
        /** clearance() in closed form: the same value and gradient as FCL's; without the self-collision
            pairs unless \e withSelf; exact below \e cap, \e cap above it. */
        double sphereClearance(const PrimitiveDistance& world, const std::vector<Eigen::Isometry3d>& poses,
                               Eigen::VectorXd* gradient, bool withSelf = true,
                               double cap = std::numeric_limits<double>::infinity()) const;
        /** Every sphere's world centre at \e poses into \e centres. */
        void placeSpheres(const std::vector<Eigen::Isometry3d>& poses, Eigen::Vector3d* centres) const;
        /** Into \e closest, the nearest sphere-obstacle pair when nearer than it already holds. */
        void closestSphereObstacle(const PrimitiveDistance& world,
                                   const std::vector<Eigen::Isometry3d>& poses,
                                   const Eigen::Vector3d* centres, urdf_model::Closest& closest) const;
        /** fclFreeStep() in closed form. */
        double sphereFreeStep(const PrimitiveDistance& world, const std::vector<Eigen::Isometry3d>& poses,
                              const Eigen::VectorXd& rates) const;
        /** sphereClearance() > 0, by overlap tests that stop at the first contact. */
        bool spheresFree(const PrimitiveDistance& world, const std::vector<Eigen::Isometry3d>& poses) const;
    };
}  // namespace ompl_hnt
