// The one translation unit of the robot layer built for the build machine's CPU (see SphereRake.h): one
// configuration per lane of std::experimental::simd's native float vector. No Eigen here.
#include "SphereRake.h"

#include <algorithm>
#include <cmath>
#include <experimental/simd>
#include <limits>

namespace ompl_hnt::rake
{
    namespace
    {
        namespace stdx = std::experimental;
        using V = stdx::native_simd<float>;
        using M = V::mask_type;

        struct Pose
        {
            V r[9];  // row-major rotation
            V t[3];
        };

        /** This thread's room for a batch: the bodies' poses and the spheres' world centres. */
        struct Batch
        {
            std::vector<Pose> poses;
            std::vector<V> x, y, z;
        };

        Batch& batchInThread(const Model& m)
        {
            thread_local Batch batch;
            batch.poses.resize(m.bodies.size());
            batch.x.resize(m.spheres.size());
            batch.y.resize(m.spheres.size());
            batch.z.resize(m.spheres.size());
            return batch;
        }

        /** Joint \e joint of the \e count configurations, one per lane; lanes past \e count repeat the last.
         */
        V lanes(const double* q, std::size_t stride, std::size_t count, std::size_t joint)
        {
            return V(
                [&](auto k)
                {
                    const std::size_t row = std::min<std::size_t>(k, count - 1);
                    return static_cast<float>(q[row * stride + joint]);
                });
        }

        /** The origin's rotation times the joint's, the origin's translation plus the prismatic travel. */
        void jointPose(const Body& b, const V& value, Pose& p)
        {
            const float* o = b.rotation;
            const float* a = b.axis;
            for (int i = 0; i < 3; ++i)
                p.t[i] = b.translation[i];
            if (b.kind == Joint::Revolute)
            {
                const V c = stdx::cos(value), s = stdx::sin(value), k = 1.0f - c;
                const V j[9] = {
                    c + k * (a[0] * a[0]),        k * (a[0] * a[1]) - s * a[2], k * (a[0] * a[2]) + s * a[1],
                    k * (a[0] * a[1]) + s * a[2], c + k * (a[1] * a[1]),        k * (a[1] * a[2]) - s * a[0],
                    k * (a[0] * a[2]) - s * a[1], k * (a[1] * a[2]) + s * a[0], c + k * (a[2] * a[2])};
                for (int row = 0; row < 3; ++row)
                    for (int col = 0; col < 3; ++col)
                        p.r[3 * row + col] =
                            o[3 * row] * j[col] + o[3 * row + 1] * j[3 + col] + o[3 * row + 2] * j[6 + col];
                return;
            }
            for (int i = 0; i < 9; ++i)
                p.r[i] = o[i];
            if (b.kind == Joint::Prismatic)
                for (int i = 0; i < 3; ++i)
                    p.t[i] += value * (o[3 * i] * a[0] + o[3 * i + 1] * a[1] + o[3 * i + 2] * a[2]);
        }

        /** Every body's pose and every sphere's world centre. */
        void forward(const Model& m, const double* q, std::size_t stride, std::size_t count, Batch& batch)
        {
            for (std::size_t i = 0; i < m.bodies.size(); ++i)
            {
                const Body& b = m.bodies[i];
                const V value =
                    b.active >= 0 ? lanes(q, stride, count, static_cast<std::size_t>(b.active)) : V(b.value);
                Pose local;
                jointPose(b, value, local);
                Pose& pose = batch.poses[i];
                if (b.parent < 0)
                    pose = local;
                else
                {
                    const Pose& p = batch.poses[static_cast<std::size_t>(b.parent)];
                    for (int row = 0; row < 3; ++row)
                    {
                        for (int col = 0; col < 3; ++col)
                            pose.r[3 * row + col] = p.r[3 * row] * local.r[col] +
                                                    p.r[3 * row + 1] * local.r[3 + col] +
                                                    p.r[3 * row + 2] * local.r[6 + col];
                        pose.t[row] = p.r[3 * row] * local.t[0] + p.r[3 * row + 1] * local.t[1] +
                                      p.r[3 * row + 2] * local.t[2] + p.t[row];
                    }
                }
                for (int s = b.firstSphere; s < b.endSphere; ++s)
                {
                    const float* c = m.spheres[static_cast<std::size_t>(s)].centre;
                    V* world[3] = {&batch.x[s], &batch.y[s], &batch.z[s]};
                    for (int row = 0; row < 3; ++row)
                        *world[row] = pose.r[3 * row] * c[0] + pose.r[3 * row + 1] * c[1] +
                                      pose.r[3 * row + 2] * c[2] + pose.t[row];
                }
            }
        }

