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

    // Half the distance between two links: both move, so half keeps freeRadius() a guarantee.
    Closest UrdfRobot::Model::pairDistance(std::vector<std::vector<fcl::CollisionObjectd>>& objects, int a,
                                           int b, const fcl::DistanceRequestd& request)
    {
        Closest closest;
        for (auto& oa : objects[a])
            for (auto& ob : objects[b])
            {
                fcl::DistanceResultd r;
                fcl::distance(&oa, &ob, request, r);
                if (0.5 * r.min_distance < closest.distance)
                    closest = {0.5 * r.min_distance, a, b, r.nearest_points[0], r.nearest_points[1]};
            }
        return closest;
    }

    // Pairs to leave out: those touching at the default configuration (every joint at 0, clamped into
    // its limits; MoveIt's setup assistant's "Default" rule: sphere models overlap there by design), and
    // those whose distance never changes over sampled configurations (a sphere on the axis between
    // them): they cannot collide, and keeping them would cap every clearance at their gap.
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
        auto isStatic = [&](const std::pair<int, int>& p)
        {
            const double d0 = pairDistance(defaultObjects, p.first, p.second, request).distance;
            if (!(d0 > 0))
                return true;
            for (auto& objects : samples)
                if (std::abs(pairDistance(objects, p.first, p.second, request).distance - d0) > 1e-9)
                    return false;
            return true;
        };
        selfPairs.erase(std::remove_if(selfPairs.begin(), selfPairs.end(), isStatic), selfPairs.end());
    }

    namespace urdf_model
    {
        std::vector<std::pair<int, int>> selfPairs(
            const std::vector<Body>& bodies, const std::vector<std::pair<std::string, std::string>>& disabled)
        {
            std::set<std::pair<std::string, std::string>> skip;
            for (const auto& [a, b] : disabled)
                skip.insert(std::minmax(a, b));
            std::vector<std::pair<int, int>> pairs;
            for (int a = 0; a < static_cast<int>(bodies.size()); ++a)
                for (int b = a + 1; b < static_cast<int>(bodies.size()); ++b)
                {
                    const Body &A = bodies[a], &B = bodies[b];
                    if (A.geometry.empty() || B.geometry.empty() || A.movedBy == B.movedBy || B.parent == a ||
                        skip.count(std::minmax(A.name, B.name)))
                        continue;
                    pairs.emplace_back(a, b);
                }
            return pairs;
        }

    }  // namespace urdf_model
}  // namespace ompl_hnt
