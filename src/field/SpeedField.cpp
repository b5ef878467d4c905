#include "ompl_hnt/field/SpeedField.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
    }

    SpeedField::SpeedField(std::shared_ptr<const Scene> scene)
        : SpeedField(scene, kDefaultMinRatio * kDefaultMaxRelative * scene->bounds().maxExtent(),
                     kDefaultMaxRelative * scene->bounds().maxExtent())
    {
    }

    SpeedField::SpeedField(std::shared_ptr<const Scene> scene, double dMin, double dMax)
        : scene_(std::move(scene)), dMin_(dMin), dMax_(dMax)
    {
        if (!scene_)
            throw ArgumentError("speed field: no scene");
        if (!std::isfinite(dMin) || !std::isfinite(dMax) || !(dMin > 0.0) || !(dMin < dMax))
            throw ArgumentError("speed field: need 0 < d_min < d_max, got d_min = " + std::to_string(dMin) +
                                ", d_max = " + std::to_string(dMax));
    }

    double SpeedField::speedFromClearance(double clearance) const
    {
        return std::clamp(clearance, dMin_, dMax_) / dMax_;
    }

    double SpeedField::speed(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::VectorXd* gradient) const
    {
        const double d = scene_->obstacleClearance(q, gradient, dMax_);
        if (gradient)
        {
            if (d > dMin_ && d < dMax_)
                *gradient /= dMax_;
            else
                gradient->setZero();
        }
        return speedFromClearance(d);
    }

    void SpeedField::evaluate(const Eigen::Ref<const Eigen::MatrixXd>& points, Eigen::VectorXd& speeds,
                              Eigen::MatrixXd* gradients) const
    {
        if (static_cast<std::size_t>(points.rows()) != scene_->dimension())
            throw ArgumentError("speed field: points have " + std::to_string(points.rows()) +
                                " rows, the scene has dimension " + std::to_string(scene_->dimension()));
        const Eigen::Index n = points.cols();
        speeds.resize(n);
        if (gradients)
            gradients->resize(points.rows(), n);
#pragma omp parallel for schedule(dynamic, 256)
        for (Eigen::Index i = 0; i < n; ++i)
        {
            Eigen::VectorXd g;
            speeds[i] = speed(points.col(i), gradients ? &g : nullptr);
            if (gradients)
                gradients->col(i) = g;
        }
    }

    double SpeedField::integrate(const Eigen::Ref<const Eigen::VectorXd>& a,
                                 const Eigen::Ref<const Eigen::VectorXd>& b, bool checkFree,
                                 double limit) const
    {
        const double length = (b - a).norm();
        if (length == 0.0)
            return checkFree && !scene_->isValid(a) ? kInf : 0.0;
        if (checkFree && scene_->blockedInside(a, b))
            return kInf;
        if (checkFree && scene_->motionCheck().isDiscrete())
            return scene_->segmentValidFraction(a, b, 0.0) >= 1.0 ? integrate(a, b, false, limit) : kInf;
        const double step = 0.5 * dMin_, tolerance = scene_->segmentTolerance();
        const Robot& robot = scene_->robot();
        const Eigen::VectorXd direction = (b - a) / length;
        // c: the clearance that says the robot is free; o: the obstacle distance the speed reads (the same
        // unless the robot checks its own links).
        const bool own = robot.checksSelfCollision();
        auto clearances = [&](const Eigen::VectorXd& q, double& o)
        {
            o = scene_->obstacleClearance(q);
            return own && checkFree ? scene_->clearance(q) : o;
        };
        double s = 0.0, time = 0.0, o = 0.0;
        double c = clearances(a, o);
        while (s < length)
        {
            if (checkFree && robot.freeStep(c, direction) < tolerance)
                return kInf;
            // The obstacle distance stays above d_max for freeStep(o - d_max) ahead along the segment (the
            // robot's bound on how fast it changes in this direction): cross that stretch at speed 1 in one
            // go.
            const double free = o > dMax_ ? robot.freeStep(o - dMax_, direction) : o - dMax_;
            double ds = std::min(length - s, std::max(step, free));
            if (checkFree)
                ds = std::min(ds, robot.freeStep(c, direction));
            double oNext = 0.0;
            const double cNext = clearances(a + ((s + ds) / length) * (b - a), oNext);
            time +=
                free >= ds ? ds : 0.5 * ds * (1.0 / speedFromClearance(o) + 1.0 / speedFromClearance(oNext));
            s += ds;
            c = cNext;
            o = oNext;
            if (time + (length - s) > limit)  // S* <= 1: the rest takes at least its length
                return kInf;
        }
        return checkFree && !(c > 0) ? kInf : time;
    }

    double SpeedField::segmentTime(const Eigen::Ref<const Eigen::VectorXd>& a,
                                   const Eigen::Ref<const Eigen::VectorXd>& b) const
    {
        return integrate(a, b, false, kInf);
    }

    double SpeedField::freeSegmentTime(const Eigen::Ref<const Eigen::VectorXd>& a,
                                       const Eigen::Ref<const Eigen::VectorXd>& b, double limit) const
    {
        if (!scene_->bounds().contains(a) || !scene_->bounds().contains(b))
            return kInf;
        return integrate(a, b, true, limit);
    }

    std::vector<double> SpeedField::sample(const RegularGrid& grid) const
    {
        std::vector<double> speeds(grid.size());
        const bool own = scene_->robot().checksSelfCollision();
        const auto n = static_cast<std::ptrdiff_t>(grid.size());
#pragma omp parallel for schedule(dynamic, 1024)
        for (std::ptrdiff_t i = 0; i < n; ++i)
        {
            const Eigen::VectorXd q = grid.position(static_cast<std::size_t>(i));
            const double d = scene_->clearance(q);
            speeds[static_cast<std::size_t>(i)] =
                d > 0.0 ? speedFromClearance(own ? scene_->obstacleClearance(q) : d) : 0.0;
        }
        return speeds;
    }
}  // namespace ompl_hnt
