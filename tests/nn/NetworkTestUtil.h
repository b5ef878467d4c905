#pragma once

#include <algorithm>
#include <cmath>

#include "ompl_hnt/nn/TimeNetwork.h"

namespace ompl_hnt::test
{
    /** A network small enough for finite differences over all of its weights. */
    inline nn::Architecture tinyArchitecture(std::uint32_t dimension, std::uint32_t frequencies,
                                             std::uint64_t seed)
    {
        nn::Architecture a;
        a.dimension = dimension;
        a.frequencies = frequencies;
        a.blocks = 2;
        a.headWidth = frequencies - 1;
        a.fourierSigma = 1.0;
        a.seed = seed;
        return a;
    }

    /** |a - b| relative to the larger of them (floored at 1e-7), for finite-difference checks. */
    inline double relativeError(double a, double b)
    {
        return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-7});
    }
}  // namespace ompl_hnt::test
