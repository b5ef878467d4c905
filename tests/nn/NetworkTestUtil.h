#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "ompl_hnt/nn/Layers.h"
#include "ompl_hnt/nn/TimeNetwork.h"

namespace ompl_hnt::test
{
    using nn::Dual;
    using nn::Matrix;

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

    inline Matrix<double> random(Eigen::Index r, Eigen::Index c, std::mt19937& rng, double scale = 0.4)
    {
        std::uniform_real_distribution<double> u(-scale, scale);
        Matrix<double> m(r, c);
        for (Eigen::Index i = 0; i < m.size(); ++i)
            m.data()[i] = u(rng);
        return m;
    }

    // Central differences of f at every entry of x, against the analytic gradient g.
    inline void expectGradient(const std::function<double()>& f, Matrix<double>& x, const Matrix<double>& g,
                               double tolerance, const char* what)
    {
        ASSERT_EQ(x.size(), g.size());
        for (Eigen::Index i = 0; i < x.size(); ++i)
        {
            const double keep = x.data()[i], h = 1e-6;
            x.data()[i] = keep + h;
            const double up = f();
            x.data()[i] = keep - h;
            const double down = f();
            x.data()[i] = keep;
            EXPECT_LT(relativeError((up - down) / (2 * h), g.data()[i]), tolerance) << what << " entry " << i;
        }
    }

    inline Dual<double> randomDual(Eigen::Index rows, Eigen::Index batch, Eigen::Index k, std::mt19937& rng)
    {
        Dual<double> d;
        d.value = random(rows, batch, rng, 1.0);
        d.tangents = random(rows, batch * k, rng, 1.0);
        return d;
    }

    // A scalar probe of a Dual: sum of R .* value + Q .* tangents, whose adjoints are R and Q.
    inline double probe(const Dual<double>& d, const Dual<double>& adjoint)
    {
        return d.value.cwiseProduct(adjoint.value).sum() + d.tangents.cwiseProduct(adjoint.tangents).sum();
    }
}  // namespace ompl_hnt::test
