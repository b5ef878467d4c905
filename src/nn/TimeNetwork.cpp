#include "ompl_hnt/nn/TimeNetwork.h"

#include <cmath>
#include <stdexcept>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/nn/Layers.h"
#include "ompl_hnt/util/Random.h"

namespace ompl_hnt::nn
{
    std::uint64_t Architecture::parameterCount() const
    {
        const std::uint64_t W = width(), H = headWidth;
        return (2 + blocks) * (W * W + W) + H * 2 * W + H + H + 1;  // U, V, the blocks, the two head layers
    }

    void Architecture::check() const
    {
        if (dimension < 1 || dimension > 32)
            throw ArgumentError("network: dimension must be in [1, 32]");
        if (frequencies < 1 || frequencies > 2048 || blocks < 1 || blocks > 32 || headWidth < 1 ||
            headWidth > 4096)
            throw ArgumentError(
                "network: frequencies must be in [1, 2048], blocks in [1, 32] and the head width "
                "in [1, 4096]");
        if (parameterCount() > kMaxParameters)
            throw ArgumentError("network: " + std::to_string(parameterCount()) + " parameters (width " +
                                std::to_string(width()) + ", " + std::to_string(blocks) + " blocks, head " +
                                std::to_string(headWidth) + ") exceed the limit of " +
                                std::to_string(kMaxParameters));
        if (output != OutputForm::InverseSigmoid && output != OutputForm::Exponential)
            throw ArgumentError("network: unknown output form");
        if (!(fourierSigma > 0) || !std::isfinite(fourierSigma) || !(epsilon > 0) ||
            !std::isfinite(epsilon) || !(fourierSigmaLow >= 0) || !std::isfinite(fourierSigmaLow))
            throw ArgumentError("network: Fourier sigma and epsilon must be finite and > 0");
    }

    template <typename S>
    TimeNetwork<S>::TimeNetwork(const Architecture& architecture) : architecture_(architecture)
    {
        architecture_.check();
        layout();
        initialise();
    }

    template <typename S>
    TimeNetwork<S>::TimeNetwork(const Architecture& architecture, std::shared_ptr<const TimeNetwork> prior)
        : architecture_(architecture), prior_(std::move(prior))
    {
        architecture_.check();
        checkPrior();
        layout();
        initialise();
    }

    template <typename S>
    TimeNetwork<S>::TimeNetwork(const Architecture& architecture, Vector<S> parameters, Matrix<S> fourier,
                                std::shared_ptr<const TimeNetwork> prior)
        : architecture_(architecture),
          parameters_(std::move(parameters)),
          fourier_(std::move(fourier)),
          prior_(std::move(prior))
    {
        architecture_.check();
        checkPrior();
        const Vector<S> given = parameters_;
        layout();
        if (given.size() != parameters_.size() || fourier_.rows() != architecture_.frequencies ||
            fourier_.cols() != architecture_.dimension)
            throw ArgumentError("network: parameter or Fourier sizes do not match the architecture");
        parameters_ = given;
    }

    template <typename S>
    void TimeNetwork<S>::checkPrior() const
    {
        if (!prior_)
            return;
        if (prior_->architecture().dimension != architecture_.dimension)
            throw ArgumentError("network: the prior is " + std::to_string(prior_->architecture().dimension) +
                                "D, the network " + std::to_string(architecture_.dimension) + "D");
        if (architecture_.output != OutputForm::Exponential)
            throw ArgumentError("network: a residual on a prior needs the exponential output form");
    }

