#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "UrdfModel.h"

// Self-collision: which link pairs are checked, and their distances.
namespace ompl_hnt
{
    using namespace urdf_model;

    // One FCL object per link geometry, placed at the given link poses.
    std::vector<std::vector<fcl::CollisionObjectd>> UrdfRobot::Model::place(
        const std::vector<Eigen::Isometry3d>& poses) const
    {
        std::vector<std::vector<fcl::CollisionObjectd>> objects(bodies.size());
        for (std::size_t i = 0; i < bodies.size(); ++i)
            for (const auto& g : bodies[i].geometry)
            {
                objects[i].emplace_back(g.shape, fcl::Transform3d(poses[i] * g.local));
                objects[i].back().computeAABB();
            }
        return objects;
    }

    namespace
    {
        fcl::DistanceResultd geometryDistance(std::vector<std::vector<fcl::CollisionObjectd>>& objects,
                                              const SelfPair& p, const std::pair<int, int>& g,
                                              const fcl::DistanceRequestd& request)
        {
            fcl::DistanceResultd r;
            fcl::distance(&objects[p.a][g.first], &objects[p.b][g.second], request, r);
            return r;
        }
    }  // namespace

    // Half the distance between two links: both move, so half keeps freeRadius() a guarantee.
    Closest UrdfRobot::Model::pairDistance(std::vector<std::vector<fcl::CollisionObjectd>>& objects,
                                           const SelfPair& p, const fcl::DistanceRequestd& request)
    {
        Closest closest;
        for (const auto& g : p.geometries)
        {
            const fcl::DistanceResultd r = geometryDistance(objects, p, g, request);
            if (0.5 * r.min_distance < closest.distance)
                closest = {0.5 * r.min_distance, p.a, p.b, r.nearest_points[0], r.nearest_points[1]};
        }
        return closest;
    }

    // Pairs to leave out: link pairs touching at the default configuration (every joint at 0, clamped into
    // its limits; MoveIt's setup assistant's "Default" rule: sphere models overlap there by design), and
    // geometry pairs whose distance never changes over sampled configurations (two spheres on the axis
    // of the joints between them, as at a Panda's wrist): they cannot collide, and keeping them would cap
    // every clearance at their gap. A link pair left with no geometry pair goes too.
    void UrdfRobot::Model::dropStaticPairs()
    {
        constexpr int kSamples = 32;
        const Eigen::VectorXd lo = bounds.lo(), hi = bounds.hi();
        const fcl::DistanceRequestd request;
        auto defaultObjects = place(forward(Eigen::VectorXd::Zero(lo.size()).cwiseMax(lo).cwiseMin(hi)));
        std::vector<std::vector<std::vector<fcl::CollisionObjectd>>> samples;
        std::mt19937_64 rng(1);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        for (int k = 0; k < kSamples; ++k)
        {
            Eigen::VectorXd q(lo.size());
            for (Eigen::Index i = 0; i < q.size(); ++i)
                q[i] = lo[i] + unit(rng) * (hi[i] - lo[i]);
            samples.push_back(place(forward(q)));
        }
        auto changes = [&](const SelfPair& p, const std::pair<int, int>& g)
        {
            const double d0 = geometryDistance(defaultObjects, p, g, request).min_distance;
            for (auto& objects : samples)
                if (std::abs(geometryDistance(objects, p, g, request).min_distance - d0) > 1e-9)
                    return true;
            return false;
        };
        std::vector<SelfPair> kept;
        for (SelfPair& p : selfPairs)
        {
            if (!(pairDistance(defaultObjects, p, request).distance > 0))
                continue;
            SelfPair moving{p.a, p.b, {}, {}};
            for (const auto& g : p.geometries)
                if (changes(p, g))
                    moving.geometries.push_back(g);
            if (!moving.geometries.empty())
                kept.push_back(std::move(moving));
        }
        selfPairs = std::move(kept);
    }

    namespace urdf_model
    {
        std::vector<SelfPair> selfPairs(const std::vector<Body>& bodies,
                                        const std::vector<std::pair<std::string, std::string>>& disabled)
        {
            std::set<std::pair<std::string, std::string>> skip;
            for (const auto& [a, b] : disabled)
                skip.insert(std::minmax(a, b));
            std::vector<SelfPair> pairs;
            for (int a = 0; a < static_cast<int>(bodies.size()); ++a)
                for (int b = a + 1; b < static_cast<int>(bodies.size()); ++b)
                {
                    const Body &A = bodies[a], &B = bodies[b];
                    if (A.geometry.empty() || B.geometry.empty() || A.movedBy == B.movedBy || B.parent == a ||
                        skip.count(std::minmax(A.name, B.name)))
                        continue;
                    SelfPair p{a, b, {}, {}};
                    for (int ga = 0; ga < static_cast<int>(A.geometry.size()); ++ga)
                        for (int gb = 0; gb < static_cast<int>(B.geometry.size()); ++gb)
                            p.geometries.emplace_back(ga, gb);
                    pairs.push_back(std::move(p));
                }
            return pairs;
        }

    }  // namespace urdf_model
}  // namespace ompl_hnt
