#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "ompl_hnt/geometry/Bounds.h"
#include "ompl_hnt/robot/Robot.h"

namespace ompl_hnt
{
    struct FlatObstacle;

    /** \brief What to load for a UrdfRobot. */
    struct UrdfRobotOptions
    {
        std::string urdf;  ///< URDF file path
        /** Optional SRDF: its disable_collisions pairs are left out of self-collision, and a virtual_joint
            of type planar on the root link makes the base move (see UrdfRobot). */
        std::string srdf;
        /** Active joints, in C-space order. Empty: the movable joints of the chain baseLink -> tipLink when
            tipLink is set, else every movable joint of the tree (depth first, in file order). */
        std::vector<std::string> activeJoints;
        std::string baseLink;  ///< chain start (default: the root link); only with tipLink
        std::string tipLink;   ///< chain end
        /** Positions of movable joints that are not active (default 0), by name. */
        std::vector<std::pair<std::string, double>> fixedPositions;
        bool selfCollision = true;  ///< check link pairs that can move relative to each other
        /** Leave out self-collision pairs already touching at the default configuration (every joint at 0,
            clamped into its limits; MoveIt's setup assistant's "Default" rule: sphere models overlap by
            design), and pairs of link geometries (a sphere of each, say) whose distance is the same in 32
            sampled configurations: they cannot collide, and would cap every clearance at their gap. */
        bool disableDefaultCollisions = false;
        /** When every link shape is a sphere (VAMP's spherized robots): closed-form distances to boxes,
            spheres and cylinders instead of FCL's (the same values, 20+ times faster), and FCL sphere by
            sphere to a mesh obstacle near enough to matter. false: FCL always, the reference. */
        bool sphereModel = true;
    };

    /** \brief A robot arm from a URDF (urdfdom): revolute, continuous and prismatic joints, forward
        kinematics in Eigen, link collision geometry from URDF boxes, cylinders, spheres and meshes (STL/DAE
        via assimp into FCL BVH models). Its configuration is the vector of active joint positions.

        Clearance is the smallest distance between a link and an obstacle, or half the smallest distance
        between two links that can move relative to each other (both move, so half keeps freeRadius()
        valid), skipping parent/child links and the SRDF's disabled pairs; obstacleClearance(), what the speed
        field reads, leaves the link pairs out. Its gradient maps the nearest
        points' separation direction through the link Jacobians. freeRadius(c) = c / L, with L a Lipschitz
        bound of link-point motion per unit of joint motion: no point of any link moves more than L |dq|;
        freeStep() bounds each joint's share instead, so a motion of the wrist steps farther than one of the
        shoulder. Distances come from FCL, or, for a sphere model, from closed forms (meshes sphere by sphere;
        UrdfRobotOptions::sphereModel; description() says which), whose isFree() stops at the first contact.

        An SRDF virtual_joint of type planar on the root link (MoveIt's mobile bases) adds three joints in
        front of the others: the base's x and y (in [-kPlanarBaseReach, kPlanarBaseReach] metres) and its
        heading theta about z (in [-pi, pi], without wrap-around), and lifts the robot so that the lowest
       point of the links fixed to the root is at z = 0: it stands on the floor. A fixed or floating virtual
       joint changes nothing: the base stays where the URDF puts it (MoveIt's arm groups leave a floating
       joint out).

        Mesh paths: "package://p/rest" and plain relative paths resolve against the URDF's directory
        ("rest" relative to it, then "p/rest"), "file://" is absolute. Continuous joints get [-pi, pi]
        (no wrap-around); mimic tags are ignored (such a joint is an independent joint). Immutable; const
       methods are thread-safe. */
    class UrdfRobot final : public Robot
    {
      public:
        /** \brief Throws FileError for an unreadable URDF/SRDF or a missing mesh (naming the link and the
            file), ArgumentError for an unknown or fixed active joint, a chain that does not exist, an
            unsupported joint type (floating, planar: a planar base comes from the SRDF) or inverted joint
            limits (naming the joint). */
        explicit UrdfRobot(const UrdfRobotOptions& options);
        ~UrdfRobot() override;
        UrdfRobot(const UrdfRobot&) = delete;
        UrdfRobot& operator=(const UrdfRobot&) = delete;

        std::size_t dimension() const override;
        std::string description() const override;
        double clearance(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                         Eigen::VectorXd* gradient = nullptr) const override;
        /** \brief The smallest distance between a link and an obstacle (self-collision pairs left out). */
        double obstacleClearance(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 Eigen::VectorXd* gradient = nullptr,
                                 double cap = std::numeric_limits<double>::infinity()) const override;
        /** \brief Whether any link pair is checked for self-collision. */
        bool checksSelfCollision() const override;
        /** \brief For a sphere model: overlap tests that stop at the first contact. */
        bool isFree(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q) const override;
        double freeRadius(double clearance) const override { return clearance / lipschitz_; }
        /** \brief clearance / (r . |direction|), with r_j the farthest any link point lies from joint j's
           axis (1 for a prismatic joint): no link point moves more than sum_j r_j |dq_j|. At least
           freeRadius(). */
        double freeStep(double clearance, const Eigen::Ref<const Eigen::VectorXd>& direction) const override;
        /** \brief The least of: the obstacle distance over r . |direction|, and each self-collision pair's
            whole gap over the share of r . |direction| of the joints between its two links (the joints above
            both move them together, keeping their distance): self-collision never shortens a step of a
            mobile base, nor of the joints above both links. At least freeStep(clearance(world, q)). */
        double freeStepAt(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                          const Eigen::Ref<const Eigen::VectorXd>& direction) const override;
        /** \brief The SIMD width of the core (SphereRake) for a sphere model among primitive obstacles,
         * else 1. */
        std::size_t batchWidth(const CollisionWorld& world) const override;
        /** \brief For a sphere model among primitive obstacles (no mesh): in SIMD batches (SphereRake). */
        std::size_t firstNotFree(const CollisionWorld& world, const double* states, std::size_t count,
                                 bool inOrder = true) const override;
        /** \brief For a sphere model among primitive obstacles (no mesh): in SIMD batches (SphereRake). */
        void freeStepsAt(const CollisionWorld& world, const double* states, std::size_t count,
                         const Eigen::Ref<const Eigen::VectorXd>& direction, double* steps) const override;
        /** \brief For a sphere model among primitive obstacles (no mesh): in SIMD batches (SphereRake). */
        void obstacleClearances(const CollisionWorld& world, const double* states, std::size_t count,
                                double cap, double* distances) const override;
        /** \brief Hashes the URDF's and SRDF's bytes and the options that choose joints and pairs. */
        std::uint64_t fingerprint() const override { return fingerprint_; }

