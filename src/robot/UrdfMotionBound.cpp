#include <algorithm>

#include "UrdfModel.h"

// How far a link point can move per unit of joint motion.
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
