#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace ompl_hnt::cli
{
    /** \brief The name in \e names closest to \e word by edit distance, if close enough to be a typo (at most
        a third of its letters, at least one, differ), else empty. */
    std::string closestName(const std::string& word, const std::vector<std::string>& names);

    /** \brief "unknown KIND 'word' (did you mean 'x'?); valid: a, b, c". */
    std::string unknownNameMessage(const std::string& kind, const std::string& word,
                                   const std::vector<std::string>& names);

    /** \brief After CLI11 refused the command line: for a mistyped subcommand or option, prints what was
        probably meant and the valid names to stderr. */
    void printParseHints(const CLI::App& app, int argc, char** argv);

    /** \brief Throws std::logic_error (a bug: exit 1) naming every option or flag without help text. */
    void checkEveryOptionHasHelp(const CLI::App& app);
}  // namespace ompl_hnt::cli
