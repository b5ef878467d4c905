#pragma once

#include <Eigen/Core>
#include <string>

namespace ompl_hnt
{
    /** \brief Training pairs for the time field, one column (or entry) per pair, float32 as the network
        trains: start and goal states, S* and grad S* at both ends, and roadmap travel-time bounds
        (upper = +inf and lower = straight-line distance where a pair has no roadmap route). */
    struct PairDataset
    {
        Eigen::MatrixXf start, goal;                  ///< d x N
        Eigen::VectorXf speedStart, speedGoal;        ///< N
        Eigen::MatrixXf gradientStart, gradientGoal;  ///< d x N
        Eigen::VectorXf upper, lower;                 ///< N

        std::size_t size() const { return static_cast<std::size_t>(start.cols()); }
        std::size_t dimension() const { return static_cast<std::size_t>(start.rows()); }

        /** \brief Allocates for \e n pairs in dimension \e d. */
        void resize(std::size_t d, std::size_t n);

        /** \brief Throws ArgumentError unless all arrays agree in size and hold finite values (upper may be
            +inf), with lower <= upper. */
        void check() const;

        /** \brief Versioned binary file with checksum, written atomically; throws FileError. */
        void save(const std::string& path) const;
        /** \brief Throws FileError on a truncated, corrupt, foreign or other-version file. */
        static PairDataset load(const std::string& path);
    };
}  // namespace ompl_hnt
