#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "ompl_hnt/geometry/Bounds.h"
#include "ompl_hnt/geometry/CollisionWorld.h"
#include "ompl_hnt/geometry/OccupancyGrid.h"
#include "ompl_hnt/robot/Robot.h"
#include "ompl_hnt/scene/MotionCheck.h"

namespace ompl_hnt
{
    /** \brief A planning problem's world: configuration-space bounds, obstacles (FCL) and a robot.
        Immutable and thread-safe. Load one with loadScene(). */
    class Scene
    {
      public:
        /** \brief \e grid is the source occupancy grid of a map scene, or null. Throws ArgumentError when
            the robot's dimension differs from the bounds'. */
        Scene(std::string name, Bounds bounds, std::shared_ptr<const CollisionWorld> world,
              std::shared_ptr<const Robot> robot, std::shared_ptr<const OccupancyGrid> grid = nullptr);

        /** \brief What the scene was loaded from (path or generator string). */
        const std::string& name() const { return name_; }
        std::size_t dimension() const { return bounds_.dimension(); }
        const Bounds& bounds() const { return bounds_; }
        const CollisionWorld& world() const { return *world_; }
        const Robot& robot() const { return *robot_; }
        /** \brief The occupancy grid of a Moving AI map scene; null for other scenes. */
        const OccupancyGrid* occupancyGrid() const { return grid_.get(); }
        std::size_t obstacleCount() const { return world_->obstacles().size(); }

        /** \brief A hash of the bounds, every obstacle (shape, pose, mesh triangles) and the robot
            (Robot::fingerprint()), not the name: a model file records it to recognise its scene. */
        std::uint64_t fingerprint() const { return fingerprint_; }

        /** \brief Clearance of the robot at q (see Robot::clearance); q must have the scene's dimension. */
        double clearance(const Eigen::Ref<const Eigen::VectorXd>& q,
                         Eigen::VectorXd* gradient = nullptr) const
        {
            return robot_->clearance(*world_, q, gradient);
        }

        /** \brief The robot's distance to the obstacles at q, its own links left out (see
            Robot::obstacleClearance): what the speed field reads. */
        double obstacleClearance(const Eigen::Ref<const Eigen::VectorXd>& q,
                                 Eigen::VectorXd* gradient = nullptr,
                                 double cap = std::numeric_limits<double>::infinity()) const
        {
            return robot_->obstacleClearance(*world_, q, gradient, cap);
        }

        /** \brief Radius of the ball about q, inside the bounds, every straight motion from q within which is
            free (the robot's free radius at its clearance; <= 0 in collision or outside the bounds): short
           motions need no check. */
        double freeBall(const Eigen::Ref<const Eigen::VectorXd>& q) const;

        /** \brief Inside the bounds, finite, and clearance > 0. */
        bool isValid(const Eigen::Ref<const Eigen::VectorXd>& q) const;

        /** \brief Throws ArgumentError naming \e what (e.g. "start") when q has the wrong dimension, is not
            finite, is outside the bounds or is in collision. */
        void checkFreeState(const Eigen::Ref<const Eigen::VectorXd>& q, const std::string& what) const;

        /** \brief How this scene checks straight motions (exact unless withMotionCheck() said otherwise):
            segmentValidFraction(), the roadmap's edges and makeSpaceInformation()'s motion validator follow
            it. */
        const MotionCheck& motionCheck() const { return motionCheck_; }

        /** \brief This scene (the same obstacles and robot, shared) checking motions by \e check. */
        std::shared_ptr<const Scene> withMotionCheck(const MotionCheck& check) const;

        /** \brief How much of the straight segment a -> b is collision-free, as a fraction of its length (1
          when all of it). Exact check: by sphere tracing, the robot's free step along the segment at a point
          (Robot::freeStepAt) is free, so the check jumps ahead by it; points whose step is below \e tolerance
          count as collisions. Discrete check: the fraction before the first invalid state of the
          resolution's (MotionCheck); \e tolerance is not used. */
        double segmentValidFraction(const Eigen::Ref<const Eigen::VectorXd>& a,
                                    const Eigen::Ref<const Eigen::VectorXd>& b, double tolerance) const;

        /** \brief Whether the segment a -> b's midpoint or quarter points are invalid: most blocked segments
            are blocked well inside, which one boolean check proves where sphere tracing would creep up to
            the obstacle in ever smaller steps. False says nothing. */
        bool blockedInside(const Eigen::Ref<const Eigen::VectorXd>& a,
                           const Eigen::Ref<const Eigen::VectorXd>& b) const;

        /** \brief Whether all of the segment a -> b is free, as segmentValidFraction() == 1 says, but in
            batches: the discrete check's states a batch at a time, each batch spread over the whole motion;
            the exact check, for a robot with a batched core (Robot::batchWidth), proving intervals free by
            the free steps of a batch of points sampled where it has not yet (a step below \e tolerance
            counts as a collision). */
        bool isSegmentValid(const Eigen::Ref<const Eigen::VectorXd>& a,
                            const Eigen::Ref<const Eigen::VectorXd>& b, double tolerance) const;

        /** \brief isSegmentValid() with the default tolerance, 1e-7 of the longest side. */
        bool isSegmentValid(const Eigen::Ref<const Eigen::VectorXd>& a,
                            const Eigen::Ref<const Eigen::VectorXd>& b) const;

        /** \brief The tolerance isSegmentValid() uses. */
        double segmentTolerance() const { return 1e-7 * bounds_.maxExtent(); }

      private:
        /** \brief The discrete check's segments of a -> b (0 for a non-finite or absurdly long motion). */
        std::size_t discreteSegments(const Eigen::Ref<const Eigen::VectorXd>& a,
                                     const Eigen::Ref<const Eigen::VectorXd>& b) const;
        /** \brief Robot::firstNotFree() of \e count rows, with the bounds: a row outside them is invalid. */
        std::size_t firstInvalid(const double* rows, std::size_t count, bool inOrder) const;
        bool discreteSegmentValid(const Eigen::Ref<const Eigen::VectorXd>& a,
                                  const Eigen::Ref<const Eigen::VectorXd>& b) const;
        bool exactSegmentValid(const Eigen::Ref<const Eigen::VectorXd>& a,
                               const Eigen::Ref<const Eigen::VectorXd>& b, double tolerance) const;
        double exactValidFraction(const Eigen::Ref<const Eigen::VectorXd>& a,
                                  const Eigen::Ref<const Eigen::VectorXd>& b, double tolerance) const;
        double discreteValidFraction(const Eigen::Ref<const Eigen::VectorXd>& a,
                                     const Eigen::Ref<const Eigen::VectorXd>& b) const;

        std::string name_;
        Bounds bounds_;
        std::shared_ptr<const CollisionWorld> world_;
        std::shared_ptr<const Robot> robot_;
        std::shared_ptr<const OccupancyGrid> grid_;
        std::uint64_t fingerprint_ = 0;
        MotionCheck motionCheck_;
    };
}  // namespace ompl_hnt
