#pragma once

#include <Eigen/Core>

namespace ompl_hnt::nn
{
    template <typename S>
    using Matrix = Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic>;
    template <typename S>
    using Vector = Eigen::Matrix<S, Eigen::Dynamic, 1>;

    /** \brief Batched values of one layer with their forward-mode tangents: \c value is rows x B, and
        tangent direction k is the block of columns [k B, (k+1) B) of \c tangents. With 0 directions it is
        a plain value pass. Carrying tangents through every layer gives the input gradients of T; reverse
        mode over values and tangents then gives the weight gradients of losses built from T and grad T. */
    template <typename S>
    struct Dual
    {
        Matrix<S> value, tangents;

        Eigen::Index batch() const { return value.cols(); }
        Eigen::Index directions() const { return value.cols() ? tangents.cols() / value.cols() : 0; }
        auto tangent(Eigen::Index k) { return tangents.middleCols(k * batch(), batch()); }
        auto tangent(Eigen::Index k) const { return tangents.middleCols(k * batch(), batch()); }
        /** \brief Sizes for \e rows x \e batch values and \e directions tangents (contents undefined). */
        void resize(Eigen::Index rows, Eigen::Index batch, Eigen::Index directions)
        {
            value.resize(rows, batch);
            tangents.resize(rows, batch * directions);
        }
        void setZero(Eigen::Index rows, Eigen::Index batch, Eigen::Index directions)
        {
            value.setZero(rows, batch);
            tangents.setZero(rows, batch * directions);
        }
    };
}  // namespace ompl_hnt::nn
