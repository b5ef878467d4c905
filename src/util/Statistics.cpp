#include "ompl_hnt/util/Statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ompl_hnt
{
    double quantile(std::vector<double> values, double q)
    {
        if (values.empty())
            return 0.0;
        std::sort(values.begin(), values.end());
        const double at = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
        const auto i = static_cast<std::size_t>(std::floor(at));
        const double t = at - static_cast<double>(i);
        return i + 1 < values.size() ? (1 - t) * values[i] + t * values[i + 1] : values[i];
    }

    double median(std::vector<double> values)
    {
        return quantile(std::move(values), 0.5);
    }

    double mean(const std::vector<double>& values)
    {
        return values.empty()
                   ? 0.0
                   : std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
    }
}  // namespace ompl_hnt
