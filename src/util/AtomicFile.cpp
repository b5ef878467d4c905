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
        std::string temporaryName(const std::string& path)
        {
            static std::atomic<unsigned> counter{0};
            return path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
        }
    }  // namespace

    void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& write)
    {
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
