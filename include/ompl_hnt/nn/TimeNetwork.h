#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "ompl_hnt/nn/Dual.h"

namespace ompl_hnt::nn
{
    /** \brief How the head's y becomes T from D = sqrt(|x_s - x_g|^2 + eps^2). */
    enum class OutputForm : std::uint32_t
    {
        InverseSigmoid =
            0,           ///< T = D / sigmoid(y) >= D (NTFields); T = D only as y -> inf, where gradients die
        Exponential = 1  ///< T = D exp(y): log-space, no saturation anywhere (T may dip below D)
    };

    /** \brief Shape of the time network. */
    struct Architecture
    {
        OutputForm output = OutputForm::InverseSigmoid;
        std::uint32_t dimension = 2;     ///< configuration-space dimension d
        std::uint32_t frequencies = 64;  ///< random Fourier features per endpoint (width = 2 x this)
        /// Gated residual blocks of the encoder. Each costs about a third of a step, and more steps of one
        /// block beat fewer of three in the same time (docs/RESULTS.md, experiments/: field_blocks)
        std::uint32_t blocks = 1;
        std::uint32_t headWidth = 64;  ///< hidden width of the head
        /// Std-dev of the Fourier frequencies in normalised coordinates: larger resolves finer detail and
        /// ripples more between pairs (experiments/: field_steps)
        double fourierSigma = 1.0;
        /// If > 0, every second frequency is drawn with this std-dev instead (multi-scale features). Used
        /// only to draw the Fourier matrix, which the model file stores; not itself saved.
        double fourierSigmaLow = 0.0;
        double epsilon = 1e-4;   ///< smooths |x_s - x_g| so T is differentiable at x_s = x_g
        std::uint64_t seed = 1;  ///< initial weights and Fourier matrix

        std::uint32_t width() const { return 2 * frequencies; }
        /** \brief Weights and biases of a network of this shape (the layout of TimeNetwork::parameters()). */
        std::uint64_t parameterCount() const;
        /** \brief The most parameters a network may have (128 MB of floats): far above any useful field, far
            below what exhausts the memory. */
        static constexpr std::uint64_t kMaxParameters = std::uint64_t{1} << 25;
        /** \brief Throws ArgumentError on a shape that cannot work. */
        void check() const;
    };

    /** \brief The H-NTFields travel-time network on normalised coordinates x = (q - centre) / L:
        each endpoint goes through fixed random Fourier features and a shared encoder of PirateNet-style
        gated residual blocks (U, V gates from the features; h <- h + a U + (1 - a) V with a = tanh(W h + b));
        the embeddings combine symmetrically as [e_s * e_g, (e_s - e_g)^2], so T(a, b) = T(b, a) exactly;
        a tanh head gives y, and T = D G(y) with D = sqrt(|x_s - x_g|^2 + eps^2) (see OutputForm).
        On a prior (a frozen network, the roadmap-bounds field say) the base is the prior's time instead of
        D: T = T_prior e^y, a residual that only corrects the prior (Exponential output only).
        forward() gives T and both input gradients by forward-mode tangents; backward() takes the adjoints
        of T and of both gradients and accumulates weight gradients (second order where needed). Template
        on the scalar: float for speed, double for gradient checks. */
    template <typename S>
    class TimeNetwork
    {
      public:
        /** \brief Where a weight matrix or bias lives in the flat parameter vector. */
        struct Slot
        {
            Eigen::Index offset, rows, cols;
        };

        struct Encoder
        {
            Dual<S> pu, U, pv, V;
            std::vector<Dual<S>> h, pa, a;  // h[0]: the Fourier features; h[l + 1] = h[l] + gate l
        };

        /** \brief Buffers of one forward/backward pass, reused across steps (fresh multi-MB buffers each
            step would page-fault). One per thread. */
        struct Workspace
        {
            Encoder s, g;
            std::unique_ptr<Workspace> prior;  // the prior's pass on the same inputs (when there is one)
            Vector<S> priorT;
            Matrix<S> priorGs, priorGg;
            Matrix<S> xs, xg;  // the inputs of the last pass
            Dual<S> kept, c, pre1, h1, y;
            Vector<S> D;
            Matrix<S> Ddot;  // 2d x B
            // backward
            Dual<S> dy, dh1, dpre1, dc, des, deg, da, dpa, dU, dV;
        };

        explicit TimeNetwork(const Architecture& architecture);