    template <typename S>
    void TimeNetwork<S>::layout()
    {
        const Eigen::Index W = architecture_.width(), H = architecture_.headWidth;
        Eigen::Index offset = 0;
        auto slot = [&](Eigen::Index rows, Eigen::Index cols, bool weight)
        {
            const Slot s{offset, rows, cols};
            offset += rows * cols;
            decay_.insert(decay_.end(), static_cast<std::size_t>(rows * cols), weight);
            return s;
        };
        decay_.clear();
        wu_ = slot(W, W, true);
        bu_ = slot(W, 1, false);
        wv_ = slot(W, W, true);
        bv_ = slot(W, 1, false);
        blockW_.clear();
        blockB_.clear();
        for (std::uint32_t l = 0; l < architecture_.blocks; ++l)
        {
            blockW_.push_back(slot(W, W, true));
            blockB_.push_back(slot(W, 1, false));
        }
        h1w_ = slot(H, 2 * W, true);
        h1b_ = slot(H, 1, false);
        h2w_ = slot(1, H, true);
        h2b_ = slot(1, 1, false);
        if (static_cast<std::uint64_t>(offset) != architecture_.parameterCount())
            throw std::logic_error("network: the layout and Architecture::parameterCount() disagree");
        parameters_.setZero(offset);
    }

    template <typename S>
    void TimeNetwork<S>::initialise()
    {
        SplitMix64 rng(architecture_.seed);
        fourier_.resize(architecture_.frequencies, architecture_.dimension);
        // Rows (frequencies) alternate between the two scales when a low one is given.
        const double low =
            architecture_.fourierSigmaLow > 0 ? architecture_.fourierSigmaLow : architecture_.fourierSigma;
        for (Eigen::Index c = 0; c < fourier_.cols(); ++c)
            for (Eigen::Index r = 0; r < fourier_.rows(); ++r)
                fourier_(r, c) = static_cast<S>((r % 2 ? low : architecture_.fourierSigma) * rng.normal());
        // Glorot-uniform weights, zero biases but the output's.
        for (const Slot* s : {&wu_, &wv_, &h1w_, &h2w_})
        {
            const double limit = std::sqrt(6.0 / static_cast<double>(s->rows + s->cols));
            for (Eigen::Index i = 0; i < s->rows * s->cols; ++i)
                parameters_[s->offset + i] = static_cast<S>(rng.uniform(-limit, limit));
        }
        for (const Slot& s : blockW_)
        {
            const double limit = std::sqrt(6.0 / static_cast<double>(s.rows + s.cols));
            for (Eigen::Index i = 0; i < s.rows * s.cols; ++i)
                parameters_[s.offset + i] = static_cast<S>(rng.uniform(-limit, limit));
        }
        // y starts near the value that gives T = 2 D, a middling speed of 0.5. A residual starts at y = 0
        // exactly (zero last layer), so training begins from the prior itself.
        parameters_[h2b_.offset] =
            architecture_.output == OutputForm::Exponential && !prior_ ? S(std::log(2.0)) : S(0);
        if (prior_)
            view(parameters_, h2w_).setZero();
    }

    template <typename S>
    void TimeNetwork<S>::outputFactor(const Vector<S>& y, Vector<S>& G, Vector<S>& G1, Vector<S>& G2) const
    {
        if (architecture_.output == OutputForm::Exponential)
        {
            G = y.array().exp();
            G1 = G;
            G2 = G;
            return;
        }
        // 1 / sigmoid(y) = 1 + e^-y
        const Vector<S> e = (-y.array()).exp();
        G = 1 + e.array();
        G1 = -e;
        G2 = e;
    }

