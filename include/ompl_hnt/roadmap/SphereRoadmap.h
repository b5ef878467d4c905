#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ompl_hnt/field/SpeedField.h"
#include "ompl_hnt/roadmap/SphereIndex.h"

namespace ompl_hnt
{
    class FreeStateSampler;
    class Progress;

    /** \brief How a SphereRoadmap is built. */
    struct SphereRoadmapOptions
    {
        std::size_t maxNodes = 5000;       ///< node budget
        std::size_t rejectionRun = 1000;   ///< stop after this many consecutive free samples already covered
        std::size_t neighbours = 10;       ///< straight-line connections tried to the k nearest nodes
        double minRadiusRelative = 0.001;  ///< smallest free radius accepted, times the longest side
        /// When the main phase leaves several components, this many times its draws look for narrow free
        /// states (radius below the minimum: a one-cell door) that see two nodes of different components,
        /// or two whose graph route is over bridgeDetour times as long as the way through the draw (0: off).
        /// 8: on 64room_000 (87 one-cell doors) 4, with 20 nearest nodes per draw, missed 5; 8 misses 0-1.
        double bridgeSampleFactor = 8.0;
        /// A narrow draw that shortcuts a graph route this many times longer is kept (>= 1).
        double bridgeDetour = 2.0;
        /// When a point robot's roadmap (2D or 3D: FreeSpaceComponents::cheapFor) ends with more components
        /// than its free space has pieces because a budget stopped it (maxNodes, or the bridge phase's
        /// segment checks), it is built again with twice the node budget while that joins components, up to
        /// kGrowthLimit x maxNodes and until this many seconds have gone into it (0: never grows, the pieces
        /// not computed). An arm's roadmap does not grow; the searches of joinSearchFactor share this time.
        double growSeconds = 60.0;
        static constexpr std::size_t kGrowthLimit = 16;
        /// Where several components are left that may join (componentsMayJoin(): more than the free space's
        /// pieces after growing, or, where the pieces are unknown (an arm), a budget stopped the build), each
        /// but the largest is searched for a connection to the others: RRT-Connect in the scene, one tree
        /// rooted at the component's nodes and one at every other node, for up to this many times maxNodes
        /// extensions (0: off), all searches within growSeconds. A connection's states become nodes; a
        /// component no search joins is believed separate. 200: of the UR5 and Panda roadmaps of 1,000 nodes
        /// that end split (cage, box, bookshelves; 3 seeds each, 15 roadmaps) 10 left 6 split, 200 none, in
        /// at most 2.8 s.
        double joinSearchFactor = 200.0;
        std::uint64_t seed = 1;
    };

    /** \brief The sparse sphere-packing roadmap of H-NTFields. Nodes are free states, each with a free
        radius guaranteed collision-free (Robot::freeRadius of its clearance), accepted only outside every
        earlier sphere. Edges join overlapping spheres (always free) and the k nearest nodes where the
        straight segment is free; an edge's weight is its travel time under S*, so graph distances are
        in the unit of T. Passages too narrow for the minimum radius are bridged afterwards by small nodes
        that join two components or shortcut a long detour between two nodes, and components still apart are
        searched for connections between them (SphereRoadmapOptions::joinSearchFactor). Immutable after
       build() or load(); const methods are thread-safe. */
    class SphereRoadmap
    {
      public:
        struct Edge
        {
            std::uint32_t a, b;
            double time;
        };

