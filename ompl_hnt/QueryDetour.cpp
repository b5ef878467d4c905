#include "QueryDetour.h"

namespace ompl_hnt::cli
{
    double queryDetour(const Scene& scene, const SphereRoadmap& roadmap, const FieldInference::Query& query)
    {
        const double straight = (query.goal - query.start).norm();
        if (!(straight > 0) || scene.isSegmentValid(query.start, query.goal))
            return 1.0;
        std::vector<Eigen::VectorXd> way{query.start};
        for (std::uint32_t node : roadmap.route(query.start, query.goal))
            way.push_back(roadmap.centers().col(node));
        way.push_back(query.goal);
        // From each point, straight on to the farthest point along the way that it sees.
        double length = 0;
        for (std::size_t at = 0; at + 1 < way.size();)
        {
            std::size_t next = way.size() - 1;
            while (next > at + 1 && !scene.isSegmentValid(way[at], way[next]))
                --next;
            length += (way[next] - way[at]).norm();
            at = next;
        }
        return length / straight;
    }
}  // namespace ompl_hnt::cli
