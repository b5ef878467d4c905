#pragma once

#include <optional>
#include <string>

namespace ompl_hnt
{
    /** \brief The value of \e text when all of it (surrounding blanks aside) is one finite number, such as
        "1.5" or "-2e3"; nothing otherwise. */
    std::optional<double> parseNumber(const std::string& text);
}  // namespace ompl_hnt
