#include <gtest/gtest.h>

#include <functional>
#include <random>

#include "nn/NetworkTestUtil.h"
#include "ompl_hnt/Error.h"
#include "ompl_hnt/nn/Layers.h"

using namespace ompl_hnt;
using namespace ompl_hnt::nn;
using namespace ompl_hnt::test;
using Md = Matrix<double>;
using Vd = Vector<double>;

TEST(Layers, DensePassesFiniteDifferences)
{
    std::mt19937 rng(1);
    Md W = random(4, 3, rng), b = random(4, 1, rng);
    Dual<double> in = randomDual(3, 5, 2, rng), adj = randomDual(4, 5, 2, rng), out, dIn;
    auto f = [&]
    {
        denseForward(W, b.col(0), in, out);
        return probe(out, adj);
    };
    f();
    Md dW = Md::Zero(4, 3), db = Md::Zero(4, 1);
    dIn.setZero(3, 5, 2);
    denseBackward(W, in, adj, dW, db.col(0), &dIn);
    expectGradient(f, W, dW, 1e-6, "W");
    expectGradient(f, b, db, 1e-6, "b");
    expectGradient(f, in.value, dIn.value, 1e-6, "input");
    expectGradient(f, in.tangents, dIn.tangents, 1e-6, "input tangents");
}

TEST(Layers, TanhPassesFiniteDifferencesIncludingSecondOrder)
{
    std::mt19937 rng(2);
    Dual<double> pre = randomDual(4, 6, 3, rng), adj = randomDual(4, 6, 3, rng), out, dPre;
    auto f = [&]
    {
        tanhForward(pre, out);
        return probe(out, adj);
    };
    f();
    tanhBackward(pre, out, adj, dPre);
    expectGradient(f, pre.value, dPre.value, 1e-6, "value");
    expectGradient(f, pre.tangents, dPre.tangents, 1e-6, "tangents");
}

TEST(Layers, GatePassesFiniteDifferences)
{
    std::mt19937 rng(3);
    Dual<double> a = randomDual(3, 4, 2, rng), U = randomDual(3, 4, 2, rng), V = randomDual(3, 4, 2, rng);
    Dual<double> h = randomDual(3, 4, 2, rng), adj = randomDual(3, 4, 2, rng), out, da;
    auto f = [&]
    {
        gateForward(a, U, V, h, out);
        return probe(out, adj);
    };
    f();
    Dual<double> dU, dV;
    dU.setZero(3, 4, 2);
    dV.setZero(3, 4, 2);
    gateBackward(a, U, V, adj, da, dU, dV);
    expectGradient(f, a.value, da.value, 1e-6, "a");
    expectGradient(f, a.tangents, da.tangents, 1e-6, "a tangents");
    expectGradient(f, U.value, dU.value, 1e-6, "U");
    expectGradient(f, U.tangents, dU.tangents, 1e-6, "U tangents");
    expectGradient(f, V.value, dV.value, 1e-6, "V");
    expectGradient(f, V.tangents, dV.tangents, 1e-6, "V tangents");
    expectGradient(f, h.value, adj.value, 1e-6, "residual");  // the residual passes adjoints on unchanged
    expectGradient(f, h.tangents, adj.tangents, 1e-6, "residual tangents");
    // Every block's gate adds its adjoints to what is there (the encoder zero-fills them once).
    Dual<double> dU2 = dU, dV2 = dV;
    gateBackward(a, U, V, adj, da, dU2, dV2);
    EXPECT_TRUE(dU2.value.isApprox(2 * dU.value) && dU2.tangents.isApprox(2 * dU.tangents));
    EXPECT_TRUE(dV2.value.isApprox(2 * dV.value) && dV2.tangents.isApprox(2 * dV.tangents));
}
