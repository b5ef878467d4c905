#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace ompl_hnt
{
    /** \brief Writes \e path all at once or not at all: \e write fills a temporary file beside it, which is
        renamed over \e path only when writing succeeded. Throws FileError (and removes the temporary) when
        the directory is not writable or \e write throws. Temporaries of \e path that killed writers left
        (their process is gone) are removed first. */
    void writeFileAtomically(const std::string& path,
                             const std::function<void(const std::string& tempPath)>& write);

    /** \brief The same for a writer that streams into an std::ostream (opened in binary mode). */
    void writeStreamAtomically(const std::string& path, const std::function<void(std::ostream& out)>& write);
}  // namespace ompl_hnt
