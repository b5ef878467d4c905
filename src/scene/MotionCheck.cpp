#include "ompl_hnt/scene/MotionCheck.h"

#include <sstream>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/Parse.h"

namespace ompl_hnt
{
    MotionCheck MotionCheck::discrete(double resolution)
    {
        if (!(resolution > 0 && resolution <= 1))
            throw ArgumentError(
                "motion check: the discrete resolution must be in (0, 1] (a fraction of the "
                "space's extent), got " +
                std::to_string(resolution));
        return MotionCheck(resolution);
    }

    MotionCheck MotionCheck::parse(const std::string& text, const std::string& option)
    {
        if (text == "exact")
            return exact();
        const std::string prefix = "discrete";
        if (text == prefix)
            return discrete();
        if (text.compare(0, prefix.size() + 1, prefix + ":") != 0)
            throw ArgumentError(option + ": expected exact, discrete or discrete:RESOLUTION, got '" + text +
                                "'");
        const std::string value = text.substr(prefix.size() + 1);
        const std::optional<double> resolution = parseNumber(value);
        if (!resolution || !(*resolution > 0 && *resolution <= 1))
            throw ArgumentError(option +
                                ": the resolution must be in (0, 1] (a fraction of the space's "
                                "extent), got '" +
                                value + "'");
        return discrete(*resolution);
    }

    std::string MotionCheck::name() const
    {
        if (!isDiscrete())
            return "exact";
        std::ostringstream text;
        text << "discrete:" << resolution_;
        return text.str();
    }
}  // namespace ompl_hnt
