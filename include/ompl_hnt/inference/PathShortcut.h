#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace ompl_hnt
{
    /** \brief Whether the straight motion a -> b is valid. */
    using MotionValidity = std::function<bool(const Eigen::VectorXd&, const Eigen::VectorXd&)>;
    /** \brief The cost of the straight motion a -> b in the problem's objective. */
    using MotionCostFunction = std::function<double(const Eigen::VectorXd&, const Eigen::VectorXd&)>;

    /** \brief The window FieldInference shortcuts its reached paths with (relaxed ones, dense and nearly
        optimal, by passes of window 2). */
    constexpr std::size_t kShortcutWindow = 48;

    /** \brief The one path simplifier: greedy, from each kept state straight on to the farthest of the next
        \e window states whose straight motion is \e valid and costs no more than the path between (up to
        1e-12 of the cost so far); \e cost null: length, which a straight motion never raises. The ends
        stay; every motion of the result is valid where the input's were; its cost never exceeds the
        input's. A motion is checked for cost before validity, so a costlier one is never validated. */
    std::vector<Eigen::VectorXd> shortcutPath(const std::vector<Eigen::VectorXd>& path,
                                              const MotionValidity& valid, const MotionCostFunction& cost,
                                              std::size_t window = std::numeric_limits<std::size_t>::max());
}  // namespace ompl_hnt
