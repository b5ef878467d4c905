#pragma once

#include <vector>

namespace ompl_hnt
{
    /** \brief The \e q-quantile (0 <= q <= 1) of \e values, interpolated linearly between order statistics
        (the median of an even count is the mean of the middle two); 0 for no values. */
    double quantile(std::vector<double> values, double q);

    /** \brief quantile(values, 0.5). */
    double median(std::vector<double> values);

    /** \brief The arithmetic mean of \e values; 0 for no values. */
    double mean(const std::vector<double>& values);
}  // namespace ompl_hnt
