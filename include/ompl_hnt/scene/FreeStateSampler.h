#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <random>

#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief Uniform samples of a scene's free space (rejection), seeded and reproducible: query
        generation for tests, demos and benchmarks. One sampler per thread. */
    class FreeStateSampler
    {
      public:
        /** \brief Samples need clearance > \e minClearance, where the scene has such states: when
            kClearanceAttempts draws find free states but none that far from contact (an arm, whose clearance
            in metres may never reach a d_min in joint units), any free state from then on. */
        FreeStateSampler(std::shared_ptr<const Scene> scene, std::uint64_t seed, double minClearance = 0.0);

        /** \brief A free state; throws ArgumentError when \e maxAttempts uniform draws find none (a scene
            with no free space, or a clearance nothing meets). */
        Eigen::VectorXd sample(int maxAttempts = 1000000);

        /** \brief The draws after which a clearance no free state reached is given up. */
        static constexpr int kClearanceAttempts = 20000;

        /** \brief A uniform point of the bounds, valid or not. */
        Eigen::VectorXd uniform();

      private:
        std::shared_ptr<const Scene> scene_;
        std::mt19937_64 engine_;
        double minClearance_;
    };
}  // namespace ompl_hnt
