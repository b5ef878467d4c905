#include "ompl_hnt/inference/PathShortcut.h"

#include <algorithm>

namespace ompl_hnt
{
    std::vector<Eigen::VectorXd> shortcutPath(const std::vector<Eigen::VectorXd>& path,
                                              const MotionValidity& valid, const MotionCostFunction& cost,
                                              std::size_t window)
    {
        if (path.size() < 3)
            return path;
        std::vector<double> along(path.size(), 0.0);  // the path's cost from its start
        if (cost)
            for (std::size_t k = 1; k < path.size(); ++k)
                along[k] = along[k - 1] + cost(path[k - 1], path[k]);
        auto noCostlier = [&](std::size_t i, std::size_t j)
        { return !cost || cost(path[i], path[j]) <= along[j] - along[i] + 1e-12 * along[j]; };
        std::vector<Eigen::VectorXd> out{path.front()};
        const std::size_t reach = std::max<std::size_t>(window, 1);
        for (std::size_t i = 0; i + 1 < path.size();)
        {
            std::size_t j = i + std::min(path.size() - 1 - i, reach);
            while (j > i + 1 && !(noCostlier(i, j) && valid(path[i], path[j])))
                --j;
            out.push_back(path[j]);
            i = j;
        }
        return out;
    }
}  // namespace ompl_hnt
