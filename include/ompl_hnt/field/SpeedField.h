#pragma once

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <vector>

#include "ompl_hnt/geometry/RegularGrid.h"
#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief The target speed S*(q) = clip(d(q) / d_max, d_min / d_max, 1) of the H-NTFields method, where
        d is the robot's distance to the obstacles (Scene::obstacleClearance(): an arm's own links left out,
        as the method defines it; links that always pass close to each other would hold it at d_min), and
        its gradient (1/d_max) grad d between the clips (0 outside). Free means clearance() > 0, self-
        collision included.

        Defaults, relative to the scene's longest side L (the isotropic normalisation scale):
        d_max = 0.05 L and d_min = d_max / 10, the middle of the range prior work uses in normalised units
        (d_max 0.03 to 0.1). A free state thus moves at full speed once 5% of the scene away from every
        obstacle, and never slower than a tenth of it. */
    class SpeedField
    {
      public:
        static constexpr double kDefaultMaxRelative = 0.05;
        static constexpr double kDefaultMinRatio = 0.1;

        /** \brief Defaults as documented above. */
        explicit SpeedField(std::shared_ptr<const Scene> scene);

        /** \brief Throws ArgumentError unless 0 < dMin < dMax (both in world units, finite). */
        SpeedField(std::shared_ptr<const Scene> scene, double dMin, double dMax);

        const Scene& scene() const { return *scene_; }
        const std::shared_ptr<const Scene>& scenePtr() const { return scene_; }
        double dMin() const { return dMin_; }
        double dMax() const { return dMax_; }

        /** \brief S* as a function of clearance. */
        double speedFromClearance(double clearance) const;

        /** \brief S*(q) and, when \e gradient is given, its gradient. */
        double speed(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::VectorXd* gradient = nullptr) const;

        /** \brief Batched S* over the columns of \e points (d x N); \e gradients (d x N) when not null.
            Parallel over the batch with OpenMP. */
        void evaluate(const Eigen::Ref<const Eigen::MatrixXd>& points, Eigen::VectorXd& speeds,
                      Eigen::MatrixXd* gradients = nullptr) const;

        /** \brief Travel time of the straight segment a -> b under S*, the integral of ds / S*: trapezoids
            no longer than d_min / 2 where S* < 1, and one jump across every stretch where the clearance
            exceeds d_max by a margin (S* = 1 there: clearance changes by at most c - d_max within
            Robot::freeStep(c - d_max) along the segment). */
        double segmentTime(const Eigen::Ref<const Eigen::VectorXd>& a,
                           const Eigen::Ref<const Eigen::VectorXd>& b) const;

        /** \brief segmentTime() for a segment not known to be free: +inf when it is blocked, or when its time
            exceeds \e limit (the walk stops there: a caller keeping the fastest of several segments passes
            the best time so far). Checks the segment as the scene's MotionCheck says: exact, checking and
            integrating in one walk that never steps further than the clearance; discrete, the
            resolution's states first. */
        double freeSegmentTime(const Eigen::Ref<const Eigen::VectorXd>& a,
                               const Eigen::Ref<const Eigen::VectorXd>& b,
                               double limit = std::numeric_limits<double>::infinity()) const;

        /** \brief S* at every node of \e grid, 0 at nodes in collision (parallel). */
        std::vector<double> sample(const RegularGrid& grid) const;

      private:
        double integrate(const Eigen::Ref<const Eigen::VectorXd>& a,
                         const Eigen::Ref<const Eigen::VectorXd>& b, bool checkFree, double limit) const;
        /** \brief integrate() by one sphere-tracing pass (length > 0): a configuration at a time. */
        double tracedTime(const Eigen::Ref<const Eigen::VectorXd>& a,
                          const Eigen::Ref<const Eigen::VectorXd>& b, bool checkFree, double limit) const;
        /** \brief The travel time of a -> b (length > 0) under S*, whether free or not, the obstacle
           distances in the robot's batches; +inf once it must exceed \e limit. */
        double batchedTime(const Eigen::Ref<const Eigen::VectorXd>& a,
                           const Eigen::Ref<const Eigen::VectorXd>& b, double limit) const;

        std::shared_ptr<const Scene> scene_;
        double dMin_, dMax_;
    };
}  // namespace ompl_hnt
