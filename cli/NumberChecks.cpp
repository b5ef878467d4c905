#include "NumberChecks.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>

#include "ompl_hnt/util/Parse.h"

namespace ompl_hnt::cli
{
    namespace
    {
        /** A validator of real numbers: \e accept says whether a finite value passes, \e what what it must
         * be. */
        CLI::Validator realWhere(bool (*accept)(double), const std::string& what, const std::string& name)
        {
            return CLI::Validator(
                [accept, what](std::string& text)
                {
                    const std::optional<double> v = parseNumber(text);
                    return v && std::isfinite(*v) && accept(*v) ? std::string()
                                                                : "'" + text + "' is not " + what;
                },
                name);
        }

        /** Digits only (a leading '+' allowed), at most 2^64 - 1. */
        bool isUnsigned64(const std::string& text)
        {
            const std::string digits = !text.empty() && text.front() == '+' ? text.substr(1) : text;
            if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
                return false;
            const std::string largest = std::to_string(std::numeric_limits<std::uint64_t>::max());
            const std::size_t first = std::min(digits.find_first_not_of('0'), digits.size());
            const std::string significant = digits.substr(first);
            return significant.size() < largest.size() ||
                   (significant.size() == largest.size() && significant <= largest);
        }

        CLI::Validator unsignedNumber()
        {
            return CLI::Validator(
                [](std::string& text) {
                    return isUnsigned64(text) ? std::string()
                                              : "'" + text + "' is not a whole number in [0, 2^64 - 1]";
                },
                "");
        }

        CLI::Validator finiteNumber()
        {
            return realWhere([](double) { return true; }, "a finite number", "");
        }
    }  // namespace

    CLI::Validator nonNegative()
    {
        return realWhere([](double v) { return v >= 0; }, "a number >= 0", "NONNEGATIVE");
    }

    CLI::Validator positive()
    {
        return realWhere([](double v) { return v > 0; }, "a number > 0", "POSITIVE");
    }

    void checkNumbers(CLI::App& cmd)
    {
        for (CLI::Option* opt : cmd.get_options([](const CLI::Option*) { return true; }))
        {
            const std::string type = opt->get_type_name();
            if (type.rfind("UINT", 0) == 0)
                opt->check(unsignedNumber());
            else if (type.rfind("FLOAT", 0) == 0)
                opt->check(finiteNumber());
        }
    }

    void checkEveryNumber(CLI::App& app)
    {
        for (CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
            checkNumbers(*sub);
    }
}  // namespace ompl_hnt::cli
