#include <algorithm>
#include <iterator>

#include "UrdfModel.h"

// How far a link point can move per unit of joint motion, and the free step along a motion it bounds.
namespace ompl_hnt::urdf_model
{
    // r_j bounds the distance of any link point from active joint j's axis (1 for a prismatic joint):
    // |dp| <= sum_j r_j |dq_j| <= |r| |dq|.
    Eigen::VectorXd jointReach(const std::vector<Body>& bodies, std::size_t joints)
    {
        Eigen::VectorXd r = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joints));
        for (const Body& leaf : bodies)
        {
            double reach = 0.0;
            for (const auto& g : leaf.geometry)
                reach = std::max(reach, g.reach);
            if (leaf.geometry.empty())
                continue;
            for (const Body* b = &leaf; b; b = b->parent < 0 ? nullptr : &bodies[b->parent])
            {
                if (b->active >= 0)
                    r[b->active] = std::max(r[b->active], b->kind == JointKind::Revolute ? reach : 1.0);
                reach += b->origin.translation().norm() + b->travel;
            }
        }
        return r;
    }
}  // namespace ompl_hnt::urdf_model

namespace ompl_hnt
{
    using namespace urdf_model;

    void UrdfRobot::Model::setPairPaths()
    {
        for (SelfPair& p : selfPairs)
        {
            std::vector<int> a = bodies[p.a].movedBy, b = bodies[p.b].movedBy;
            std::sort(a.begin(), a.end());
            std::sort(b.begin(), b.end());
            p.path.clear();
            std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(p.path));
        }
    }

    // Link points move at most at sum_j rates_j: the obstacle distance over that rate is free. A self pair's
    // gap changes only by the joints of its path (the joints above both links turn them together, which
    // keeps every distance between their points), so its whole gap over their rates is free too.
    double UrdfRobot::Model::fclFreeStep(const CollisionWorld& world,
                                         const std::vector<Eigen::Isometry3d>& poses,
                                         const Eigen::VectorXd& rates) const
    {
        auto objects = place(poses);
        const fcl::DistanceRequestd request;
        double step = closestObstacle(world, objects, request).distance / std::max(rates.sum(), 1e-12);
        for (const SelfPair& p : selfPairs)
        {
            double rate = 0;
            for (int j : p.path)
                rate += rates[j];
            const double gap = 2 * pairDistance(objects, p, request).distance;  // pairDistance halves it
            if (!(gap > 0))
                return gap;
            if (rate > 0)
                step = std::min(step, gap / rate);
        }
        return step;
    }
}  // namespace ompl_hnt
