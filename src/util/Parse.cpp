#include "ompl_hnt/util/Parse.h"

#include <cmath>
#include <stdexcept>

namespace ompl_hnt
{
    std::optional<double> parseNumber(const std::string& text)
    {
        std::size_t used = 0;
        double value = 0;
        try
        {
            value = std::stod(text, &used);
        }
        catch (const std::exception&)
        {
            return std::nullopt;
        }
        if (text.find_first_not_of(" \t", used) != std::string::npos || !std::isfinite(value))
            return std::nullopt;
        return value;
    }
}  // namespace ompl_hnt
