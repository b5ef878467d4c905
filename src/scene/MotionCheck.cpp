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

        // Throws ArgumentError, \e who first, unless the states per unit \e given (as its text) are in
        // [1, 1e6].
        void checkStates(std::optional<double> states, const std::string& given, const std::string& who)
        {
            if (!states || !(*states >= 1 && *states <= 1e6))
                throw ArgumentError(who + ": the states per unit of distance must be in [1, 1e6], got '" +
                                    given + "'");
        }
    }  // namespace

    MotionCheck MotionCheck::discrete(double resolution)
    {
        checkResolution(resolution, std::to_string(resolution), "motion check");
        return MotionCheck(resolution, 0);
    }

    MotionCheck MotionCheck::statesPerUnit(double states)
    {
        checkStates(states, std::to_string(states), "motion check");
        return MotionCheck(0, states);
    }

    MotionCheck MotionCheck::parse(const std::string& text, const std::string& option)
    {
        if (text == "exact")
            return exact();
        const std::string prefix = "discrete";
        if (text == prefix)
            return discrete();
        if (text.compare(0, prefix.size() + 1, prefix + "/") == 0)
        {
            const std::string value = text.substr(prefix.size() + 1);
            const std::optional<double> states = parseNumber(value);
            checkStates(states, value, option);
            return MotionCheck(0, *states);
        }
        if (text.compare(0, prefix.size() + 1, prefix + ":") != 0)
            throw ArgumentError(option +
                                ": expected exact, discrete, discrete:RESOLUTION or "
                                "discrete/STATES_PER_UNIT, got '" +
                                text + "'");
        const std::string value = text.substr(prefix.size() + 1);
        const std::optional<double> resolution = parseNumber(value);
        checkResolution(resolution, value, option);
        return MotionCheck(*resolution, 0);
    }

    std::string MotionCheck::name() const
    {
        if (!isDiscrete())
            return "exact";
        std::ostringstream text;
        if (statesPerUnit_ > 0)
            text << "discrete/" << statesPerUnit_;
        else
            text << "discrete:" << resolution_;
        return text.str();
    }
}  // namespace ompl_hnt