        /** \brief Same architecture, weights and Fourier matrix converted to another scalar. */
        template <typename T>
        TimeNetwork<T> cast() const
        {
            std::shared_ptr<const TimeNetwork<T>> prior;
            if (prior_)
                prior = std::make_shared<const TimeNetwork<T>>(prior_->template cast<T>());
            return TimeNetwork<T>(architecture_, parameters_.template cast<T>(), fourier_.template cast<T>(),
                                  prior);
        }

        /** \brief A fresh residual network on a frozen \e prior of the same dimension (ArgumentError
            otherwise, or unless the output form is Exponential); the head starts at y = 0, T = T_prior. */
        TimeNetwork(const Architecture& architecture, std::shared_ptr<const TimeNetwork> prior);

        TimeNetwork(const Architecture& architecture, Vector<S> parameters, Matrix<S> fourier,
                    std::shared_ptr<const TimeNetwork> prior = nullptr);

        const Architecture& architecture() const { return architecture_; }
        /** \brief The frozen network this one corrects, or null. */
        const std::shared_ptr<const TimeNetwork>& prior() const { return prior_; }
        Vector<S>& parameters() { return parameters_; }
        const Vector<S>& parameters() const { return parameters_; }
        /** \brief Fixed Fourier frequencies, frequencies x d. */
        const Matrix<S>& fourier() const { return fourier_; }
        /** \brief True for entries of the parameter vector that are weights (decayed), false for biases. */
        const std::vector<bool>& decayMask() const { return decay_; }

        /** \brief T (B) for pairs in the columns of xs, xg (d x B); when \e gs / \e gg are given, also
            grad_xs T and grad_xg T (d x B), which equal the gradients in world coordinates. */
        void forward(const Matrix<S>& xs, const Matrix<S>& xg, Workspace& w, Vector<S>& T,
                     Matrix<S>* gs = nullptr, Matrix<S>* gg = nullptr) const;

        /** \brief T with one end of an earlier forward() on \e encoded kept (the start when \e start,
            else the goal) and the other moved to \e x, values only: the TD targets, without encoding the
            kept end again. */
        void forwardAgainst(const Workspace& encoded, bool start, const Matrix<S>& x, Workspace& w,
                            Vector<S>& T) const;

        /** \brief After forward() with gradients on the same workspace: accumulates into \e grad (size of
            parameters()) the gradient of a loss whose adjoints are dT, dgs, dgg. */
        void backward(const Vector<S>& dT, const Matrix<S>& dgs, const Matrix<S>& dgg, Workspace& w,
                      Vector<S>& grad) const;

      private:
        using MapM = Eigen::Map<Matrix<S>>;
        using MapCM = Eigen::Map<const Matrix<S>>;

        void layout();
        void initialise();
        void checkPrior() const;
        MapCM view(const Slot& s) const { return MapCM(parameters_.data() + s.offset, s.rows, s.cols); }
        static MapM view(Vector<S>& v, const Slot& s) { return MapM(v.data() + s.offset, s.rows, s.cols); }
        /** \brief The base of T and its input gradients (2d x B) into w.D, w.Ddot: D, or the prior's time
            (\e priorT, \e priorGs, \e priorGg, when not null). */
        void base(const Matrix<S>& xs, const Matrix<S>& xg, const Vector<S>* priorT, const Matrix<S>* priorGs,
                  const Matrix<S>* priorGg, bool grads, Workspace& w) const;
        void combine(const Dual<S>& es, const Dual<S>& eg, Workspace& w, Vector<S>& T, Matrix<S>* gs,
                     Matrix<S>* gg) const;
        void outputFactor(const Vector<S>& y, Vector<S>& G, Vector<S>& G1, Vector<S>& G2) const;
        void encode(const Matrix<S>& x, bool tangents, Encoder& e) const;
        void encodeBackward(Encoder& e, Dual<S>& de, Workspace& w, Vector<S>& grad) const;

        Architecture architecture_;
        Vector<S> parameters_;
        Matrix<S> fourier_;
        std::vector<bool> decay_;
        std::shared_ptr<const TimeNetwork> prior_;
        Slot wu_, bu_, wv_, bv_, h1w_, h1b_, h2w_, h2b_;
        std::vector<Slot> blockW_, blockB_;
    };

    extern template class TimeNetwork<float>;
    extern template class TimeNetwork<double>;
}  // namespace ompl_hnt::nn