        V squared(const V& x)
        {
            return x * x;
        }

        /** Squared distance from the points to the obstacle's solid (0 inside). */
        V squaredDistance(const FlatObstacle& o, const V& x, const V& y, const V& z)
        {
            const V dx = x - o.centre[0], dy = y - o.centre[1], dz = z - o.centre[2];
            if (o.kind == FlatObstacle::Kind::Sphere)
            {
                const V d = stdx::max(stdx::sqrt(dx * dx + dy * dy + dz * dz) - o.half[0], V(0.0f));
                return d * d;
            }
            const float* l = o.toLocal;
            const V px = l[0] * dx + l[1] * dy + l[2] * dz;
            const V py = l[3] * dx + l[4] * dy + l[5] * dz;
            const V pz = l[6] * dx + l[7] * dy + l[8] * dz;
            const V axial = stdx::max(stdx::abs(pz) - o.half[2], V(0.0f));
            if (o.kind == FlatObstacle::Kind::Cylinder)
            {
                const V radial = stdx::max(stdx::sqrt(px * px + py * py) - o.half[0], V(0.0f));
                return radial * radial + axial * axial;
            }
            return squared(stdx::max(stdx::abs(px) - o.half[0], V(0.0f))) +
                   squared(stdx::max(stdx::abs(py) - o.half[1], V(0.0f))) + axial * axial;
        }

        V centreGap(const Pose& a, const Pose& b)
        {
            return squared(a.t[0] - b.t[0]) + squared(a.t[1] - b.t[1]) + squared(a.t[2] - b.t[2]);
        }

        V centreGap(const Pose& a, const float* c)
        {
            return squared(a.t[0] - c[0]) + squared(a.t[1] - c[1]) + squared(a.t[2] - c[2]);
        }

        /** Lanes where a link touches an obstacle; stops at the first body with a contact that \e done
            accepts. */
        template <typename Done>
        M obstacleHits(const Model& m, const std::vector<FlatObstacle>& obstacles, const Batch& batch, M hit,
                       Done done)
        {
            for (std::size_t i = 0; i < m.bodies.size() && !done(hit); ++i)
            {
                const Body& b = m.bodies[i];
                if (b.firstSphere == b.endSphere)
                    continue;
                for (const FlatObstacle& o : obstacles)
                {
                    const float reach = b.reach + o.bound + m.margin;
                    if (stdx::none_of(centreGap(batch.poses[i], o.centre) <= reach * reach))
                        continue;
                    for (int s = b.firstSphere; s < b.endSphere; ++s)
                    {
                        const float r = m.spheres[static_cast<std::size_t>(s)].radius + m.margin;
                        hit = hit || squaredDistance(o, batch.x[s], batch.y[s], batch.z[s]) <= r * r;
                    }
                }
            }
            return hit;
        }

        template <typename Done>
        M selfHits(const Model& m, const Batch& batch, M hit, Done done)
        {
            for (const BodyPair& p : m.bodyPairs)
            {
                if (done(hit))
                    break;
                const Body &a = m.bodies[static_cast<std::size_t>(p.a)],
                           &b = m.bodies[static_cast<std::size_t>(p.b)];
                const float reach = a.reach + b.reach + 2 * m.margin;
                if (stdx::none_of(centreGap(batch.poses[p.a], batch.poses[p.b]) <= reach * reach))
                    continue;
                for (int k = p.firstPair; k < p.endPair; ++k)
                {
                    const auto [sa, sb] = m.pairs[static_cast<std::size_t>(k)];
                    const float r = m.spheres[sa].radius + m.spheres[sb].radius + 2 * m.margin;
                    const V gap = squared(batch.x[sa] - batch.x[sb]) + squared(batch.y[sa] - batch.y[sb]) +
                                  squared(batch.z[sa] - batch.z[sb]);
                    hit = hit || gap <= r * r;
                }
            }
            return hit;
        }

