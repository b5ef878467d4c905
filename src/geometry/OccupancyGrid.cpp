#include "ompl_hnt/geometry/OccupancyGrid.h"

#include <algorithm>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/Components.h"

namespace ompl_hnt
{
    OccupancyGrid::OccupancyGrid(int width, int height, std::vector<std::uint8_t> blocked)
        : width_(width), height_(height), blocked_(std::move(blocked))
    {
        if (width <= 0 || height <= 0)
            throw ArgumentError("occupancy grid: width and height must be positive");
        if (blocked_.size() != static_cast<std::size_t>(width) * height)
            throw ArgumentError("occupancy grid: cell count does not match width x height");
    }

    double OccupancyGrid::freeFraction() const
    {
        const auto free = std::count(blocked_.begin(), blocked_.end(), std::uint8_t{0});
        return static_cast<double>(free) / static_cast<double>(blocked_.size());
    }

    std::vector<OccupancyGrid::Rectangle> OccupancyGrid::mergeBlocked() const
    {
        std::vector<std::uint8_t> covered(blocked_.size(), 0);
        auto open = [&](int c, int r)
        { return blocked(c, r) && !covered[static_cast<std::size_t>(r) * width_ + c]; };
        std::vector<Rectangle> rectangles;
        for (int r = 0; r < height_; ++r)
            for (int c = 0; c < width_; ++c)
            {
                if (!open(c, r))
                    continue;
                int w = 1;
                while (c + w < width_ && open(c + w, r))
                    ++w;
                int h = 1;
                auto rowOpen = [&](int row)
                {
                    for (int k = 0; k < w; ++k)
                        if (!open(c + k, row))
                            return false;
                    return true;
                };
                while (r + h < height_ && rowOpen(r + h))
                    ++h;
                for (int rr = r; rr < r + h; ++rr)
                    for (int k = 0; k < w; ++k)
                        covered[static_cast<std::size_t>(rr) * width_ + c + k] = 1;
                rectangles.push_back({c, r, w, h});
            }
        return rectangles;
    }

    int OccupancyGrid::countFreeComponents() const
    {
        std::vector<std::uint8_t> free(blocked_.size());
        std::transform(blocked_.begin(), blocked_.end(), free.begin(), [](std::uint8_t b) { return !b; });
        return countConnectedComponents({width_, height_}, free);
    }
}  // namespace ompl_hnt
