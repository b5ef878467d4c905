#include "Suggestions.h"

#include <algorithm>
#include <iostream>
#include <stdexcept>

namespace ompl_hnt::cli
{
    namespace
    {
        /** Edits (insert, delete, substitute, swap two neighbours) that turn \e a into \e b. */
        std::size_t editDistance(const std::string& a, const std::string& b)
        {
            std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
            for (std::size_t i = 0; i <= a.size(); ++i)
                d[i][0] = i;
            for (std::size_t j = 0; j <= b.size(); ++j)
                d[0][j] = j;
            for (std::size_t i = 1; i <= a.size(); ++i)
                for (std::size_t j = 1; j <= b.size(); ++j)
                {
                    d[i][j] = std::min(
                        {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
                    if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
                        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
                }
            return d[a.size()][b.size()];
        }

        std::string joined(const std::vector<std::string>& names)
        {
            std::string out;
            for (const std::string& n : names)
                out += (out.empty() ? "" : ", ") + n;
            return out;
        }

        std::vector<std::string> subcommandNames(const CLI::App& app)
        {
            std::vector<std::string> names;
            for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
                names.push_back(sub->get_name());
            return names;
        }

        std::vector<std::string> optionNames(const CLI::App& app)
        {
            std::vector<std::string> names;
            for (const CLI::Option* opt : app.get_options())
                for (const std::string& l : opt->get_lnames())
                    names.push_back("--" + l);
            return names;
        }
    }  // namespace

    std::string closestName(const std::string& word, const std::vector<std::string>& names)
    {
        std::string best;
        std::size_t bestDistance = std::max<std::size_t>(1, word.size() / 3) + 1;
        for (const std::string& n : names)
        {
            const std::size_t d = editDistance(word, n);
            if (d < bestDistance)
            {
                best = n;
                bestDistance = d;
            }
        }
        return best;
    }

    std::string unknownNameMessage(const std::string& kind, const std::string& word,
                                   const std::vector<std::string>& names)
    {
        const std::string guess = closestName(word, names);
        return "unknown " + kind + " '" + word + "'" +
               (guess.empty() ? "" : " (did you mean '" + guess + "'?)") + "; valid: " + joined(names);
    }

    void printParseHints(const CLI::App& app, int argc, char** argv)
    {
        const std::vector<std::string> commands = subcommandNames(app);
        const CLI::App* active = nullptr;
        for (const CLI::App* sub : app.get_subcommands())
            active = sub;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            if (!active)
            {
                if (arg.rfind("-", 0) != 0)
                {
                    std::cerr << "ompl-hnt: " << unknownNameMessage("subcommand", arg, commands) << "\n";
                    return;
                }
                continue;
            }
            if (arg.rfind("--", 0) != 0 || arg == "--")
                continue;
            const std::string name = arg.substr(0, arg.find('='));
            const std::vector<std::string> options = optionNames(*active);
            if (std::find(options.begin(), options.end(), name) == options.end())
                std::cerr << "ompl-hnt " << active->get_name() << ": "
                          << unknownNameMessage("option", name, options) << "\n";
        }
    }

    void checkEveryOptionHasHelp(const CLI::App& app)
    {
        std::string missing;
        for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; }))
            for (const CLI::Option* opt : sub->get_options())
                if (opt->get_description().empty())
                    missing += " " + sub->get_name() + " " + opt->get_name();
        if (!missing.empty())
            throw std::logic_error("options without help text:" + missing);
    }
}  // namespace ompl_hnt::cli