        /** The least distance of a link sphere to an obstacle, per lane (<= 0 in contact). */
        V obstacleDistance(const Model& m, const std::vector<FlatObstacle>& obstacles, const Batch& batch)
        {
            V best = std::numeric_limits<float>::infinity();
            for (std::size_t i = 0; i < m.bodies.size(); ++i)
            {
                const Body& b = m.bodies[i];
                for (const FlatObstacle& o : obstacles)
                {
                    const V lower = stdx::sqrt(centreGap(batch.poses[i], o.centre)) - (b.reach + o.bound);
                    if (b.firstSphere == b.endSphere || stdx::all_of(lower >= best))
                        continue;
                    for (int s = b.firstSphere; s < b.endSphere; ++s)
                    {
                        const float r = m.spheres[static_cast<std::size_t>(s)].radius + m.margin;
                        best = stdx::min(
                            best, stdx::sqrt(squaredDistance(o, batch.x[s], batch.y[s], batch.z[s])) - r);
                    }
                }
            }
            return best;
        }
    }  // namespace

    std::size_t width()
    {
        return V::size();
    }

    const char* instructionSet()
    {
#if defined(__AVX512F__)
        return "AVX-512";
#elif defined(__AVX2__)
        return "AVX2";
#elif defined(__AVX__)
        return "AVX";
#elif defined(__SSE2__)
        return "SSE2";
#else
        return "scalar";
#endif
    }

    std::size_t firstCollision(const Model& m, const std::vector<FlatObstacle>& obstacles, const double* q,
                               std::size_t stride, std::size_t count, bool inOrder)
    {
        Batch& batch = batchInThread(m);
        const auto done = [inOrder](const M& hit) { return inOrder ? bool(hit[0]) : stdx::any_of(hit); };
        for (std::size_t first = 0; first < count; first += V::size())
        {
            const std::size_t n = std::min(V::size(), count - first);
            forward(m, q + first * stride, stride, n, batch);
            M hit = obstacleHits(m, obstacles, batch, M(false), done);
            hit = selfHits(m, batch, hit, done);
            if (stdx::any_of(hit))
                return first + static_cast<std::size_t>(stdx::find_first_set(hit));
        }
        return count;
    }

    void obstacleDistances(const Model& m, const std::vector<FlatObstacle>& obstacles, const double* q,
                           std::size_t stride, std::size_t count, double* distances)
    {
        Batch& batch = batchInThread(m);
        for (std::size_t first = 0; first < count; first += V::size())
        {
            const std::size_t n = std::min(V::size(), count - first);
            forward(m, q + first * stride, stride, n, batch);
            const V d = obstacleDistance(m, obstacles, batch);
            for (std::size_t k = 0; k < n; ++k)
                distances[first + k] = static_cast<double>(d[k]);
        }
    }

    void freeSteps(const Model& m, const std::vector<FlatObstacle>& obstacles, const double* q,
                   std::size_t stride, std::size_t count, const double* rates, double* steps)
    {
        Batch& batch = batchInThread(m);
        double rateSum = 0;
        for (std::size_t j = 0; j < m.joints; ++j)
            rateSum += rates[j];
        for (std::size_t first = 0; first < count; first += V::size())
        {
            const std::size_t n = std::min(V::size(), count - first);
            forward(m, q + first * stride, stride, n, batch);
            V step = obstacleDistance(m, obstacles, batch) / static_cast<float>(std::max(rateSum, 1e-12));
            for (const BodyPair& p : m.bodyPairs)
            {
                double rate = 0;
                for (int j : p.path)
                    rate += rates[j];
                const V gapBound = rate > 0 ? step * static_cast<float>(rate) : V(0.0f);
                const Body &a = m.bodies[static_cast<std::size_t>(p.a)],
                           &b = m.bodies[static_cast<std::size_t>(p.b)];
                const V lower =
                    stdx::sqrt(centreGap(batch.poses[p.a], batch.poses[p.b])) - (a.reach + b.reach);
                if (stdx::all_of(lower > gapBound))
                    continue;
                for (int k = p.firstPair; k < p.endPair; ++k)
                {
                    const auto [sa, sb] = m.pairs[static_cast<std::size_t>(k)];
                    const V gap =
                        stdx::sqrt(squared(batch.x[sa] - batch.x[sb]) + squared(batch.y[sa] - batch.y[sb]) +
                                   squared(batch.z[sa] - batch.z[sb])) -
                        (m.spheres[sa].radius + m.spheres[sb].radius + 2 * m.margin);
                    stdx::where(gap <= 0.0f, step) = stdx::min(step, gap);  // touching, whatever the rate
                    if (rate > 0)
                        step = stdx::min(step, gap / static_cast<float>(rate));
                }
            }
            for (std::size_t k = 0; k < n; ++k)
                steps[first + k] = static_cast<double>(step[k]);
        }
    }
}  // namespace ompl_hnt::rake
