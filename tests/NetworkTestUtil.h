#pragma once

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
}  // namespace ompl_hnt::test
