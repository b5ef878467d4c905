#pragma once

#include <cmath>

#include <string>

#include "ompl_hnt/nn/TimeNetwork.h"

namespace ompl_hnt
{
    /** \brief Which losses train the field: \c Full (all), \c Pde (Eikonal + TD + normal, the
        TD-NTFields-like ablation), \c Roadmap (bounds only) and \c Eikonal (NTFields-like). The causality
        weight applies in every mode. */
    enum class TrainingMode
    {
        Full,
        Pde,
        Roadmap,
        Eikonal
    };

    /** \brief "full", "pde", "roadmap", "eikonal"; parseTrainingMode throws ArgumentError on anything else.
     */
    std::string toString(TrainingMode mode);
    TrainingMode parseTrainingMode(const std::string& name);

    /** \brief Loss weights (the paper's lambdas) and the TD step, all in normalised units. */
    struct LossWeights
    {
        double eikonal = 1.0;
        double td = 1.0;
        double normal = 0.1;
        /// Weight of the roadmap's travel-time bounds: they carry the field's long-range structure
        /// (experiments/: field_bounds, field_dense)
        double roadmap = 10.0;
        double causality = 1.0;  ///< L_C = exp(-causality T)
        double tdStep = 0.02;    ///< TD step, capped at half the pair's distance
        /// Eikonal term with x = S* |grad T|: the paper's (sqrt(x) - 1)^2 costs a field that is twice too
        /// flat (x = 1/2) half what one twice too steep costs; sqrt(x) + 1/sqrt(x) - 2 costs both alike.
        bool symmetricEikonal = false;

        /// The TD step's time: false divides its length by S* at its start, which overstates a step that
        /// leaves a wall (S* grows along it) and understates one toward a wall; true takes S* linear along
        /// the step (S* + speedSlope n . step, clipped to [speedMin, 1]) and integrates 1 / S* exactly.
        bool linearTdSpeed = false;
        double speedSlope = 0;  ///< |grad S*| where S* is between its clips, 1 / d_max in normalised units
        double speedMin = 0;    ///< S*'s lower clip, d_min / d_max

        /** \brief Throws ArgumentError on a negative or non-finite weight, a TD step that is not > 0, a speed
            slope or minimum out of range, or a linear TD speed without a slope. */
        void check() const;
    };

    /** \brief Time to travel \e distance while the speed changes linearly from \e from to \e to (both > 0):
        distance ln(to / from) / (to - from), distance / from when they are (nearly) equal. */
    template <typename S>
    S linearSpeedTime(S distance, S from, S to)
    {
        const S change = to - from;
        if (std::abs(change) <= S(1e-6) * from)
            return distance / from;
        return distance * std::log(to / from) / change;
    }

    /** \brief One mini-batch in normalised coordinates (x = (q - centre) / L, times / L). */
    template <typename S>
    struct LossBatch
    {
        nn::Matrix<S> xs, xg;            ///< d x B
        nn::Vector<S> speedS, speedG;    ///< S* at the ends
        nn::Matrix<S> normalS, normalG;  ///< grad S* / |grad S*| (zero columns where grad S* = 0)
        nn::Vector<S> upper, lower;      ///< roadmap bounds (upper may be +inf)
    };

    /** \brief Batch means of the terms (before weighting) and the weighted total. */
    struct LossTerms
    {
        double total = 0, eikonal = 0, td = 0, normal = 0, roadmap = 0;
    };

    /** \brief Scratch space of one loss evaluation (one per thread). */
    template <typename S>
    struct LossWorkspace
    {
        typename nn::TimeNetwork<S>::Workspace main, shifted;
    };

    /** \brief The H-NTFields losses (paper eqs. 5-10) for one batch; when \e grad is given, accumulates
        the gradient of total * scale (use scale = B_part / B_total when a batch is split over threads).
        - Eikonal: (sqrt(S* |grad T|) - 1)^2 at both ends (or the symmetric form, see LossWeights)
        - TD: [T - dt / S*(x_g) - T(x_s, x_g + u* dt)]^2 + the start term, u* = -grad T / |grad T|,
          the shifted value a fixed target
        - normal: (1 - S*) |S* grad T + n|^2 where grad S* != 0
        - roadmap: max(0, T - T_ub) + max(0, T_lb - T)
        - total: mean of (weighted sum) x exp(-lambda_C T), the causality weight not differentiated. */
    template <typename S>
    LossTerms evaluateLoss(const nn::TimeNetwork<S>& net, const LossBatch<S>& batch, TrainingMode mode,
                           const LossWeights& weights, LossWorkspace<S>& work, nn::Vector<S>* grad,
                           double scale = 1.0);
}  // namespace ompl_hnt
