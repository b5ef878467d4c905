#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "ompl_hnt/geometry/RegularGrid.h"
#include "ompl_hnt/scene/Scene.h"

namespace ompl_hnt
{
    /** \brief The connected pieces of a scene's free space, whatever a roadmap of it found: whether two
        states can be joined at all. A Moving AI map with a point robot of radius 0: exact, from its free
       cells (4-connected). Another scene of 2 or 3 dimensions: the valid nodes of a RegularGrid of \e
       resolution cells along the longest side (0: 512 in 2D, 96 in 3D), nodes sharing a face joined, so a
       wall thinner than a cell may be missed. Above three dimensions (arms) none are computed: available() is
       false. */
    class FreeSpaceComponents
    {
      public:
        explicit FreeSpaceComponents(const Scene& scene, int resolution = 0);

        /** \brief Whether the pieces of \e scene cost little: a point robot's scene of 2 or 3 dimensions
            (milliseconds); an arm's grid takes a collision check per node (96^3 of them for three joints). */
        static bool cheapFor(const Scene& scene);

        /** \brief Whether the pieces of \e scene are its free space's own, not a grid's guess: a Moving AI
           map's free cells with a point robot of radius 0. States in two such pieces can never be joined. */
        static bool exactFor(const Scene& scene);

        bool available() const { return !labels_.empty(); }
        /** \brief How many pieces (0 when not available). */
        int count() const { return count_; }
        /** \brief The share of the cells or grid nodes that is free (0 when not available). */
        double freeFraction() const { return freeFraction_; }
        /** \brief Grid cells along the longest side; 0 for a map's own cells or when not available. */
        int resolution() const { return resolution_; }
        /** \brief The piece holding q: that of its cell, or for a grid, of its nearest node or, where that
           one is not free (q near a wall), of a free node next to it; -1 when none is, or when not available.
         */
        int componentOf(const Eigen::Ref<const Eigen::VectorXd>& q) const;

      private:
        void label(const std::vector<int>& counts, const std::vector<std::uint8_t>& free);

        std::unique_ptr<const RegularGrid> grid_;  ///< null for a map's own cells
        int width_ = 0, height_ = 0;               ///< a map's cells
        std::vector<int> labels_;
        int count_ = 0, resolution_ = 0;
        double freeFraction_ = 0.0;
    };
}  // namespace ompl_hnt
