#include "OutputFiles.h"

#include <algorithm>
#include <filesystem>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/nn/TimeFieldModel.h"

namespace ompl_hnt::cli
{
    namespace
    {
        bool sameFile(const std::string& a, const std::string& b)
        {
            std::error_code ec;
            if (std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec))
                return std::filesystem::equivalent(a, b, ec);
            return std::filesystem::weakly_canonical(a, ec) == std::filesystem::weakly_canonical(b, ec);
        }

        /** The files an input option's value stands for: the file, a model's roadmap, a LABEL=PATH's path. */
        std::vector<std::string> inputFiles(const std::string& option, const std::string& value)
        {
            std::string path = value;
            if (option == "--extra-model")
                path = value.substr(value.find('=') + 1);
            if (option == "--model" || option == "--extra-model" || option == "--from")
                return {path, TimeFieldModel::roadmapPathFor(path)};
            return {path};
        }
    }  // namespace

    void refuseOutputsThatAreInputs(const CLI::App& cmd)
    {
        const std::vector<std::string> outputs{"--out", "--png", "--arm-png", "--log", "--paths-png"},
            inputs{"scene",  "--model",   "--roadmap",     "--robot",
                   "--srdf", "--request", "--extra-model", "--from"};
        std::vector<std::pair<std::string, std::string>> read;  // (option, file)
        for (const CLI::Option* opt : cmd.get_options())
            if (std::find(inputs.begin(), inputs.end(), opt->get_name()) != inputs.end())
                for (const std::string& value : opt->results())
                    for (const std::string& file : inputFiles(opt->get_name(), value))
                        read.emplace_back(opt->get_name(), file);
        for (const CLI::Option* opt : cmd.get_options())
        {
            if (std::find(outputs.begin(), outputs.end(), opt->get_name()) == outputs.end())
                continue;
            for (const std::string& value : opt->results())
            {
                std::vector<std::string> written{value};
                if (cmd.get_name() == "train")
                    written.push_back(TimeFieldModel::roadmapPathFor(value));  // train writes both
                for (const std::string& out : written)
                    for (const auto& [option, in] : read)
                        if (sameFile(out, in))
                            throw ArgumentError(opt->get_name() + " '" + value +
                                                "' would overwrite the input " + option + " '" + in + "'");
            }
        }
    }
}  // namespace ompl_hnt::cli
