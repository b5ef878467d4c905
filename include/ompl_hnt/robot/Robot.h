#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <string>

namespace ompl_hnt
{
    class CollisionWorld;

    /** \brief A robot maps a configuration to its clearance against a CollisionWorld. The point robot is
        the first; arms (URDF) implement the same interface. Implementations are immutable and their const
        methods thread-safe. */
    class Robot
    {
      public:
        virtual ~Robot() = default;

        /** \brief Configuration-space dimension. */
        virtual std::size_t dimension() const = 0;

        /** \brief Short human-readable description, e.g. "point robot, radius 0.1". */
        virtual std::string description() const = 0;

        /** \brief Distance from the robot at \e q to the nearest obstacle; <= 0 means in collision.
            When \e gradient is given it receives d clearance / dq (zero where unknown, e.g. in collision). */
        virtual double clearance(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                                 Eigen::VectorXd* gradient = nullptr) const = 0;

        /** \brief Distance from the robot at \e q to the nearest obstacle, its own links left out: the d_obs
            of the speed field (links that always pass close to each other would slow the robot
            everywhere). Exact below \e cap, some value >= cap above it (a robot may stop looking there);
            \e gradient as for clearance(). The default: clearance(), for robots without self-collision. */
        virtual double obstacleClearance(const CollisionWorld& world,
                                         const Eigen::Ref<const Eigen::VectorXd>& q,
                                         Eigen::VectorXd* gradient = nullptr,
                                         double cap = std::numeric_limits<double>::infinity()) const
        {
            (void)cap;
            return clearance(world, q, gradient);
        }
        /** \brief Whether clearance() also counts the robot's own links, so obstacleClearance() differs. */
        virtual bool checksSelfCollision() const { return false; }
        /** \brief Whether clearance(world, q) > 0, answered without distances where a robot can (it may stop
            at the first contact). */
        virtual bool isFree(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q) const
        {
            return clearance(world, q) > 0.0;
        }

        /** \brief How many configurations the batched queries below answer at the cost of one in \e world
            (the SIMD width of a sphere-model arm's core; 1: they loop over the single queries). */
        virtual std::size_t batchWidth(const CollisionWorld& world) const
        {
            (void)world;
            return 1;
        }
        /** \brief The index of a configuration that is not free among the \e count rows of \e states
            (dimension() values each, row i at states + i * dimension()), or \e count when isFree() holds
            for every one: with \e inOrder the first such row, else any (the search may stop at the first
            contact it finds). A sphere-model arm checks a SIMD vector of configurations at once, with a
            float margin: it may call a configuration that grazes an obstacle not free. */
        virtual std::size_t firstNotFree(const CollisionWorld& world, const double* states, std::size_t count,
                                         bool inOrder = true) const;
        /** \brief freeStepAt() of the \e count rows of \e states (as for firstNotFree()) along one unit
            \e direction, into \e steps. A sphere-model arm computes them in SIMD batches, conservatively:
            a step may be a little shorter than freeStepAt()'s, never longer. */
        virtual void freeStepsAt(const CollisionWorld& world, const double* states, std::size_t count,
                                 const Eigen::Ref<const Eigen::VectorXd>& direction, double* steps) const;
        /** \brief obstacleClearance() (without gradient, up to \e cap) of the \e count rows of \e states (as
            for firstNotFree()), into \e distances. A sphere-model arm computes them in SIMD batches,
            conservatively: a distance may be a little below obstacleClearance()'s, never above. */
        virtual void obstacleClearances(const CollisionWorld& world, const double* states, std::size_t count,
                                        double cap, double* distances) const;
        /** \brief A radius r such that every configuration within r of \e q (Euclidean, in C-space) is
            collision-free, given the clearance c at q. For a point robot r = c; an arm divides by a
            Lipschitz bound of its link motion. */
        virtual double freeRadius(double clearance) const = 0;

        /** \brief How far the robot can move from \e q along the unit C-space \e direction and stay free,
           given the clearance c at q: at least freeRadius(c); an arm bounds each joint's share of the motion.
         */
        virtual double freeStep(double clearance, const Eigen::Ref<const Eigen::VectorXd>& direction) const
        {
            (void)direction;
            return freeRadius(clearance);
        }

        /** \brief How far the robot at \e q can move along the unit C-space \e direction and stay free in
            \e world (<= 0 in collision): freeStep() of the clearance, unless the robot certifies a longer
           step (an arm bounds each self-collision pair by the joints between its two links alone). */
        virtual double freeStepAt(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                                  const Eigen::Ref<const Eigen::VectorXd>& direction) const
        {
            return freeStep(clearance(world, q), direction);
        }

        /** \brief A hash of everything that makes this robot what it is (its kind, shape and kinematics), so
            a model trained for one robot can tell another apart (see Scene::fingerprint()). */
        virtual std::uint64_t fingerprint() const = 0;
    };

    /** \brief A disc (2D) or ball (3D) of radius \e radius whose configuration is its centre. */
    class PointRobot final : public Robot
    {
      public:
        /** \brief Throws ArgumentError unless dimension is 2 or 3 and radius >= 0. */
        PointRobot(std::size_t dimension, double radius);

        std::size_t dimension() const override { return dimension_; }
        std::string description() const override;
        double clearance(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                         Eigen::VectorXd* gradient = nullptr) const override;
        double freeRadius(double clearance) const override { return clearance; }
        std::uint64_t fingerprint() const override;
        double radius() const { return radius_; }

      private:
        std::size_t dimension_;
        double radius_;
    };
}  // namespace ompl_hnt
