#pragma once

#include <string>
#include <vector>

#include "ompl_hnt/render/Picture.h"

namespace ompl_hnt
{
    /** \brief The i-th colour of a ten-colour categorical palette (repeats after ten). */
    Colour categoricalColour(std::size_t i);

    /** \brief Grouped bars written as a PNG: one group per entry of \e groups along x, one bar per series
        (legend at the top), heights values[group][series] on a linear axis [0, maxValue]; a NaN value
        leaves its bar out. Throws ArgumentError on mismatched sizes, FileError when it cannot write. */
    void saveBarChart(const std::string& path, const std::string& title,
                      const std::vector<std::string>& groups, const std::vector<std::string>& series,
                      const std::vector<std::vector<double>>& values, const std::string& axis,
                      double maxValue);

    /** \brief Box plots written as a PNG: per entry of \e names, the median, quartiles (box) and 5th/95th
        percentiles (whiskers) of its positive samples on a log10 axis. Throws ArgumentError on mismatched
        sizes or no positive sample at all, FileError when it cannot write. */
    void saveBoxPlot(const std::string& path, const std::string& title, const std::vector<std::string>& names,
                     const std::vector<std::vector<double>>& samples, const std::string& axis);
}  // namespace ompl_hnt
