#pragma once
// What every fuzz target shares: the input written to a file (the parsers read files), and the contract that
// bad input throws ompl_hnt::Error and nothing else escapes. Any other exception, a crash or a sanitizer
// report is a bug that libFuzzer keeps.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include "ompl_hnt/Error.h"

namespace ompl_hnt::fuzz
{
    /** \brief The input as a file named with \e extension (the loaders choose their format by it), one per
        process in the temporary folder, rewritten for each input. */
    inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& extension)
    {
        static const std::string path = (std::filesystem::temp_directory_path() /
                                         ("ompl-hnt-fuzz-" + std::to_string(::getpid()) + extension))
                                            .string();
        std::ofstream(path, std::ios::binary | std::ios::trunc)
            .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
        return path;
    }

    /** \brief Runs \e parse on the input's file; a thrown ompl_hnt::Error is the expected answer to bad
     * input. */
    template <typename Parse>
    int parseFile(const std::uint8_t* data, std::size_t size, const std::string& extension, Parse parse)
    {
        const std::string path = writeInput(data, size, extension);
        try
        {
            parse(path);
        }
        catch (const Error&)
        {
        }
        return 0;
    }
}  // namespace ompl_hnt::fuzz
