// The sphere model of a UrdfRobot: when every link shape is a sphere, clearance among primitive obstacles is
// computed in closed form (meshes among them through their triangle hierarchies, sphere by sphere) (sphere
// centres from one forward-kinematics pass, point-to-primitive distances, a bounding ball per link and per
// obstacle to skip pairs that cannot be nearer than the best so far).
#include <array>

#include "UrdfModel.h"

namespace ompl_hnt
{
    using namespace urdf_model;

    bool UrdfRobot::Model::buildSphereModel()
    {
        std::vector<Sphere> all;
        std::vector<std::size_t> first;
        std::vector<double> reach(bodies.size(), 0.0);
        for (std::size_t i = 0; i < bodies.size(); ++i)
        {
            first.push_back(all.size());
            for (const Geometry& g : bodies[i].geometry)
            {
                const auto* sphere = dynamic_cast<const fcl::Sphered*>(g.shape.get());
                if (!sphere)
                    return false;
                all.push_back({g.local.translation(), sphere->radius});
                reach[i] = std::max(reach[i], g.local.translation().norm() + sphere->radius);
            }
        }
        first.push_back(all.size());
        spheres = std::move(all);
        firstSphere = std::move(first);
        sphereReach = std::move(reach);
        if (spheres.empty())
            return false;
        rake = buildRake();
        return true;
    }

    int UrdfRobot::Model::mixedSphereModelBody() const
    {
        int other = -1;
        bool sphere = false;
        for (std::size_t i = 0; i < bodies.size(); ++i)
            for (const Geometry& g : bodies[i].geometry)
            {
                const bool isSphere = dynamic_cast<const fcl::Sphered*>(g.shape.get()) != nullptr;
                sphere = sphere || isSphere;
                if (!isSphere && other < 0)
                    other = static_cast<int>(i);
            }
        return sphere ? other : -1;
    }

    namespace
    {
        /** Room for the spheres' world centres: on the stack for robots of up to 256 spheres. */
        class CentreBuffer
        {
          public:
            explicit CentreBuffer(std::size_t spheres) : heap_(spheres > kOnStack ? spheres : 0) {}
            Eigen::Vector3d* data() { return heap_.empty() ? stack_.data() : heap_.data(); }

          private:
            static constexpr std::size_t kOnStack = 256;
            std::array<Eigen::Vector3d, kOnStack> stack_;
            std::vector<Eigen::Vector3d> heap_;
        };

        /** Whether points sqrt(d) apart with bounding radii summing to r are at least \e gap apart:
            sqrt(d) - r >= gap without a square root. */
        bool apart(double d, double r, double gap)
        {
            return r + gap >= 0 && d >= (r + gap) * (r + gap);
        }
    }  // namespace

    void UrdfRobot::Model::placeSpheres(const std::vector<Eigen::Isometry3d>& poses,
                                        Eigen::Vector3d* centres) const
    {
        for (std::size_t i = 0; i < bodies.size(); ++i)
            for (std::size_t s = firstSphere[i]; s < firstSphere[i + 1]; ++s)
                centres[s] = poses[i] * spheres[s].local;
    }

    void UrdfRobot::Model::closestSphereObstacle(const PrimitiveDistance& world,
                                                 const std::vector<Eigen::Isometry3d>& poses,
                                                 const Eigen::Vector3d* centres, Closest& closest) const
    {
        // A sphere at distance d of its centre is d - r away; the bounding balls of links and obstacles cull
        // the pairs that cannot be nearer than the best so far.
        for (std::size_t i = 0; i < bodies.size(); ++i)
        {
            const Eigen::Vector3d origin = poses[i].translation();
            for (std::size_t k = 0; k < world.size(); ++k)
            {
                const auto& shape = world.shape(k);
                if (apart((origin - shape.center).squaredNorm(), sphereReach[i] + shape.bound,
                          closest.distance))
                    continue;
                for (std::size_t s = firstSphere[i]; s < firstSphere[i + 1]; ++s)
                {
                    const Eigen::Vector3d& c = centres[s];
                    const double r = spheres[s].radius;
                    if (apart((c - shape.center).squaredNorm(), r + shape.bound, closest.distance))
                        continue;
                    Eigen::Vector3d nearest;
                    const double d = world.ballDistance(k, c, r, nearest, closest.distance);
                    if (d < closest.distance)
                    {
                        const Eigen::Vector3d toward = nearest - c;
                        const double length = toward.norm();
                        closest = {d, static_cast<int>(i), -1,
                                   length > 0 ? Eigen::Vector3d(c + toward * (r / length)) : c, nearest};
                    }
                }
            }
        }
    }

