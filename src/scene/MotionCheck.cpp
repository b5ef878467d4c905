#include "ompl_hnt/scene/MotionCheck.h"

#include <sstream>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/Parse.h"

namespace ompl_hnt
{
    namespace
    {
        // Throws ArgumentError, \e who first, unless the resolution \e given (as its text) is in (0, 1].
        void checkResolution(std::optional<double> resolution, const std::string& given,
                             const std::string& who)
        {
            if (!resolution || !(*resolution > 0 && *resolution <= 1))
                throw ArgumentError(who +
                                    ": the resolution must be in (0, 1] (a fraction of the space's extent), "
                                    "got '" +
                                    given + "'");
        }
    }  // namespace

    MotionCheck MotionCheck::discrete(double resolution)
    {
        checkResolution(resolution, std::to_string(resolution), "motion check");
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
        checkResolution(resolution, value, option);
        return MotionCheck(*resolution);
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
