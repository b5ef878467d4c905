#include "ompl_hnt/util/BinaryFile.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/util/AtomicFile.h"
#include "ompl_hnt/util/Fingerprint.h"

namespace ompl_hnt
{
    namespace
    {
        std::uint64_t fnv1a(const std::vector<char>& data)
        {
            Fingerprint f;
            f.addBytes(data.data(), data.size());
            return f.value();
        }

        constexpr std::size_t kHeader = 8 + sizeof(std::uint32_t) + sizeof(std::uint64_t);
    }  // namespace

    void BinaryWriter::putBytes(const void* data, std::size_t size)
    {
        const auto* bytes = static_cast<const char*>(data);
        payload_.insert(payload_.end(), bytes, bytes + size);
    }

    void BinaryWriter::save(const std::string& path, const char (&magic)[9], std::uint32_t version) const
    {
        writeStreamAtomically(path,
                              [&](std::ostream& out)
                              {
                                  const std::uint64_t size = payload_.size(), checksum = fnv1a(payload_);
                                  out.write(magic, 8);
                                  out.write(reinterpret_cast<const char*>(&version), sizeof version);
                                  out.write(reinterpret_cast<const char*>(&size), sizeof size);
                                  out.write(payload_.data(), static_cast<std::streamsize>(payload_.size()));
                                  out.write(reinterpret_cast<const char*>(&checksum), sizeof checksum);
                              });
    }

    BinaryReader::BinaryReader(const std::string& path, const char (&magic)[9], std::uint32_t version,
                               const std::string& kind, std::uint32_t oldest)
        : path_(path), kind_(kind)
    {
        // Sizes are checked against the file before anything is read: a directory, a device such as
        // /dev/zero or a header that claims more than the file holds is refused without reading it.
        std::error_code ec;
        if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
            throw FileError(path, "is not a regular file (a " + kind + " file is expected)");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw FileError(path, "cannot open " + kind + " file");
        const std::uint64_t fileSize = std::filesystem::file_size(path, ec);
        std::vector<char> bytes(static_cast<std::size_t>(std::min<std::uint64_t>(fileSize, kHeader)));
        in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        if (bytes.size() < 8 || std::memcmp(bytes.data(), magic, 8) != 0)
            throw FileError(path, "not an ompl_hnt " + kind + " file (wrong magic)");
        if (bytes.size() < kHeader)
            throw FileError(path, kind + " file is truncated (header incomplete)");
        std::uint32_t fileVersion;
        std::uint64_t size;
        std::memcpy(&fileVersion, bytes.data() + 8, sizeof fileVersion);
        std::memcpy(&size, bytes.data() + 12, sizeof size);
        if (oldest == 0)
            oldest = version;
        if (fileVersion < oldest || fileVersion > version)
            throw FileError(
                path, kind + " file has format version " + std::to_string(fileVersion) +
                          ", this build reads version " +
                          (oldest == version ? std::to_string(version)
                                             : std::to_string(oldest) + " to " + std::to_string(version)));
        version_ = fileVersion;
        const std::uint64_t expected = kHeader + sizeof(std::uint64_t);
        if (size > fileSize || fileSize - size < expected)
            throw FileError(path, kind + " file is truncated: " + std::to_string(fileSize) +
                                      " bytes, its header "
                                      "claims a payload of " +
                                      std::to_string(size));
        if (fileSize - size > expected)
            throw FileError(path, kind + " file has trailing bytes after its checksum");
        payload_.resize(static_cast<std::size_t>(size));
        std::uint64_t checksum = 0;
        in.read(payload_.data(), static_cast<std::streamsize>(size));
        in.read(reinterpret_cast<char*>(&checksum), sizeof checksum);
        if (!in)
            throw FileError(path, kind + " file could not be read to its end");
        if (checksum != fnv1a(payload_))
            throw FileError(path, kind + " file is corrupt (checksum mismatch)");
    }

    void BinaryReader::getBytes(void* data, std::size_t size)
    {
        if (size > payload_.size() - offset_)
            fail("unexpected end of data");
        if (size == 0)  // data may be null (an empty vector's)
            return;
        std::memcpy(data, payload_.data() + offset_, size);
        offset_ += size;
    }

    void BinaryReader::expectEnd() const
    {
        if (offset_ != payload_.size())
            fail("unexpected extra data");
    }

    void BinaryReader::fail(const std::string& what) const
    {
        throw FileError(path_, kind_ + " file: " + what);
    }
}  // namespace ompl_hnt
