#pragma once

#include <Eigen/Core>
#include <chrono>
#include <vector>

// Small measurements the subcommands report.
namespace ompl_hnt::cli
{
    /** \brief Seconds since \e start. */
    double secondsSince(std::chrono::steady_clock::time_point start);

    /** \brief Straight-line length of a path. */
    double pathLength(const std::vector<Eigen::VectorXd>& path);
}  // namespace ompl_hnt::cli
