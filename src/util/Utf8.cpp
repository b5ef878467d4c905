#include "util/Utf8.h"

#include <fstream>
#include <iterator>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    std::size_t firstInvalidUtf8(const std::string& text)
    {
        for (std::size_t i = 0; i < text.size();)
        {
            const auto lead = static_cast<unsigned char>(text[i]);
            const std::size_t length = lead < 0x80                   ? 1
                                       : lead >= 0xC2 && lead < 0xE0 ? 2
                                       : lead >= 0xE0 && lead < 0xF0 ? 3
                                       : lead >= 0xF0 && lead < 0xF5 ? 4
                                                                     : 0;
            if (length == 0 || i + length > text.size())
                return i;
            for (std::size_t k = 1; k < length; ++k)
                if ((static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80)
                    return i;
            i += length;
        }
        return std::string::npos;
    }

    void checkUtf8File(const std::string& path)
    {
        std::ifstream in(path, std::ios::binary);
        if (!in)
            return;
        const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        const std::size_t bad = firstInvalidUtf8(text);
        if (bad != std::string::npos)
            throw FileError(path, "not UTF-8 text (byte " + std::to_string(bad) + ")");
    }
}  // namespace ompl_hnt
