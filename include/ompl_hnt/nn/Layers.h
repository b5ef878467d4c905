#pragma once

#include "ompl_hnt/nn/Dual.h"

namespace ompl_hnt::nn
{
    /** \brief The building blocks of the time network as free functions on Dual values: forward carries
        tangents, backward takes adjoints of values and tangents (second order). Weights are views into
        the network's flat parameter vector; gradients accumulate (+=) into views of the same layout. */

    /** \brief out = W in + b; tangents W in'. */
    template <typename S, typename MW, typename VB>
    void denseForward(const MW& W, const VB& b, const Dual<S>& in, Dual<S>& out)
    {
        out.value.noalias() = W * in.value;
        out.value.colwise() += b;
        out.tangents.noalias() = W * in.tangents;
    }

    /** \brief Accumulates dW, db; writes the input adjoints when \e dIn is given. */
    template <typename S, typename MW, typename GW, typename GB>
    void denseBackward(const MW& W, const Dual<S>& in, const Dual<S>& dOut, GW&& dW, GB&& db, Dual<S>* dIn)
    {
        dW.noalias() += dOut.value * in.value.transpose();
        if (dOut.tangents.size())
            dW.noalias() += dOut.tangents * in.tangents.transpose();
        db += dOut.value.rowwise().sum();
        if (dIn)
        {
            dIn->value.noalias() = W.transpose() * dOut.value;
            dIn->tangents.noalias() = W.transpose() * dOut.tangents;
        }
    }

    /** \brief out = tanh(pre); tangents tanh'(pre) pre'. */
    template <typename S>
    void tanhForward(const Dual<S>& pre, Dual<S>& out)
    {
        out.value = pre.value.array().tanh();
        out.tangents.resize(pre.tangents.rows(), pre.tangents.cols());
        const auto slope = (1 - out.value.array().square()).eval();
        for (Eigen::Index k = 0; k < pre.directions(); ++k)
            out.tangent(k).array() = slope * pre.tangent(k).array();
    }

    /** \brief Adjoints of pre from those of out = tanh(pre): the tangents' adjoints feed the value's through
        tanh'' (the second-order term). */
    template <typename S>
    void tanhBackward(const Dual<S>& pre, const Dual<S>& out, const Dual<S>& dOut, Dual<S>& dPre)
    {
        const auto t = out.value.array();
        const auto slope = (1 - t.square()).eval();
        const auto curve = (-2 * t * slope).eval();
        dPre.value = slope * dOut.value.array();
        dPre.tangents.resize(dOut.tangents.rows(), dOut.tangents.cols());
        for (Eigen::Index k = 0; k < pre.directions(); ++k)
        {
            dPre.value.array() += curve * pre.tangent(k).array() * dOut.tangent(k).array();
            dPre.tangent(k).array() = slope * dOut.tangent(k).array();
        }
    }

    /** \brief PirateNet-style gate z = a U + (1 - a) V. */
    template <typename S>
    void gateForward(const Dual<S>& a, const Dual<S>& U, const Dual<S>& V, Dual<S>& z)
    {
        const auto diff = (U.value - V.value).array().eval();
        z.value = V.value.array() + a.value.array() * diff;
        z.tangents.resize(a.tangents.rows(), a.tangents.cols());
        for (Eigen::Index k = 0; k < a.directions(); ++k)
            z.tangent(k).array() = a.tangent(k).array() * diff + a.value.array() * U.tangent(k).array() +
                                   (1 - a.value.array()) * V.tangent(k).array();
    }

    /** \brief Writes da; accumulates (+=) into dU and dV. */
    template <typename S>
    void gateBackward(const Dual<S>& a, const Dual<S>& U, const Dual<S>& V, const Dual<S>& dz, Dual<S>& da,
                      Dual<S>& dU, Dual<S>& dV)
    {
        const auto diff = (U.value - V.value).array().eval();
        da.value = dz.value.array() * diff;
        da.tangents.resize(dz.tangents.rows(), dz.tangents.cols());
        dU.value.array() += dz.value.array() * a.value.array();
        dV.value.array() += dz.value.array() * (1 - a.value.array());
        for (Eigen::Index k = 0; k < a.directions(); ++k)
        {
            const auto dzk = dz.tangent(k).array();
            da.value.array() += dzk * (U.tangent(k).array() - V.tangent(k).array());
            da.tangent(k).array() = dzk * diff;
            dU.value.array() += dzk * a.tangent(k).array();
            dV.value.array() -= dzk * a.tangent(k).array();
            dU.tangent(k).array() += dzk * a.value.array();
            dV.tangent(k).array() += dzk * (1 - a.value.array());
        }
    }
}  // namespace ompl_hnt::nn
