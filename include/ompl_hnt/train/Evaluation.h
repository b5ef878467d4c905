#pragma once

#include <functional>
#include <memory>

#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/nn/TimeField.h"

namespace ompl_hnt
{
    /** \brief Accuracy of a time field against fast marching on one set of pairs. */
    struct FieldAccuracy
    {
        std::size_t pairs = 0;
        double medianRelativeError = 0, p90RelativeError = 0;
        double medianSignedError = 0;   ///< median of (T - T_FMM) / T_FMM: < 0 means too short
        double directionAgreement = 0;  ///< share with cos(-grad T, -grad T_FMM) > 0.9 at the start
        /// The same share for the straight line to the goal: what a field that knows no obstacle gets.
        double straightLineAgreement = 0;
        double medianGradientRatio = 0;  ///< median S*(start) |grad T| (1 where the Eikonal equation holds)
    };

    /** \brief All pairs, and split into near (FMM geodesic < 1.5 x straight line) and far (>= 1.5 x). */
    struct FieldEvaluation
    {
        FieldAccuracy all, near, far;
    };

    /** \brief A time field under test: \e times (one per column of \e starts) and \e gradients (d x n, grad T
        at each start) toward \e goal. */
    using TimePredictor = std::function<void(const Eigen::MatrixXd& starts, const Eigen::VectorXd& goal,
                                             Eigen::VectorXd& times, Eigen::MatrixXd& gradients)>;

    class FastMarching;

    /** \brief Fast marching from each goal on \e fm's grid as a predictor (\e fm must outlive it). */
    TimePredictor fastMarchingPredictor(const FastMarching& fm);

    /** \brief evaluateField's pairs and measures for any predictor (another FMM grid, say, to see how well
        the ground truth agrees with itself). */
    FieldEvaluation evaluatePredictor(const TimePredictor& predict, const SpeedField& speed,
                                      std::size_t pairs = 200, std::size_t goals = 20,
                                      std::uint64_t seed = 7);

    /** \brief Random free pairs (clearance > d_min): \e goals goals, each with pairs / goals starts
        reachable from it, so only \e goals FMM solves are needed (default resolution). Throws
        ArgumentError when the field was made for other bounds. */
    FieldEvaluation evaluateField(const TimeField& field, const SpeedField& speed, std::size_t pairs = 200,
                                  std::size_t goals = 20, std::uint64_t seed = 7);
}  // namespace ompl_hnt