    template <typename S>
    void TimeNetwork<S>::encode(const Matrix<S>& x, bool tangents, Encoder& e) const
    {
        const Eigen::Index m = architecture_.frequencies, B = x.cols();
        const Eigen::Index K = tangents ? x.rows() : 0;
        constexpr S kTwoPi = static_cast<S>(6.283185307179586);
        const Matrix<S> arg = kTwoPi * (fourier_ * x);
        const std::size_t L = architecture_.blocks;
        e.h.resize(L + 1);
        e.pa.resize(L);
        e.a.resize(L);
        Dual<S>& phi = e.h[0];
        phi.resize(2 * m, B, K);
        phi.value.topRows(m) = arg.array().sin();
        phi.value.bottomRows(m) = arg.array().cos();
        for (Eigen::Index k = 0; k < K; ++k)
        {
            const Vector<S> rate = kTwoPi * fourier_.col(k);
            phi.tangent(k).topRows(m) = phi.value.bottomRows(m).array().colwise() * rate.array();
            phi.tangent(k).bottomRows(m) = -(phi.value.topRows(m).array().colwise() * rate.array());
        }
        denseForward(view(wu_), view(bu_).col(0), phi, e.pu);
        tanhForward(e.pu, e.U);
        denseForward(view(wv_), view(bv_).col(0), phi, e.pv);
        tanhForward(e.pv, e.V);
        for (std::size_t l = 0; l < L; ++l)
        {
            denseForward(view(blockW_[l]), view(blockB_[l]).col(0), e.h[l], e.pa[l]);
            tanhForward(e.pa[l], e.a[l]);
            gateForward(e.a[l], e.U, e.V, e.h[l], e.h[l + 1]);
        }
    }

    template <typename S>
    void TimeNetwork<S>::forward(const Matrix<S>& xs, const Matrix<S>& xg, Workspace& w, Vector<S>& T,
                                 Matrix<S>* gs, Matrix<S>* gg) const
    {
        const Eigen::Index d = architecture_.dimension, B = xs.cols();
        if (xs.rows() != d || xg.rows() != d || xg.cols() != B)
            throw ArgumentError("network: inputs must be " + std::to_string(d) + " x B with equal B");
        const bool grads = gs || gg;
        encode(xs, grads, w.s);
        encode(xg, grads, w.g);
        if (prior_)
        {
            if (!w.prior)
                w.prior = std::make_unique<Workspace>();
            prior_->forward(xs, xg, *w.prior, w.priorT, grads ? &w.priorGs : nullptr,
                            grads ? &w.priorGg : nullptr);
            base(xs, xg, &w.priorT, &w.priorGs, &w.priorGg, grads, w);
        }
        else
            base(xs, xg, nullptr, nullptr, nullptr, grads, w);
        combine(w.s.h.back(), w.g.h.back(), w, T, gs, gg);
    }

    template <typename S>
    void TimeNetwork<S>::forwardAgainst(const Workspace& encoded, bool start, const Matrix<S>& x,
                                        Workspace& w, Vector<S>& T) const
    {
        // T is symmetric, so the kept end can always play the start.
        const Encoder& kept = start ? encoded.s : encoded.g;
        if (x.rows() != architecture_.dimension || x.cols() != kept.h.back().batch())
            throw ArgumentError("network: shifted points do not match the encoded batch");
        encode(x, false, w.g);
        w.kept.value = kept.h.back().value;
        w.kept.tangents.resize(w.kept.value.rows(), 0);
        const Matrix<S> keptX = start ? encoded.xs : encoded.xg;
        if (prior_)
        {
            if (!w.prior)
                w.prior = std::make_unique<Workspace>();
            prior_->forwardAgainst(*encoded.prior, start, x, *w.prior, w.priorT);
            base(keptX, x, &w.priorT, nullptr, nullptr, false, w);
        }
        else
            base(keptX, x, nullptr, nullptr, nullptr, false, w);
        combine(w.kept, w.g.h.back(), w, T, nullptr, nullptr);
    }

    template <typename S>
    void TimeNetwork<S>::base(const Matrix<S>& xs, const Matrix<S>& xg, const Vector<S>* priorT,
                              const Matrix<S>* priorGs, const Matrix<S>* priorGg, bool grads,
                              Workspace& w) const
    {
        const Eigen::Index d = architecture_.dimension, B = xs.cols();
        w.xs = xs;
        w.xg = xg;
        if (grads)
            w.Ddot.resize(2 * d, B);
        if (priorT)
        {
            w.D = *priorT;
            if (grads)
            {
                w.Ddot.topRows(d) = *priorGs;
                w.Ddot.bottomRows(d) = *priorGg;
            }
            return;
        }
        const Matrix<S> diff = xs - xg;
        const S eps2 = static_cast<S>(architecture_.epsilon * architecture_.epsilon);
        w.D = (diff.colwise().squaredNorm().array() + eps2).sqrt().transpose();
        if (!grads)
            return;
        w.Ddot.topRows(d) = diff.array().rowwise() / w.D.transpose().array();
        w.Ddot.bottomRows(d) = -w.Ddot.topRows(d);
    }