        /** \brief Sampling statistics of build(). */
        struct BuildStats
        {
            std::size_t samples = 0;     ///< uniform draws, valid or not
            std::size_t free = 0;        ///< of them free (not saved in the file)
            std::size_t covered = 0;     ///< free draws already inside a sphere
            std::size_t tooClose = 0;    ///< free draws whose radius was below the minimum
            bool budgetReached = false;  ///< stopped by maxNodes rather than by the rejection run
            /// Stopped at the draw budget (2 million, or 400 per node of maxNodes) before the rejection run
            /// or maxNodes: free space too small a share of the bounds to cover (not saved in the file)
            bool sampleBudgetReached = false;
            std::size_t bridgeSamples = 0;  ///< draws of the bridge phase
            std::size_t bridges = 0;        ///< narrow nodes it added (joining components or detours)
            /// The bridge phase stopped at its budget of exact segment checks (as many as the main phase's
            /// draws) before its draws ran out: a fragmented scene (not saved in the file)
            bool bridgeBudgetReached = false;
            /// Builds with a doubled node budget after the first (SphereRoadmapOptions::growSeconds; not
            /// saved)
            std::size_t growthRounds = 0;
            /// Several components were left while doublings still joined some: the growth limit or its time
            /// stopped it, and they may be merely unjoined, not separate (not saved in the file)
            bool growthBudgetReached = false;
            /// The free space's pieces (FreeSpaceComponents) where the build needed them to grow: a point
            /// robot's roadmap stopped by a budget in several components; else -1 (not saved in the file)
            int freeSpacePieces = -1;
            std::size_t joinSearches = 0;  ///< components searched for a connection (not saved in the file)
            std::size_t joins = 0;         ///< searches that found one (not saved in the file)
            std::size_t joinNodes = 0;     ///< nodes the connections added (not saved in the file)
            /// growSeconds ran out before every component was searched (not saved in the file)
            bool joinBudgetReached = false;
            std::size_t keptNodes = 0;  ///< repair(): nodes kept from the old roadmap (not saved in the file)
            std::size_t droppedNodes = 0;  ///< repair(): its nodes the edit made too narrow (not saved)
            std::size_t resizedNodes = 0;  ///< repair(): kept nodes whose sphere the edit changed (not saved)
            std::size_t repackedNodes = 0;  ///< repair(): new nodes where the edit is (not saved in the file)
            std::size_t keptEdges = 0;      ///< repair(): its edges between kept nodes still free (not saved)
            std::size_t droppedEdges = 0;   ///< repair(): its edges dropped (not saved in the file)
            double seconds = 0;
        };

        /** \brief Throws ArgumentError on a node budget of 0 or a scene with no free space. \e progress,
            if given, counts accepted nodes against the budget. */
        static std::shared_ptr<const SphereRoadmap> build(std::shared_ptr<const SpeedField> field,
                                                          const SphereRoadmapOptions& options = {},
                                                          Progress* progress = nullptr);

        /** \brief The roadmap \e old, built in another scene of the same dimension and bounds, repaired for
            \e field's scene (an edit: obstacles added, removed or moved): each node's sphere is taken again
            from its clearance there and the node kept while it is free and as wide as the minimum radius (a
            bridge's small node while it is free); the edges between kept nodes stay where the new scene's
            check passes them, their times under the new speed; then the free space not covered (where nodes
            were dropped, or an obstacle was removed) is packed and connected as build() does, with as many
            new nodes as were dropped, a tenth of \e options.maxNodes, or up to it, whichever is most, and
            bridged and searched as build() does (no growth). stats() counts what was kept and dropped.
            Throws ArgumentError for another dimension or other bounds. */
        static std::shared_ptr<const SphereRoadmap> repair(const SphereRoadmap& old,
                                                           std::shared_ptr<const SpeedField> field,
                                                           const SphereRoadmapOptions& options = {},
                                                           Progress* progress = nullptr);

        /** \brief Reads a file written by save(). Throws FileError when it is truncated, corrupt, of another
            version, or made for another scene: dimension, bounds or speed parameters differ, or, unless
            \e allowOtherScene, the scene's fingerprint (obstacles, robot) that the file records. */
        static std::shared_ptr<const SphereRoadmap> load(const std::string& path,
                                                         std::shared_ptr<const SpeedField> field,
                                                         bool allowOtherScene = false);

        /** \brief Writes atomically; throws FileError. */
        void save(const std::string& path) const;

        std::size_t size() const { return static_cast<std::size_t>(radii_.size()); }
        std::size_t dimension() const { return static_cast<std::size_t>(centers_.rows()); }
        const SpeedField& field() const { return *field_; }
        const std::shared_ptr<const SpeedField>& fieldPtr() const { return field_; }
        /** \brief Node centres, one column each. */
        const Eigen::MatrixXd& centers() const { return centers_; }
        const Eigen::VectorXd& radii() const { return radii_; }
        const std::vector<Edge>& edges() const { return edges_; }
        /** \brief Component id of every node (0 .. componentCount()-1). */
        const std::vector<int>& components() const { return components_; }
        int componentCount() const { return componentCount_; }
        /** \brief Whether the components may be merely unjoined: more of them than the free space has pieces,
            or, where its pieces are unknown, a budget stopped the build. False for one component and where
            they are believed truly separate (as many as the free space's pieces, or the free space covered
            without a connection). */
        bool componentsMayJoin() const;
        const BuildStats& stats() const { return stats_; }
        /** \brief repair(): the nodes where the edit is, new ones and kept ones it resized (the pairs of a
           repair are drawn near them); empty for build() and a loaded roadmap. */
        const std::vector<std::uint32_t>& editedNodes() const { return editedNodes_; }
        const SphereIndex& index() const { return index_; }