    double UrdfRobot::Model::sphereClearance(const PrimitiveDistance& world,
                                             const std::vector<Eigen::Isometry3d>& poses,
                                             Eigen::VectorXd* gradient, bool withSelf, double cap) const
    {
        CentreBuffer buffer(spheres.size());
        Eigen::Vector3d* centres = buffer.data();
        placeSpheres(poses, centres);
        Closest closest;
        closest.distance = cap;
        // Links against links: half the gap (both move). First: in most arms their gaps are small, so the
        // bounding balls cull most obstacle spheres after them.
        static const std::vector<SelfPair> kNone;
        for (const SelfPair& p : withSelf ? selfPairs : kNone)
        {
            const int a = p.a, b = p.b;
            if (apart((poses[a].translation() - poses[b].translation()).squaredNorm(),
                      sphereReach[a] + sphereReach[b], 2 * closest.distance))
                continue;
            for (const auto& [ga, gb] : p.geometries)
            {
                const std::size_t sa = firstSphere[a] + ga, sb = firstSphere[b] + gb;
                const Eigen::Vector3d ab = centres[sb] - centres[sa];
                const double ra = spheres[sa].radius, rb = spheres[sb].radius;
                const double gap = ab.squaredNorm();
                if (apart(gap, ra + rb, 2 * closest.distance))  // not nearer than the best
                    continue;
                const double length = std::sqrt(gap);
                const double d = 0.5 * (length - ra - rb);
                if (d < closest.distance)
                {
                    const Eigen::Vector3d u =
                        length > 0 ? Eigen::Vector3d(ab / length) : Eigen::Vector3d::Zero();
                    closest = {d, a, b, centres[sa] + ra * u, centres[sb] - rb * u};
                }
            }
        }
        closestSphereObstacle(world, poses, centres, closest);
        if (gradient)
            gradientAt(closest, poses, *gradient);
        return closest.distance;
    }

    double UrdfRobot::Model::sphereFreeStep(const PrimitiveDistance& world,
                                            const std::vector<Eigen::Isometry3d>& poses,
                                            const Eigen::VectorXd& rates) const
    {
        CentreBuffer buffer(spheres.size());
        Eigen::Vector3d* centres = buffer.data();
        placeSpheres(poses, centres);
        Closest obstacle;
        closestSphereObstacle(world, poses, centres, obstacle);
        double step = obstacle.distance / std::max(rates.sum(), 1e-12);
        // A pair's gap changes at most at the rate of the joints between its links: the whole gap, divided
        // by that rate, is the pair's step. A pair that this motion does not move only must not touch.
        for (const SelfPair& p : selfPairs)
        {
            double rate = 0;
            for (int j : p.path)
                rate += rates[j];
            const double gapBound = rate > 0 ? step * rate : 0.0;  // pairs this far apart do not matter
            const int a = p.a, b = p.b;
            if (apart((poses[a].translation() - poses[b].translation()).squaredNorm(),
                      sphereReach[a] + sphereReach[b], gapBound))
                continue;
            for (const auto& [ga, gb] : p.geometries)
            {
                const std::size_t sa = firstSphere[a] + ga, sb = firstSphere[b] + gb;
                const double gap = (centres[sb] - centres[sa]).squaredNorm();
                const double r = spheres[sa].radius + spheres[sb].radius;
                if (apart(gap, r, rate > 0 ? step * rate : 0.0))
                    continue;
                const double d = std::sqrt(gap) - r;
                if (d <= 0)
                    return d;
                if (rate > 0)
                    step = std::min(step, d / rate);
            }
        }
        return step;
    }

    bool UrdfRobot::Model::spheresFree(const PrimitiveDistance& world,
                                       const std::vector<Eigen::Isometry3d>& poses) const
    {
        CentreBuffer buffer(spheres.size());
        Eigen::Vector3d* centres = buffer.data();
        for (std::size_t i = 0; i < bodies.size(); ++i)
        {
            const Eigen::Vector3d origin = poses[i].translation();
            for (std::size_t s = firstSphere[i]; s < firstSphere[i + 1]; ++s)
                centres[s] = poses[i] * spheres[s].local;
            for (std::size_t k = 0; k < world.size(); ++k)
            {
                const auto& shape = world.shape(k);
                const double reach = sphereReach[i] + shape.bound;
                if ((origin - shape.center).squaredNorm() > reach * reach)
                    continue;
                for (std::size_t s = firstSphere[i]; s < firstSphere[i + 1]; ++s)
                {
                    const double r = spheres[s].radius + shape.bound;
                    if ((centres[s] - shape.center).squaredNorm() <= r * r &&
                        world.touches(k, centres[s], spheres[s].radius))
                        return false;
                }
            }
        }
        for (const SelfPair& p : selfPairs)
        {
            const double reach = sphereReach[p.a] + sphereReach[p.b];
            if ((poses[p.a].translation() - poses[p.b].translation()).squaredNorm() > reach * reach)
                continue;
            for (const auto& [ga, gb] : p.geometries)
            {
                const std::size_t sa = firstSphere[p.a] + ga, sb = firstSphere[p.b] + gb;
                const double r = spheres[sa].radius + spheres[sb].radius;
                if ((centres[sb] - centres[sa]).squaredNorm() <= r * r)
                    return false;
            }
        }
        return true;
    }
}  // namespace ompl_hnt