    template <typename S>
    void TimeNetwork<S>::combine(const Dual<S>& es, const Dual<S>& eg, Workspace& w, Vector<S>& T,
                                 Matrix<S>* gs, Matrix<S>* gg) const
    {
        const Eigen::Index d = architecture_.dimension, B = es.batch(), W = architecture_.width();
        const bool grads = gs || gg;
        const Eigen::Index K = grads ? 2 * d : 0;
        const Matrix<S> delta = es.value - eg.value;
        w.c.resize(2 * W, B, K);
        w.c.value.topRows(W) = es.value.cwiseProduct(eg.value);
        w.c.value.bottomRows(W) = delta.array().square();
        for (Eigen::Index k = 0; k < d && grads; ++k)
        {
            w.c.tangent(k).topRows(W) = es.tangent(k).cwiseProduct(eg.value);
            w.c.tangent(k).bottomRows(W) = 2 * delta.cwiseProduct(es.tangent(k));
            w.c.tangent(d + k).topRows(W) = es.value.cwiseProduct(eg.tangent(k));
            w.c.tangent(d + k).bottomRows(W) = -2 * delta.cwiseProduct(eg.tangent(k));
        }
        const Eigen::Index H = architecture_.headWidth;
        w.pre1.resize(H, B, K);
        denseForward(view(h1w_), view(h1b_).col(0), w.c, w.pre1);
        tanhForward(w.pre1, w.h1);
        w.y.resize(1, B, K);
        denseForward(view(h2w_), view(h2b_).col(0), w.h1, w.y);

        Vector<S> G, G1, G2;
        outputFactor(w.y.value.row(0).transpose(), G, G1, G2);
        T = w.D.array() * G.array();
        if (!grads)
            return;
        Matrix<S> g(2 * d, B);
        for (Eigen::Index k = 0; k < 2 * d; ++k)
            g.row(k) = (w.Ddot.row(k).array().transpose() * G.array() +
                        w.D.array() * G1.array() * w.y.tangent(k).row(0).transpose().array())
                           .transpose();
        if (gs)
            *gs = g.topRows(d);
        if (gg)
            *gg = g.bottomRows(d);
    }

    template <typename S>
    void TimeNetwork<S>::encodeBackward(Encoder& e, Dual<S>& de, Workspace& w, Vector<S>& grad) const
    {
        const Eigen::Index W = architecture_.width(), B = de.batch(), K = de.directions();
        w.dU.setZero(W, B, K);
        w.dV.setZero(W, B, K);
        // dh: the adjoint of h[l+1], then h[l]'s (the residual passes it on, the block's input adds to it)
        Dual<S>& dh = de;
        for (std::size_t l = architecture_.blocks; l-- > 0;)
        {
            gateBackward(e.a[l], e.U, e.V, dh, w.da, w.dU, w.dV);
            tanhBackward(e.pa[l], e.a[l], w.da, w.dpa);
            denseBackward(view(blockW_[l]), e.h[l], w.dpa, view(grad, blockW_[l]),
                          view(grad, blockB_[l]).col(0), l > 0 ? &dh : nullptr);
        }
        tanhBackward(e.pu, e.U, w.dU, w.dpa);
        denseBackward(view(wu_), e.h[0], w.dpa, view(grad, wu_), view(grad, bu_).col(0),
                      static_cast<Dual<S>*>(nullptr));
        tanhBackward(e.pv, e.V, w.dV, w.dpa);
        denseBackward(view(wv_), e.h[0], w.dpa, view(grad, wv_), view(grad, bv_).col(0),
                      static_cast<Dual<S>*>(nullptr));
    }