        /** \brief Neighbours of node i with edge times (symmetric). */
        const std::vector<std::pair<std::uint32_t, double>>& neighbours(std::uint32_t i) const
        {
            return adjacency_[i];
        }

        /** \brief Travel times over the graph from node \e source to every node (+inf when unreachable),
            Dijkstra with Boost.Graph. */
        std::vector<double> shortestTimes(std::uint32_t source) const;

        /** \brief The node reached from \e q by the quickest straight free segment among its containing
            spheres, or else among the 16 nearest nodes (then the next 16, up to 64, while none is
            reachable); the segment's travel time in \e time. Nothing when no node is reachable that way. */
        std::optional<std::uint32_t> join(const Eigen::Ref<const Eigen::VectorXd>& q,
                                          double* time = nullptr) const;

        /** \brief The node a route enters or leaves the roadmap by at \e q: the quickest centre of a sphere
            holding \e q (as join()), else the nearest of the 64 nearest nodes whose straight segment from
            \e q is free (checked, not timed: a planner shortens what follows anyway). Nothing when none is.
         */
        std::optional<std::uint32_t> entry(const Eigen::Ref<const Eigen::VectorXd>& q) const;

        /** \brief The quickest roadmap route from \e start to \e goal as node indices, both ends joined to
            it by straight free segments (see entry()). Throws ArgumentError naming the end that reaches no
            node ("outside every component"), or when start and goal lie in different components. */
        std::vector<std::uint32_t> route(const Eigen::Ref<const Eigen::VectorXd>& start,
                                         const Eigen::Ref<const Eigen::VectorXd>& goal) const;

        /** \brief A copy of this roadmap with \e path added, a path a planner found (a sampling fallback's):
            its states as nodes, each joined to the node entry() finds for it, and its segments as edges where
            the scene's motion check passes them too. So the next query there has a route, and components the
            path crosses are joined. Throws ArgumentError for a state of another dimension or not free. */
        std::shared_ptr<const SphereRoadmap> withPath(const std::vector<Eigen::VectorXd>& path) const;

        /** \brief A hash of the nodes (centres, radii) and edges: which roadmap this is. A model file records
            the fingerprint of the roadmap saved beside it. */
        std::uint64_t fingerprint() const;

        /** \brief True when the roadmap was built in \e scene (Scene::fingerprint()) or its file does not say
            (format 2 and older). */
        bool fitsScene(const Scene& scene) const;

        /** \brief An estimate of the share of the free space inside some sphere. */
        struct Coverage
        {
            double fraction = 0;    ///< free draws inside a sphere, of all free draws (0 when none was free)
            std::size_t free = 0;   ///< free draws the estimate is from
            std::size_t draws = 0;  ///< uniform draws made, free or not
        };

        /** \brief Draws allowed per free state asked for: where the free space is below 1 % of the bounds the
            estimate is made from fewer free states than asked for. */
        static constexpr std::size_t kCoverageDrawsPerSample = 100;

        /** \brief Share of \e samples uniform free states that fall inside some sphere, from at most
            kCoverageDrawsPerSample x \e samples uniform draws. */
        Coverage coverage(std::size_t samples = 10000, std::uint64_t seed = 12345) const;

