#pragma once

#include <CLI/CLI.hpp>

// The checks every number on the command line gets, with the program's own messages.
namespace ompl_hnt::cli
{
    /** \brief A finite number >= 0 (CLI11's NonNegativeNumber prints the largest double in full). */
    CLI::Validator nonNegative();

    /** \brief A finite number > 0. */
    CLI::Validator positive();

    /** \brief Adds to every option of \e cmd the check of its type: an unsigned one takes digits only, up to
        2^64 - 1 (CLI11 would wrap "-1" and saturate what is larger); a real one a finite value (no nan, inf
        or 1e400). */
    void checkNumbers(CLI::App& cmd);

    /** \brief checkNumbers() on every subcommand of \e app. */
    void checkEveryNumber(CLI::App& app);
}  // namespace ompl_hnt::cli
