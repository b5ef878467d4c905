#pragma once

#include <memory>

#include "ompl_hnt/roadmap/PairDataset.h"
#include "ompl_hnt/roadmap/SphereRoadmap.h"

namespace ompl_hnt
{
    class Progress;

    /** \brief How roadmap nodes are picked for pairs: all alike (most pairs then lie in the many small
        spheres along walls), in proportion to their sphere's volume r^d (pairs spread evenly over free space,
        few near walls), or an even mixture of the two. */
    enum class NodeWeighting
    {
        Uniform,
        Volume,
        Mixed
    };

    struct PairOptions
    {
        /// T is a function of 2d coordinates: between sparse pairs it ripples (experiments/: field_dense)
        std::size_t pairs = 200000;
        double nearShare = 0.3;      ///< share of pairs whose goal node is among the start node's nearest
        std::size_t nearNodes = 32;  ///< "nearest" = this many closest nodes in graph time
        std::size_t sources = 512;   ///< start nodes (one Dijkstra each); pairs cycle over them
        /// How pairs' nodes are drawn: mixed (half uniform, half by sphere volume) covers the open rooms
        /// without leaving the walls (experiments/: field_updates)
        NodeWeighting weighting = NodeWeighting::Mixed;
        /// Share of pairs whose two ends are uniform free states (as `eval` and the planners draw them)
        /// joined to the roadmap for their bounds: node-drawn ends crowd the many small spheres along walls
        /// and leave the open rooms, where few big spheres lie, almost unconstrained.
        double freeShare = 0.2;
        double lowerSlack = 1.0;  ///< T_lb = max(|q_s - q_g|, d_G / stretch - slack (t_s + t_g))
        /// Graph routes run longer than geodesics, so d_G is divided by this for the lower bound to hold
        /// (1: the paper's bound; docs/RESULTS.md, "Costs", roadmap)
        double lowerStretch = 1.2;
        std::uint64_t seed = 1;
        /// Nodes where the pairs are wanted most (a repair: SphereRoadmap::editedNodes()), and the share of
        /// the start nodes (sources) drawn among them, in [0, 1]; 0 or no nodes: none
        std::vector<std::uint32_t> focusNodes;
        double focusShare = 0;
    };

    /** \brief Roadmap travel-time bounds of one pair. */
    struct PairBounds
    {
        double upper;  ///< a real path's time: q_s -> n_s -> graph -> n_g -> q_g; +inf without a route
        double lower;  ///< the paper's weak bound, never below the straight-line distance
    };

    /** \brief Training pairs from a SphereRoadmap: pick a start node and a goal node of its component
        (near or far), perturb each uniformly inside its own free sphere, and bound the travel time with the
        roadmap: T_ub = t(q_s -> n_s) + d_G(n_s, n_g) + t(n_g -> q_g) and T_lb = max(|q_s - q_g|,
        d_G - t(q_s -> n_s) - t(n_g -> q_g)). PairOptions::freeShare of the pairs have both ends uniform in
        free space instead (in the roadmap's spheres where free space is too rare a draw: freeEnds()), joined
        to the roadmap by straight segments. S* and grad S* come with both ends.
        Parallel (OpenMP), and the same seed gives the same pairs on any number of threads. */
    class PairGenerator
    {
      public:
        explicit PairGenerator(std::shared_ptr<const SphereRoadmap> roadmap);

        /** \brief How generate() draws the ends of its free pairs. */
        struct FreeEnds
        {
            /// d_min, as the planners and `eval` see free states, unless no uniform draw is that far from
            /// contact (an arm whose links pass close to each other), then any free state
            double clearance = 0;
            double freeShare = 0;  ///< free share of the bounds, estimated from 20,000 uniform draws
            /// Uniform in the roadmap's spheres instead of uniform in free space: the free space is so small
            /// a share of the bounds that uniform ends would take over 10 million draws
            bool insideSpheres = false;
        };

        /** \brief How generate(\e options) draws its 2 x freeShare x pairs free ends. */
        FreeEnds freeEnds(const PairOptions& options) const;

        /** \brief Throws ArgumentError for 0 pairs or shares outside [0, 1]. */
        PairDataset generate(const PairOptions& options, Progress* progress = nullptr) const;

        /** \brief NTFields' "distance-uniform" pairs, for comparison (training uses generate() in every
            mode, so the ablations differ in their losses alone): a free start (three in four of them
            where S* < 1, near obstacles), a goal at a uniform distance up to \e maxDistanceRelative times
            the longest side along a uniform direction; bounds from joining both ends to the roadmap. */
        PairDataset distanceUniform(std::size_t pairs, std::uint64_t seed, double maxDistanceRelative = 0.5,
                                    Progress* progress = nullptr) const;

        /** \brief Bounds for any two free states, joined to the roadmap by straight free segments; the
            lower bound as \e options says. */
        PairBounds bounds(const Eigen::VectorXd& start, const Eigen::VectorXd& goal,
                          const PairOptions& options = {}) const;

      private:
        std::shared_ptr<const SphereRoadmap> roadmap_;
    };
}  // namespace ompl_hnt
