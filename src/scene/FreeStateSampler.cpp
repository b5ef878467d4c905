#include "ompl_hnt/scene/FreeStateSampler.h"

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    FreeStateSampler::FreeStateSampler(std::shared_ptr<const Scene> scene, std::uint64_t seed,
                                       double minClearance)
        : scene_(std::move(scene)), engine_(seed), minClearance_(minClearance)
    {
    }

    Eigen::VectorXd FreeStateSampler::uniform()
    {
        const Bounds& b = scene_->bounds();
        Eigen::VectorXd q(static_cast<Eigen::Index>(b.dimension()));
        for (Eigen::Index i = 0; i < q.size(); ++i)
        {
            const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;
            q[i] = b.lo()[i] + u * (b.hi()[i] - b.lo()[i]);
        }
        return q;
    }

    Eigen::VectorXd FreeStateSampler::sample(int maxAttempts)
    {
        bool sawFree = false;
        for (int k = 0; k < maxAttempts; ++k)
        {
            Eigen::VectorXd q = uniform();
            const double clearance = scene_->clearance(q);
            if (clearance > minClearance_)
                return q;
            sawFree = sawFree || clearance > 0.0;
            if (k + 1 == kClearanceAttempts && sawFree && minClearance_ > 0.0)
                minClearance_ = 0.0;  // no state is that far from contact: any free state will do
        }
        throw ArgumentError("scene '" + scene_->name() + "': no free state with clearance above " +
                            std::to_string(minClearance_) + " in " + std::to_string(maxAttempts) +
                            " samples");
    }
}  // namespace ompl_hnt
