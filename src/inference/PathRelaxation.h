#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <vector>

namespace ompl_hnt
{
    /** \brief How far relaxPath() moves states and how long it tries. Lengths are in world units. */
    struct RelaxationOptions
    {
        double spacing = 0;       ///< longest segment before the relaxation (longer ones are split)
        double step = 0;          ///< first move of each state; halved after a move that did not pay
        std::size_t sweeps = 40;  ///< passes over the path at most
        double tolerance = 0.01;  ///< stop when a pass lowers the cost by less than this fraction
        std::uint64_t seed = 1;
    };

    /** \brief Lowers the cost of a valid path under an objective other than length (an elastic band in the
        objective's own cost): the path is split into segments of at most \e spacing, then each inner state
        in turn tries small moves (toward the middle of its neighbours, and both ways along a random
        direction across the path) and keeps the one that lowers the cost of its two motions, both motions
        valid. A state whose moves stop paying takes smaller ones until they are below a sixteenth of the
        first. The result keeps every split state (shortcutPath() drops the redundant ones). The ends never
        move; every motion of the result is valid; its cost never exceeds the input's
        (up to the cost function's own integration error on the split segments).
        \e stop() is polled between states. */
    std::vector<Eigen::VectorXd> relaxPath(
        std::vector<Eigen::VectorXd> path,
        const std::function<bool(const Eigen::VectorXd&, const Eigen::VectorXd&)>& valid,
        const std::function<double(const Eigen::VectorXd&, const Eigen::VectorXd&)>& cost,
        const RelaxationOptions& options, const std::function<bool()>& stop);
}  // namespace ompl_hnt
