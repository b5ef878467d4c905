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
        {
            // The time first: a segment slower than the limit needs no check.
            const double time = integrate(a, b, false, limit);
            return time < kInf && scene_->isSegmentValid(a, b) ? time : kInf;
        }
        // A robot that answers one configuration at a time traces the segment once, certifying and
        // integrating together; one with a batched core integrates in batches, then certifies in batches.
        if (scene_->robot().batchWidth(scene_->world()) == 1)
            return tracedTime(a, b, checkFree, limit);
        const double time = batchedTime(a, b, limit);
        if (!checkFree || !(time < kInf))
            return time;
        return scene_->isSegmentValid(a, b) ? time : kInf;
    }

    double SpeedField::tracedTime(const Eigen::Ref<const Eigen::VectorXd>& a,
                                  const Eigen::Ref<const Eigen::VectorXd>& b, bool checkFree,
                                  double limit) const
    {
        const double length = (b - a).norm();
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

    double SpeedField::batchedTime(const Eigen::Ref<const Eigen::VectorXd>& a,
                                   const Eigen::Ref<const Eigen::VectorXd>& b, double limit) const
    {
        // Trapezoids of 1 / S* half a d_min apart where the obstacles are nearer than d_max, their obstacle
        // distances a batch at a time (the robot's batch width); a stretch that the obstacle distance proves
        // to stay above d_max (the robot's bound on how fast it changes in this direction) is crossed at
        // speed 1 in one go.
        const Robot& robot = scene_->robot();
        const CollisionWorld& world = scene_->world();
        const double length = (b - a).norm(), step = 0.5 * dMin_;
        const Eigen::VectorXd direction = (b - a) / length;
        const std::size_t d = scene_->dimension(), batch = robot.batchWidth(world);
        thread_local std::vector<double> rows, distances;
        rows.resize(batch * d);
        distances.resize(batch);
        const auto place = [&](std::size_t k, double s) {
            Eigen::Map<Eigen::VectorXd>(rows.data() + k * d, static_cast<Eigen::Index>(d)) =
                a + s * direction;
        };
        double s = 0.0, time = 0.0, o = 0.0;
        place(0, 0.0);
        robot.obstacleClearances(world, rows.data(), 1, dMax_, &o);
        while (s < length)
        {
            const double free = o > dMax_ ? robot.freeStep(o - dMax_, direction) : o - dMax_;
            if (free >= step)
            {
                const double ds = std::min(length - s, free);
                time += ds;
                s += ds;
                place(0, s);
                robot.obstacleClearances(world, rows.data(), 1, dMax_, &o);
            }
            else
            {
                std::size_t n = 0;
                for (; n < batch && s + static_cast<double>(n) * step < length; ++n)
                    place(n, std::min(length, s + static_cast<double>(n + 1) * step));
                robot.obstacleClearances(world, rows.data(), n, dMax_, distances.data());
                for (std::size_t k = 0; k < n; ++k)
                {
                    const double next = std::min(length, s + step);
                    time += 0.5 * (next - s) *
                            (1.0 / speedFromClearance(o) + 1.0 / speedFromClearance(distances[k]));
                    s = next;
                    o = distances[k];
                    if (o > dMax_ && robot.freeStep(o - dMax_, direction) >= step)
                        break;  // a free stretch starts: the rest of the batch is not needed
                }
            }
            if (time + (length - s) > limit)  // S* <= 1: the rest takes at least its length
                return kInf;
        }
        return time;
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
