// Scene's checks of straight motions: discrete (OMPL's states at the resolution) and exact (sphere tracing),
// each batched through Robot::firstNotFree / Robot::freeStepsAt, which a sphere-model arm answers in SIMD.
#include <algorithm>
#include <cmath>

#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    namespace
    {
        /** States checked per batch in order: a few SIMD vectors, so that a motion blocked early costs
            little more than its first states. */
        constexpr std::size_t kInOrderBatch = 32;

        /** This thread's room for the states of one motion, row after row: no allocation per motion. */
        std::vector<double>& rowsInThread()
        {
            thread_local std::vector<double> rows;
            return rows;
        }

        /** An interval of the segment's arc length not yet proven free. */
        struct Gap
        {
            double lo, hi;
        };
    }  // namespace

    std::size_t Scene::discreteSegments(const Eigen::Ref<const Eigen::VectorXd>& a,
                                        const Eigen::Ref<const Eigen::VectorXd>& b) const
    {
        // OMPL's DiscreteMotionValidator: ceil(distance / longest valid segment) segments, the longest
        // valid segment a fraction of the space's maximum extent (the bounds' diagonal), or one over the
        // check's states per unit of distance.
        const double longest = motionCheck_.longestSegment(bounds_.extents().norm());
        const double segments = std::ceil((b - a).norm() / longest);
        if (!(segments < 1e9))  // a non-finite or absurdly long motion
            return 0;
        return std::max<std::size_t>(static_cast<std::size_t>(segments), 1);
    }

    std::size_t Scene::firstInvalid(const double* rows, std::size_t count, bool inOrder) const
    {
        const std::size_t d = dimension();
        std::size_t inside = 0;  // rows [0, inside) are finite and inside the bounds
        while (inside < count)
        {
            const Eigen::Map<const Eigen::VectorXd> q(rows + inside * d, static_cast<Eigen::Index>(d));
            if (!q.allFinite() || !bounds_.contains(q))
                break;
            ++inside;
        }
        return inside == 0 ? 0 : robot_->firstNotFree(*world_, rows, inside, inOrder);
    }

    double Scene::segmentValidFraction(const Eigen::Ref<const Eigen::VectorXd>& a,
                                       const Eigen::Ref<const Eigen::VectorXd>& b, double tolerance) const
    {
        return motionCheck_.isDiscrete() ? discreteValidFraction(a, b) : exactValidFraction(a, b, tolerance);
    }

    double Scene::discreteValidFraction(const Eigen::Ref<const Eigen::VectorXd>& a,
                                        const Eigen::Ref<const Eigen::VectorXd>& b) const
    {
        const std::size_t n = discreteSegments(a, b), d = dimension();
        if (n == 0)
            return 0.0;
        std::vector<double>& rows = rowsInThread();
        for (std::size_t first = 0; first <= n; first += kInOrderBatch)
        {
            const std::size_t count = std::min(kInOrderBatch, n + 1 - first);
            rows.resize(count * d);
            for (std::size_t k = 0; k < count; ++k)
                Eigen::Map<Eigen::VectorXd>(rows.data() + k * d, static_cast<Eigen::Index>(d)) =
                    a + (static_cast<double>(first + k) / static_cast<double>(n)) * (b - a);
            const std::size_t blocked = firstInvalid(rows.data(), count, true);
            if (blocked < count)
            {
                const std::size_t i = first + blocked;
                return i > 0 ? static_cast<double>(i - 1) / static_cast<double>(n) : 0.0;
            }
        }
        return 1.0;
    }

    bool Scene::discreteSegmentValid(const Eigen::Ref<const Eigen::VectorXd>& a,
                                     const Eigen::Ref<const Eigen::VectorXd>& b) const
    {
        // VAMP's rake: each batch spreads over the whole motion (states g, g + G, g + 2G, ...), so a blocked
        // motion is found in its first batch.
        const std::size_t n = discreteSegments(a, b), d = dimension();
        if (n == 0)
            return false;
        const std::size_t states = n + 1, batch = kInOrderBatch;
        const std::size_t groups = (states + batch - 1) / batch;
        std::vector<double>& rows = rowsInThread();
        for (std::size_t g = 0; g < groups; ++g)
        {
            rows.clear();
            for (std::size_t i = g; i < states; i += groups)
                for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(d); ++k)
                    rows.push_back(a[k] + (static_cast<double>(i) / static_cast<double>(n)) * (b[k] - a[k]));
            const std::size_t count = rows.size() / d;
            if (firstInvalid(rows.data(), count, false) < count)
                return false;
        }
        return true;
    }

    double Scene::exactValidFraction(const Eigen::Ref<const Eigen::VectorXd>& a,
                                     const Eigen::Ref<const Eigen::VectorXd>& b, double tolerance) const
    {
        const double length = (b - a).norm();
        // The bounds are a box, so the segment leaves them at most once: free space ends there.
        const double end = length * bounds_.exitFraction(a, b);
        const Eigen::VectorXd direction =
            length > 0 ? Eigen::VectorXd((b - a) / length) : Eigen::VectorXd::Zero(a.size());
        double s = 0.0;  // arc length reached so far; everything before it is free
        while (true)
        {
            const Eigen::VectorXd q =
                length > 0 ? Eigen::VectorXd(a + (s / length) * (b - a)) : Eigen::VectorXd(a);
            if (!q.allFinite() || !bounds_.contains(q))
                return length > 0 ? s / length : 0.0;
            const double radius =
                length > 0 ? robot_->freeStepAt(*world_, q, direction) : robot_->freeRadius(clearance(q));
            if (radius < tolerance)
                return length > 0 ? s / length : 0.0;
            if (s + radius >= end)
                return end >= length ? 1.0 : end / length;
            s += radius;
        }
    }

    bool Scene::exactSegmentValid(const Eigen::Ref<const Eigen::VectorXd>& a,
                                  const Eigen::Ref<const Eigen::VectorXd>& b, double tolerance) const
    {
        const double length = (b - a).norm();
        if (!(length > 0))
            return length == 0 && isValid(a) && robot_->freeRadius(clearance(a)) >= tolerance;
        if (!a.allFinite() || !b.allFinite() || !bounds_.contains(a) || !bounds_.contains(b))
            return false;  // the bounds are a box: a segment with both ends inside stays inside
        const Eigen::VectorXd direction = (b - a) / length;
        // Each sampled point's free step proves the interval about it free (the step bounds motion either
        // way along the direction); points go to the middles of what is not yet proven, a batch at a time.
        thread_local std::vector<Gap> gaps, next;
        thread_local std::vector<double> at, steps;
        gaps.assign(1, {0.0, length});
        std::vector<double>& rows = rowsInThread();
        const std::size_t d = dimension();
        const std::size_t batch = robot_->batchWidth(*world_);
        while (!gaps.empty())
        {
            const std::size_t perGap = std::max<std::size_t>(1, batch / gaps.size());
            at.clear();
            for (const Gap& g : gaps)
                for (std::size_t k = 0; k < perGap; ++k)
                    at.push_back(g.lo + (g.hi - g.lo) * (static_cast<double>(k) + 0.5) /
                                            static_cast<double>(perGap));
            rows.resize(at.size() * d);
            for (std::size_t i = 0; i < at.size(); ++i)
                Eigen::Map<Eigen::VectorXd>(rows.data() + i * d, static_cast<Eigen::Index>(d)) =
                    a + at[i] * direction;
            steps.resize(at.size());
            robot_->freeStepsAt(*world_, rows.data(), at.size(), direction, steps.data());
            next.clear();
            std::size_t i = 0;
            for (const Gap& g : gaps)
            {
                double from = g.lo;  // [g.lo, from) is proven free
                for (std::size_t k = 0; k < perGap; ++k, ++i)
                {
                    if (!(steps[i] >= tolerance))
                        return false;
                    if (at[i] - steps[i] > from)
                        next.push_back({from, at[i] - steps[i]});
                    from = std::max(from, at[i] + steps[i]);
                }
                if (from < g.hi)
                    next.push_back({from, g.hi});
            }
            std::swap(gaps, next);
        }
        return true;
    }

    bool Scene::blockedInside(const Eigen::Ref<const Eigen::VectorXd>& a,
                              const Eigen::Ref<const Eigen::VectorXd>& b) const
    {
        for (const double f : {0.5, 0.25, 0.75})
            if (!isValid(a + f * (b - a)))
                return true;
        return false;
    }

    bool Scene::isSegmentValid(const Eigen::Ref<const Eigen::VectorXd>& a,
                               const Eigen::Ref<const Eigen::VectorXd>& b, double tolerance) const
    {
        if (motionCheck_.isDiscrete())
            return discreteSegmentValid(a, b);
        // One configuration at a time, tracing from a steps as far as each clearance allows: fewer
        // configurations than covering the segment a batch at a time.
        if (robot_->batchWidth(*world_) == 1)
            return exactValidFraction(a, b, tolerance) >= 1.0;
        return exactSegmentValid(a, b, tolerance);
    }

    bool Scene::isSegmentValid(const Eigen::Ref<const Eigen::VectorXd>& a,
                               const Eigen::Ref<const Eigen::VectorXd>& b) const
    {
        return isSegmentValid(a, b, segmentTolerance());
    }
}  // namespace ompl_hnt
