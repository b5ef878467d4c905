#pragma once

#include <cmath>
#include <cstdint>

namespace ompl_hnt
{
    /** \brief SplitMix64: a tiny, fast generator with good statistics. Seeding one per work item from
        (seed, index) makes parallel sampling independent of the thread count. */
    class SplitMix64
    {
      public:
        explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
        SplitMix64(std::uint64_t seed, std::uint64_t stream)
            : state_(seed ^ (0x9E3779B97F4A7C15ull * (stream + 1)))
        {
            next();
        }

        std::uint64_t next()
        {
            std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
            z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
            z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
            return z ^ (z >> 31);
        }

        /** \brief Uniform in [0, 1). */
        double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

        double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

        /** \brief Standard normal (Box-Muller). */
        double normal()
        {
            const double u = 1.0 - uniform(), v = uniform();
            return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
        }

      private:
        std::uint64_t state_;
    };
}  // namespace ompl_hnt
