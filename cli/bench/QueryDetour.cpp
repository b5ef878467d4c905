#include "QueryDetour.h"

namespace ompl_hnt::cli
{
    double queryDetour(const Scene& scene, const SphereRoadmap& roadmap, const Query& query)
    {
        const double straight = (query.goal - query.start).norm();
        if (!(straight > 0) || scene.isSegmentValid(query.start, query.goal))
            return 1.0;
        std::vector<Eigen::VectorXd> way{query.start};
        for (std::uint32_t node : roadmap.route(query.start, query.goal))
            way.push_back(roadmap.centers().col(node));
        way.push_back(query.goal);
        const auto free = [&](const Eigen::VectorXd& a, const Eigen::VectorXd& b)
        { return scene.isSegmentValid(a, b); };
        const std::vector<Eigen::VectorXd> shortcut = shortcutPath(way, free, nullptr);
        double length = 0;
        for (std::size_t k = 1; k < shortcut.size(); ++k)
            length += (shortcut[k] - shortcut[k - 1]).norm();
        return length / straight;
    }
}  // namespace ompl_hnt::cli