    template <typename S>
    void TimeNetwork<S>::backward(const Vector<S>& dT, const Matrix<S>& dgs, const Matrix<S>& dgg,
                                  Workspace& w, Vector<S>& grad) const
    {
        const Eigen::Index d = architecture_.dimension, B = dT.size(), W = architecture_.width();
        if (grad.size() != parameters_.size())
            grad.setZero(parameters_.size());
        Matrix<S> dTdot(2 * d, B);
        dTdot.topRows(d) = dgs;
        dTdot.bottomRows(d) = dgg;
        // T = D G(y); T'_k = D'_k G + D G' y'_k.
        Vector<S> G, G1, G2;
        outputFactor(w.y.value.row(0).transpose(), G, G1, G2);
        Vector<S> dy = dT.array() * w.D.array() * G1.array();
        w.dy.resize(1, B, 2 * d);
        for (Eigen::Index k = 0; k < 2 * d; ++k)
        {
            const auto tk = dTdot.row(k).transpose().array();
            dy.array() += tk * (w.Ddot.row(k).transpose().array() * G1.array() +
                                w.D.array() * G2.array() * w.y.tangent(k).row(0).transpose().array());
            w.dy.tangent(k).row(0) = (tk * w.D.array() * G1.array()).transpose();
        }
        w.dy.value.row(0) = dy.transpose();
        w.dh1.setZero(architecture_.headWidth, B, 2 * d);
        w.dc.setZero(2 * W, B, 2 * d);
        denseBackward(view(h2w_), w.h1, w.dy, view(grad, h2w_), view(grad, h2b_).col(0), &w.dh1);
        tanhBackward(w.pre1, w.h1, w.dh1, w.dpre1);
        denseBackward(view(h1w_), w.c, w.dpre1, view(grad, h1w_), view(grad, h1b_).col(0), &w.dc);

        // The symmetric combination c = [e_s * e_g, (e_s - e_g)^2] with start and goal tangent blocks.
        const Dual<S>& es = w.s.h.back();
        const Dual<S>& eg = w.g.h.back();
        const Matrix<S> delta = es.value - eg.value;
        const auto c1 = w.dc.value.topRows(W), c2 = w.dc.value.bottomRows(W);
        w.des.resize(W, B, d);
        w.deg.resize(W, B, d);
        w.des.value = c1.cwiseProduct(eg.value) + 2 * delta.cwiseProduct(c2);
        w.deg.value = c1.cwiseProduct(es.value) - 2 * delta.cwiseProduct(c2);
        for (Eigen::Index k = 0; k < d; ++k)
        {
            const auto s1 = w.dc.tangent(k).topRows(W), s2 = w.dc.tangent(k).bottomRows(W);
            const auto g1 = w.dc.tangent(d + k).topRows(W), g2 = w.dc.tangent(d + k).bottomRows(W);
            w.des.value += 2 * s2.cwiseProduct(es.tangent(k)) + g1.cwiseProduct(eg.tangent(k)) -
                           2 * g2.cwiseProduct(eg.tangent(k));
            w.deg.value += s1.cwiseProduct(es.tangent(k)) - 2 * s2.cwiseProduct(es.tangent(k)) +
                           2 * g2.cwiseProduct(eg.tangent(k));
            w.des.tangent(k) = s1.cwiseProduct(eg.value) + 2 * s2.cwiseProduct(delta);
            w.deg.tangent(k) = g1.cwiseProduct(es.value) - 2 * g2.cwiseProduct(delta);
        }
        encodeBackward(w.s, w.des, w, grad);
        encodeBackward(w.g, w.deg, w, grad);
    }

    template class TimeNetwork<float>;
    template class TimeNetwork<double>;
}  // namespace ompl_hnt::nn