      private:
        SphereRoadmap(std::shared_ptr<const SpeedField> field, Eigen::MatrixXd centers,
                      Eigen::VectorXd radii);
        /** The free space's pieces where a budget stopped a build that left several components and they are
            cheap to count (FreeSpaceComponents::cheapFor), so that componentsMayJoin() compares with them;
            -1 otherwise. */
        int freeSpacePiecesIfStopped() const;
        /** Whether a node budget or the bridge phase's budget, not a rejection run, ended the build. */
        bool stoppedByABudget() const;
        /** One build at options.maxNodes (build() grows it). */
        static std::shared_ptr<SphereRoadmap> buildOnce(std::shared_ptr<const SpeedField> field,
                                                        const SphereRoadmapOptions& options,
                                                        Progress* progress);
        /** Times \e pairs (checking those whose spheres do not overlap) and adds the free ones as edges. */
        void addFreeEdges(std::vector<Edge>& pairs);
        /** Edges from each node to its nearest and overlapping nodes; with \e seeking, from those nodes only
            (a repair's new and resized ones), besides the edges there are. */
        void connect(std::size_t neighbours, const std::vector<bool>& seeking = {});
        /** A roadmap of these nodes, without edges yet. */
        static std::shared_ptr<SphereRoadmap> fromNodes(std::shared_ptr<const SpeedField> field,
                                                        const std::vector<Eigen::VectorXd>& centers,
                                                        std::vector<double> radii);
        /** The main phase: free draws (\e draw: uniform in the bounds, or where a repair looks) outside every
            sphere of \e index become nodes (appended to \e centers, \e radii and \e index) until maxNodes
           nodes in all or a rejection run. */
        static void packSpheres(const Scene& scene, const SphereRoadmapOptions& options,
                                const std::function<Eigen::VectorXd()>& draw, SphereIndex& index,
                                std::vector<Eigen::VectorXd>& centers, std::vector<double>& radii,
                                BuildStats& stats, Progress* progress);
        void bridge(FreeStateSampler& draws, const SphereRoadmapOptions& options, double minRadius,
                    BuildStats& stats);
        void addNode(const Eigen::VectorXd& center, double radius);
        /** A free path between two roadmap nodes of different components, its ends excluded. */
        struct Connection
        {
            std::uint32_t from = 0, to = 0;
            std::vector<Eigen::VectorXd> states;
        };
        /** RRT-Connect from the nodes \e from to the nodes \e to (its trees' roots) with draws from \e draws,
            for at most \e extensions extensions or until \e stop; the scene's motion check. */
        std::optional<Connection> connectionSearch(const std::vector<std::uint32_t>& from,
                                                   const std::vector<std::uint32_t>& to,
                                                   FreeStateSampler& draws, std::size_t extensions,
                                                   const std::function<bool()>& stop) const;
        /** Searches each component but the largest for a connection to the others (joinSearchFactor) within
            \e seconds, adds what it finds, and finishes the roadmap again. Needs finish()'s components. */
        void joinComponents(const SphereRoadmapOptions& options, double seconds, BuildStats& stats);
        /** repair(): the edges of \e old between nodes it kept (\e renumbered: old index -> new, or -1) that
            the new scene passes. */
        void keepEdges(const SphereRoadmap& old, const std::vector<std::int64_t>& renumbered,
                       BuildStats& stats);
        /** A connection's states as nodes and its segments as edges. */
        void addConnection(const Connection& connection, BuildStats& stats);
        /** The quickest centre of a sphere holding \e q, its segment's time in \e time (+inf: none holds q).
         */
        std::optional<std::uint32_t> quickestHolding(const Eigen::Ref<const Eigen::VectorXd>& q,
                                                     double* time) const;
        /** \brief Each node's predecessor on the quickest route from \e from, final for the nodes of the
            route to \e to (A* bounded below by the straight distance and the landmarks, stopping at \e to).
         */
        std::vector<std::uint32_t> quickestPredecessors(std::uint32_t from, std::uint32_t to) const;
        /** \brief The k nodes with centres nearest to q, nearest first (one vectorised pass over the
         * centres).
         */
        std::vector<std::uint32_t> nearest(const Eigen::Ref<const Eigen::VectorXd>& q, std::size_t k) const;
        void finish();  // adjacency, components and landmarks from edges_
        /** Graph times from kLandmarks nodes spread farthest-first (each the node slowest to reach from those
            before; one in each component first): by the triangle inequality |t_L(v) - t_L(goal)| bounds v's
            time to the goal from below, which the straight distance alone does badly where routes detour. */
        void placeLandmarks();
        /** A lower bound on the graph time from node \e v to node \e goal. */
        double timeBound(std::size_t v, std::size_t goal) const;

        std::shared_ptr<const SpeedField> field_;
        Eigen::MatrixXd centers_;
        Eigen::VectorXd radii_;
        SphereIndex index_;
        std::vector<Edge> edges_;
        struct Graph;  // Boost.Graph CSR copy of the edges, for Dijkstra
        std::shared_ptr<const Graph> graph_;
        std::vector<std::vector<std::pair<std::uint32_t, double>>> adjacency_;
        std::vector<int> components_;
        int componentCount_ = 0;
        static constexpr std::size_t kLandmarks = 8;
        std::vector<double>
            landmarkTimes_;  // node-major: node v's times from the landmarks (+inf: unreached)
        std::size_t landmarks_ = 0;
        BuildStats stats_;
        std::vector<std::uint32_t> editedNodes_;
        std::uint64_t sceneFingerprint_ =
            0;  // of the scene it was built in; 0: an old file did not record it
    };
}  // namespace ompl_hnt
