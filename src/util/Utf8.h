#pragma once

// Library-internal: whether text is UTF-8, checked before a file reaches TinyXML (urdfdom's and the SRDF's
// parser), which reads past its buffer on a multi-byte sequence cut off at the end of the file.

#include <string>

namespace ompl_hnt
{
    /** \brief The offset of the first byte that does not start or continue a complete UTF-8 sequence, or
        std::string::npos when all of \e text is UTF-8. */
    std::size_t firstInvalidUtf8(const std::string& text);

    /** \brief Throws FileError naming \e path and the offset unless the file's bytes are UTF-8 (a missing
        file passes: its reader says so). */
    void checkUtf8File(const std::string& path);
}  // namespace ompl_hnt
