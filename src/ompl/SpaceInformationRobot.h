#pragma once

#include <ompl/base/SpaceInformation.h>

#include <mutex>
#include <vector>

#include "ompl_hnt/geometry/Bounds.h"
#include "ompl_hnt/robot/Robot.h"

namespace ompl_hnt
{
    /** \brief The robot of a user's own OMPL problem: free is what the SpaceInformation's validity checker
        says, and the clearance is the checker's own where it computes one (its specs say so, as MoveIt's
        does), taken as a C-space distance; else an estimate by sampling: the nearest invalid state found
        along 4 d fixed directions, marched at the space's validity-checking resolution up to 2 d_max (the
        speed field's cap), less one step. The estimate can miss an obstacle between the directions, so a
        roadmap sphere may hold an invalid state; every path HNTFields returns is checked by the user's
        motion validator regardless. The checker never sees a state outside the space's bounds (there the
        robot is in collision), and its calls are serialised: it need not be thread-safe. */
    class SpaceInformationRobot final : public Robot
    {
      public:
        /** \brief \e si must be set up, its space of real coordinates (realVectorBounds()). */
        explicit SpaceInformationRobot(ompl::base::SpaceInformationPtr si);
        ~SpaceInformationRobot() override;
        SpaceInformationRobot(const SpaceInformationRobot&) = delete;
        SpaceInformationRobot& operator=(const SpaceInformationRobot&) = delete;

        std::size_t dimension() const override { return static_cast<std::size_t>(bounds_.dimension()); }
        std::string description() const override;
        double clearance(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q,
                         Eigen::VectorXd* gradient = nullptr) const override;
        bool isFree(const CollisionWorld& world, const Eigen::Ref<const Eigen::VectorXd>& q) const override;
        double freeRadius(double clearance) const override { return clearance; }
        /** \brief The space's bounds and the checker's verdict on 1,024 fixed states spread over them: what
            the plugin can see of the problem. */
        std::uint64_t fingerprint() const override { return fingerprint_; }

        /** \brief Whether the clearance is the checker's own (else the sampling estimate). */
        bool checkerComputesClearance() const { return checkerClearance_; }

      private:
        /** \brief Whether q is in the bounds and valid; leaves q in the scratch state. Call locked. */
        bool validLocked(const Eigen::Ref<const Eigen::VectorXd>& q) const;
        /** \brief The sampling estimate of the clearance at a valid q. Call locked. */
        double estimateLocked(const Eigen::Ref<const Eigen::VectorXd>& q) const;
        std::uint64_t probeFingerprint() const;

        ompl::base::SpaceInformationPtr si_;
        Bounds bounds_;
        bool checkerClearance_;
        double step_;   ///< the space's validity-checking resolution, in C-space units
        double reach_;  ///< how far the estimate looks
        std::vector<Eigen::VectorXd> directions_;
        std::uint64_t fingerprint_ = 0;
        mutable std::mutex mutex_;
        ompl::base::State* scratch_;
        mutable Eigen::VectorXd probe_;
    };
}  // namespace ompl_hnt
