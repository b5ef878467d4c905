#include "ompl_hnt/scene/FreeSpaceComponents.h"

#include <algorithm>
#include <cmath>

#include "ompl_hnt/geometry/Components.h"

namespace ompl_hnt
{
    namespace
    {
        bool isPlainMap(const Scene& scene)
        {
            const auto* point = dynamic_cast<const PointRobot*>(&scene.robot());
            return scene.occupancyGrid() && point && point->radius() == 0.0;
        }
    }  // namespace

    bool FreeSpaceComponents::exactFor(const Scene& scene)
    {
        return isPlainMap(scene);
    }

    bool FreeSpaceComponents::cheapFor(const Scene& scene)
    {
        return scene.dimension() <= 3 && dynamic_cast<const PointRobot*>(&scene.robot()) != nullptr;
    }

    FreeSpaceComponents::FreeSpaceComponents(const Scene& scene, int resolution)
    {
        if (scene.dimension() > 3)
            return;
        if (isPlainMap(scene) && resolution == 0)
        {
            const OccupancyGrid& map = *scene.occupancyGrid();
            width_ = map.width();
            height_ = map.height();
            std::vector<std::uint8_t> free(static_cast<std::size_t>(width_) * height_);
            for (int row = 0; row < height_; ++row)
                for (int col = 0; col < width_; ++col)
                    free[static_cast<std::size_t>(row) * width_ + col] = !map.blocked(col, row);
            label({width_, height_}, free);
            return;
        }
        resolution_ = resolution > 0 ? resolution : scene.dimension() == 2 ? 512 : 96;
        grid_ = std::make_unique<const RegularGrid>(scene.bounds(), resolution_);
        std::vector<std::uint8_t> free(grid_->size());
        const auto n = static_cast<std::ptrdiff_t>(grid_->size());
#pragma omp parallel for schedule(dynamic, 1024)
        for (std::ptrdiff_t i = 0; i < n; ++i)
            free[static_cast<std::size_t>(i)] = scene.isValid(grid_->position(static_cast<std::size_t>(i)));
        label(grid_->counts(), free);
    }

    void FreeSpaceComponents::label(const std::vector<int>& counts, const std::vector<std::uint8_t>& free)
    {
        labels_ = labelConnectedComponents(counts, free);
        count_ = labels_.empty() ? 0 : *std::max_element(labels_.begin(), labels_.end()) + 1;
        freeFraction_ = static_cast<double>(std::count(free.begin(), free.end(), std::uint8_t{1})) /
                        static_cast<double>(std::max<std::size_t>(1, free.size()));
    }

    int FreeSpaceComponents::componentOf(const Eigen::Ref<const Eigen::VectorXd>& q) const
    {
        if (!available() || !q.allFinite())
            return -1;
        if (!grid_)
        {
            const int col = std::clamp(static_cast<int>(std::floor(q[0])), 0, width_ - 1);
            const int row = std::clamp(static_cast<int>(std::floor(q[1])), 0, height_ - 1);
            return labels_[static_cast<std::size_t>(row) * width_ + col];
        }
        const std::size_t nearest = grid_->nearestNode(q);
        int component = labels_[nearest];
        if (component < 0)
            grid_->forEachNeighbour(nearest,
                                    [&](std::size_t i)
                                    {
                                        if (component < 0)
                                            component = labels_[i];
                                    });
        return component;
    }
}  // namespace ompl_hnt
