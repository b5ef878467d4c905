#include "ompl_hnt/util/AtomicFile.h"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "ompl_hnt/Error.h"

namespace ompl_hnt
{
    namespace
    {
        const std::string kTemporaryInfix = ".tmp-";

        std::string temporaryName(const std::string& path)
        {
            static std::atomic<unsigned> counter{0};
            return path + kTemporaryInfix + std::to_string(::getpid()) + "-" + std::to_string(counter++);
        }

        /** \brief Removes the temporaries of \e path that a killed writer left ("path.tmp-PID-N" whose
            process is gone); those of live writers stay. */
        void removeStaleTemporaries(const std::string& path)
        {
            namespace fs = std::filesystem;
            const fs::path target(path);
            const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
            const std::string prefix = target.filename().string() + kTemporaryInfix;
            std::error_code ec;
            for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
            {
                const std::string name = it->path().filename().string();
                if (name.compare(0, prefix.size(), prefix) != 0)
                    continue;
                const std::string pid =
                    name.substr(prefix.size(), name.find('-', prefix.size()) - prefix.size());
                if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos)
                    continue;
                if (!fs::exists("/proc/" + pid))
                {
                    std::error_code ignored;
                    fs::remove(it->path(), ignored);
                }
            }
        }
    }  // namespace

    void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& write)
    {
        removeStaleTemporaries(path);
        const std::string temp = temporaryName(path);
        try
        {
            write(temp);
            std::error_code ec;
            std::filesystem::rename(temp, path, ec);
            if (ec)
                throw FileError(path, "cannot write: " + ec.message());
        }
        catch (...)
        {
            std::remove(temp.c_str());
            throw;
        }
    }

    void writeStreamAtomically(const std::string& path, const std::function<void(std::ostream&)>& write)
    {
        writeFileAtomically(path,
                            [&](const std::string& temp)
                            {
                                std::ofstream out(temp, std::ios::binary | std::ios::trunc);
                                if (!out)
                                    throw FileError(path, "cannot open for writing");
                                write(out);
                                out.flush();
                                if (!out)
                                    throw FileError(path, "write failed");
                            });
    }
}  // namespace ompl_hnt
