#include "ompl/SpaceInformationRobot.h"

#include <algorithm>
#include <cmath>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/ompl/SceneSpace.h"
#include "ompl_hnt/util/Fingerprint.h"
#include "ompl_hnt/util/Random.h"

namespace ompl_hnt
{
    namespace ob = ompl::base;

    namespace
    {
        constexpr std::size_t kProbes = 1024;

        /** The 2 d axis directions, then 2 d unit directions drawn with a fixed seed. */
        std::vector<Eigen::VectorXd> estimateDirections(Eigen::Index d)
        {
            std::vector<Eigen::VectorXd> directions;
            for (Eigen::Index i = 0; i < d; ++i)
                for (const double sign : {1.0, -1.0})
                    directions.push_back(sign * Eigen::VectorXd::Unit(d, i));
            SplitMix64 random(1);
            for (Eigen::Index k = 0; k < 2 * d; ++k)
            {
                Eigen::VectorXd u(d);
                for (Eigen::Index i = 0; i < d; ++i)
                    u[i] = random.normal();
                directions.push_back(u.normalized());
            }
            return directions;
        }
    }  // namespace

    SpaceInformationRobot::SpaceInformationRobot(ob::SpaceInformationPtr si)
        : si_(std::move(si)),
          bounds_(realVectorBounds(*si_->getStateSpace(), "trainTimeField")),
          checkerClearance_(si_->getStateValidityChecker() &&
                            si_->getStateValidityChecker()->getSpecs().clearanceComputationType !=
                                ob::StateValidityCheckerSpecs::NONE),
          step_(si_->getStateValidityCheckingResolution() * si_->getMaximumExtent()),
          reach_(2 * SpeedField::kDefaultMaxRelative * bounds_.maxExtent()),
          directions_(estimateDirections(static_cast<Eigen::Index>(bounds_.dimension()))),
          scratch_(si_->allocState()),
          probe_(bounds_.dimension())
    {
        if (!si_->getStateValidityChecker())
            throw ArgumentError("trainTimeField: the SpaceInformation has no state validity checker");
        if (!(step_ > 0 && step_ <= reach_))
            throw ArgumentError("trainTimeField: the space's validity-checking resolution (" +
                                std::to_string(si_->getStateValidityCheckingResolution()) +
                                ") must be positive and below 2 d_max");
        fingerprint_ = probeFingerprint();
    }

    SpaceInformationRobot::~SpaceInformationRobot()
    {
        si_->freeState(scratch_);
    }

    std::string SpaceInformationRobot::description() const
    {
        return std::string("the user's OMPL validity checker, clearance ") +
               (checkerClearance_ ? "its own" : "estimated by sampling");
    }

    bool SpaceInformationRobot::validLocked(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        if (!q.allFinite() || !bounds_.contains(q))
            return false;
        vectorToState(*si_->getStateSpace(), q, scratch_);
        return si_->isValid(scratch_);
    }

    double SpaceInformationRobot::estimateLocked(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        double nearest = reach_;
        for (const Eigen::VectorXd& u : directions_)
            for (double s = step_; s < nearest; s += step_)
            {
                probe_ = q + s * u;
                if (!bounds_.contains(probe_))
                    break;  // the bounds are no obstacle (Scene::freeBall stops at them)
                if (!validLocked(probe_))
                {
                    nearest = s - step_;
                    break;
                }
            }
        return nearest;
    }

    double SpaceInformationRobot::clearance(const CollisionWorld&, const Eigen::Ref<const Eigen::VectorXd>& q,
                                            Eigen::VectorXd* gradient) const
    {
        if (gradient)
            gradient->setZero(q.size());  // unknown: the speed field's gradient is then 0 here
        const std::lock_guard<std::mutex> lock(mutex_);
        if (!validLocked(q))
            return 0.0;
        // A valid state is free: a clearance of 0 (touching, or nothing found a step away) is a tiny one.
        const double tiny = 1e-9 * bounds_.maxExtent();
        const double c =
            checkerClearance_ ? si_->getStateValidityChecker()->clearance(scratch_) : estimateLocked(q);
        return std::isfinite(c) ? std::max(c, tiny) : tiny;
    }

    bool SpaceInformationRobot::isFree(const CollisionWorld&,
                                       const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        const std::lock_guard<std::mutex> lock(mutex_);
        return validLocked(q);
    }

    std::uint64_t SpaceInformationRobot::probeFingerprint() const
    {
        Fingerprint f;
        f.add(std::string("SpaceInformationRobot"));
        for (Eigen::Index i = 0; i < bounds_.lo().size(); ++i)
            f.add(bounds_.lo()[i]).add(bounds_.hi()[i]);
        SplitMix64 random(kProbes);
        Eigen::VectorXd q(bounds_.dimension());
        const std::lock_guard<std::mutex> lock(mutex_);
        for (std::size_t p = 0; p < kProbes; ++p)
        {
            for (Eigen::Index i = 0; i < q.size(); ++i)
                q[i] = random.uniform(bounds_.lo()[i], bounds_.hi()[i]);
            f.add(static_cast<std::uint8_t>(validLocked(q)));
        }
        return f.value();
    }
}  // namespace ompl_hnt
