#pragma once

#include <type_traits>

#include "ompl_hnt/nn/Dual.h"
#include "ompl_hnt/nn/NativeProducts.h"

namespace ompl_hnt::nn
{
    /** \brief C = op(A) op(B) (or += when \e accumulate) on column-major matrices or views: for float through
        nativeProduct(), the network's hot path; for double (the gradient checks) through Eigen. */
    template <typename S, typename MA, typename MB, typename MC>
    void product(const MA& A, bool transposeA, const MB& B, bool transposeB, bool accumulate, MC&& C)
    {
        if constexpr (std::is_same_v<S, float>)
            nativeProduct(transposeA, transposeB, C.rows(), C.cols(), transposeA ? A.rows() : A.cols(),
                          A.data(), A.outerStride(), B.data(), B.outerStride(), accumulate, C.data(),
                          C.outerStride());
        else
        {
            auto assign = [&](const auto& ab)
            {
                if (accumulate)
                    C.noalias() += ab;
                else
                    C.noalias() = ab;
            };
            if (transposeA && transposeB)
                assign(A.transpose() * B.transpose());
            else if (transposeA)
                assign(A.transpose() * B);
            else if (transposeB)
                assign(A * B.transpose());
            else
                assign(A * B);
        }
    }

    /** \brief The building blocks of the time network as free functions on Dual values: forward carries
        tangents, backward takes adjoints of values and tangents (second order). Weights are views into
        the network's flat parameter vector; gradients accumulate (+=) into views of the same layout.
        Element-wise factors such as tanh' are recomputed inside each expression rather than kept in
        temporaries, and outputs are written where their sums go: each pass over these multi-megabyte arrays
        costs memory traffic. */

    /** \brief out = W in + b; tangents W in'. */
    template <typename S, typename MW, typename VB>
    void denseForward(const MW& W, const VB& b, const Dual<S>& in, Dual<S>& out)
    {
        // The bias fills the output that the product then adds to (an assigned product zero-fills first).
        out.value = b.rowwise().replicate(in.batch());
        product<S>(W, false, in.value, false, true, out.value);
        out.tangents.resize(W.rows(), in.tangents.cols());
        product<S>(W, false, in.tangents, false, false, out.tangents);
    }

    /** \brief Accumulates (+=) dW, db and, when \e dIn is given, the input adjoints (sized like \e in). */
    template <typename S, typename MW, typename GW, typename GB>
    void denseBackward(const MW& W, const Dual<S>& in, const Dual<S>& dOut, GW&& dW, GB&& db, Dual<S>* dIn)
    {
        product<S>(dOut.value, false, in.value, true, true, dW);
        if (dOut.tangents.size())
            product<S>(dOut.tangents, false, in.tangents, true, true, dW);
        db += dOut.value.rowwise().sum();
        if (dIn)
        {
            product<S>(W, true, dOut.value, false, true, dIn->value);
            product<S>(W, true, dOut.tangents, false, true, dIn->tangents);
        }
    }

    /** \brief out = tanh(pre); tangents tanh'(pre) pre'. */
    template <typename S>
    void tanhForward(const Dual<S>& pre, Dual<S>& out)
    {
        out.value = pre.value.array().tanh();
        out.tangents.resize(pre.tangents.rows(), pre.tangents.cols());
        for (Eigen::Index k = 0; k < pre.directions(); ++k)
            out.tangent(k).array() = (1 - out.value.array().square()) * pre.tangent(k).array();
    }

    /** \brief Adjoints of pre from those of out = tanh(pre): the tangents' adjoints feed the value's through
        tanh'' = -2 t tanh' (the second-order term). */
    template <typename S>
    void tanhBackward(const Dual<S>& pre, const Dual<S>& out, const Dual<S>& dOut, Dual<S>& dPre)
    {
        const auto t = out.value.array();
        dPre.value = (1 - t.square()) * dOut.value.array();
        dPre.tangents.resize(dOut.tangents.rows(), dOut.tangents.cols());
        for (Eigen::Index k = 0; k < pre.directions(); ++k)
        {
            dPre.value.array() +=
                -2 * t * (1 - t.square()) * pre.tangent(k).array() * dOut.tangent(k).array();
            dPre.tangent(k).array() = (1 - t.square()) * dOut.tangent(k).array();
        }
    }

    /** \brief A PirateNet-style gate on a residual stream: out = h + a U + (1 - a) V. */
    template <typename S>
    void gateForward(const Dual<S>& a, const Dual<S>& U, const Dual<S>& V, const Dual<S>& h, Dual<S>& out)
    {
        out.value = h.value.array() + V.value.array() + a.value.array() * (U.value - V.value).array();
        out.tangents.resize(a.tangents.rows(), a.tangents.cols());
        for (Eigen::Index k = 0; k < a.directions(); ++k)
            out.tangent(k).array() =
                h.tangent(k).array() + a.tangent(k).array() * (U.value - V.value).array() +
                a.value.array() * U.tangent(k).array() + (1 - a.value.array()) * V.tangent(k).array();
    }

    /** \brief Writes da; accumulates (+=) into dU and dV (the residual stream's adjoint is dOut itself). */
    template <typename S>
    void gateBackward(const Dual<S>& a, const Dual<S>& U, const Dual<S>& V, const Dual<S>& dOut, Dual<S>& da,
                      Dual<S>& dU, Dual<S>& dV)
    {
        da.value = dOut.value.array() * (U.value - V.value).array();
        da.tangents.resize(dOut.tangents.rows(), dOut.tangents.cols());
        dU.value.array() += dOut.value.array() * a.value.array();
        dV.value.array() += dOut.value.array() * (1 - a.value.array());
        for (Eigen::Index k = 0; k < a.directions(); ++k)
        {
            const auto dk = dOut.tangent(k).array();
            da.value.array() += dk * (U.tangent(k).array() - V.tangent(k).array());
            da.tangent(k).array() = dk * (U.value - V.value).array();
            dU.value.array() += dk * a.tangent(k).array();
            dV.value.array() -= dk * a.tangent(k).array();
            dU.tangent(k).array() += dk * a.value.array();
            dV.tangent(k).array() += dk * (1 - a.value.array());
        }
    }
}  // namespace ompl_hnt::nn