        /** \brief The robot's name in the URDF. */
        const std::string& name() const;
        /** \brief Active joint names, in C-space order. */
        const std::vector<std::string>& jointNames() const;
        /** \brief The active joints' limits: the configuration space. */
        const Bounds& jointBounds() const;
        /** \brief Every link name, parents before children. */
        std::vector<std::string> linkNames() const;
        /** \brief World pose of a link at \e q. Throws ArgumentError for an unknown link or a wrong-sized q.
         */
        Eigen::Isometry3d linkPose(const std::string& link, const Eigen::Ref<const Eigen::VectorXd>& q) const;
        /** \brief A link at a configuration, for drawing: its world pose, its parent's index in posedLinks()
            (-1 for the root) and, in a sphere model, its spheres in world coordinates. */
        struct PosedLink
        {
            std::string name;
            int parent = -1;
            Eigen::Isometry3d pose;
            std::vector<std::pair<Eigen::Vector3d, double>> spheres;  ///< centre and radius
        };
        /** \brief Every link at \e q, parents before children. */
        std::vector<PosedLink> posedLinks(const Eigen::Ref<const Eigen::VectorXd>& q) const;
        /** \brief Link pairs checked for self-collision. */
        std::vector<std::pair<std::string, std::string>> selfCollisionPairs() const;
        /** \brief How far from the origin a planar base's x and y reach, in metres, until a scene bounds them
            (loadArmScene() takes its obstacles' box). */
        static constexpr double kPlanarBaseReach = 10.0;
        /** \brief The joints (and virtual links, first in linkNames()) a planar base adds: x, y, theta. */
        static constexpr std::size_t kPlanarBaseJoints = 3;
        /** \brief The most links a URDF may have, movable joints a robot may plan with (its C-space
            dimension), and link pairs its self-collision may check: the costs of loading grow with their
            squares (a 1,000-link chain of movable joints takes 8.5 s and 1 GB), and no planning model comes
            near them (VAMP's UR5: 6 joints, 54 pairs; Spot on its base: 10 joints, 71 pairs). */
        static constexpr std::size_t kMaxLinks = 2000;
        static constexpr std::size_t kMaxMovableJoints = 64;
        static constexpr std::size_t kMaxSelfCollisionPairs = 20000;
        /** \brief Whether the SRDF makes the base planar: the first three joints are then its x, y and theta
            (named VIRTUAL_JOINT/x, /y, /theta as in MoveIt). */
        bool hasPlanarBase() const;
        /** \brief Whether every link shape is a sphere, so that clearance takes the closed-form path. */
        bool isSphereModel() const;
        /** \brief The bound L of freeRadius(). */
        double lipschitz() const { return lipschitz_; }
        /** \brief The per-joint bounds r of freeStep(); lipschitz() is |r|. */
        const Eigen::VectorXd& jointReach() const { return jointReach_; }
        /** \brief \e q in the order of jointNames() from (name, position) pairs; joints not listed are
            ignored, and an active joint that is missing throws ArgumentError naming it. */
        Eigen::VectorXd configuration(const std::vector<std::pair<std::string, double>>& positions) const;

      private:
        /** \brief Throws ArgumentError unless q has dimension() values. */
        void checkConfiguration(const Eigen::Ref<const Eigen::VectorXd>& q) const;
        /** \brief clearance(), with the self-collision pairs only when \e withSelf, exact below \e cap. */
        double distance(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                        Eigen::VectorXd* gradient, bool withSelf, double cap) const;

        /** \brief The world's obstacles for the SIMD core, or null where it does not apply (not a sphere
            model, a mesh in the world). */
        const std::vector<FlatObstacle>* rakeObstacles(const CollisionWorld& world) const;

        struct Model;
        std::unique_ptr<Model> model_;
        double lipschitz_ = 1.0;
        Eigen::VectorXd jointReach_;
        std::uint64_t fingerprint_ = 0;
    };

    /** \brief The link pairs of an SRDF's disable_collisions elements. Throws FileError when the file is
        unreadable or not XML, or an element lacks link1/link2. */
    std::vector<std::pair<std::string, std::string>> loadDisabledCollisions(const std::string& srdfPath);

    /** \brief An SRDF virtual_joint: how the robot's root link moves relative to a world frame (MoveIt's
        meaning: fixed, planar x, y, theta, or floating). */
    struct SrdfVirtualJoint
    {
        std::string name, type, parentFrame, childLink;
        int line = 0;  ///< where the element is in the file
    };

    /** \brief An SRDF's virtual_joint elements. Throws FileError when the file is unreadable or not XML, or
        an element lacks an attribute or has a type other than fixed, planar and floating. */
    std::vector<SrdfVirtualJoint> loadVirtualJoints(const std::string& srdfPath);
}  // namespace ompl_hnt
