#pragma once

#include <cstdint>
#include <vector>

namespace ompl_hnt
{
    /** \brief A 2D grid of unit cells, blocked or free, as read from a Moving AI map. Cell (col, row)
        covers [col, col+1] x [row, row+1] in world coordinates (row 0 is the map's first line). */
    class OccupancyGrid
    {
      public:
        /** \brief An axis-aligned block of blocked cells: columns [col, col+width), rows [row, row+height).
         */
        struct Rectangle
        {
            int col, row, width, height;
        };

        OccupancyGrid(int width, int height, std::vector<std::uint8_t> blocked);

        int width() const { return width_; }
        int height() const { return height_; }
        bool blocked(int col, int row) const
        {
            return blocked_[static_cast<std::size_t>(row) * width_ + col] != 0;
        }

        /** \brief Share of free cells. */
        double freeFraction() const;

        /** \brief Covers the blocked cells with few disjoint rectangles (greedy: widest run in a row, then as
            many rows down as the run stays blocked), so a 512x512 map becomes hundreds of FCL boxes, not
            hundreds of thousands. */
        std::vector<Rectangle> mergeBlocked() const;

        /** \brief Connected components of free cells under 4-connectivity (cells that touch at a corner only
            leave no gap for a robot to pass). */
        int countFreeComponents() const;

      private:
        int width_, height_;
        std::vector<std::uint8_t> blocked_;
    };
}  // namespace ompl_hnt
