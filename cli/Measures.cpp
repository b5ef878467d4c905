#include "Measures.h"

namespace ompl_hnt::cli
{
    double secondsSince(std::chrono::steady_clock::time_point start)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    double pathLength(const std::vector<Eigen::VectorXd>& path)
    {
        double length = 0;
        for (std::size_t i = 1; i < path.size(); ++i)
            length += (path[i] - path[i - 1]).norm();
        return length;
    }
}  // namespace ompl_hnt::cli
