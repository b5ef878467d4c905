#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace ompl_hnt
{
    /** \brief Builds a versioned binary file in memory and writes it atomically. Layout: 8-byte magic,
        uint32 version, uint64 payload size, payload, uint64 FNV-1a checksum of the payload. Numbers are
        stored in the machine's byte order (files move between like machines). */
    class BinaryWriter
    {
      public:
        template <typename T>
        void put(const T& value)
        {
            static_assert(std::is_trivially_copyable<T>::value, "put() takes plain values");
            putBytes(&value, sizeof(T));
        }

        template <typename T>
        void putArray(const T* data, std::size_t count)
        {
            static_assert(std::is_trivially_copyable<T>::value, "putArray() takes plain values");
            put<std::uint64_t>(count);
            putBytes(data, count * sizeof(T));
        }

        void putString(const std::string& s) { putArray(s.data(), s.size()); }

        /** \brief Writes the file; throws FileError. \e magic must have 8 characters. */
        void save(const std::string& path, const char (&magic)[9], std::uint32_t version) const;

      private:
        void putBytes(const void* data, std::size_t size);
        std::vector<char> payload_;
    };

    /** \brief Reads a file written by BinaryWriter, checking magic, version, size and checksum up front;
        every get() is bounds-checked. All failures throw FileError naming the file and the problem
        (foreign file, unsupported version, truncated, corrupt). \e kind names the file type in messages.
        Versions from \e oldest (0: only \e version) to \e version are accepted; version() says which. */
    class BinaryReader
    {
      public:
        BinaryReader(const std::string& path, const char (&magic)[9], std::uint32_t version,
                     const std::string& kind, std::uint32_t oldest = 0);

        std::uint32_t version() const { return version_; }

        template <typename T>
        T get()
        {
            static_assert(std::is_trivially_copyable<T>::value, "get() takes plain values");
            T value;
            getBytes(&value, sizeof(T));
            return value;
        }

        /** \brief An array written by putArray(); \e maxCount guards against absurd sizes. */
        template <typename T>
        std::vector<T> getArray(std::size_t maxCount = std::size_t{1} << 32)
        {
            const auto count = get<std::uint64_t>();
            if (count > maxCount || count * sizeof(T) > payload_.size() - offset_)
                fail("truncated or corrupt array");
            std::vector<T> values(count);
            getBytes(values.data(), count * sizeof(T));
            return values;
        }

        std::string getString()
        {
            const auto chars = getArray<char>(1 << 20);
            return std::string(chars.begin(), chars.end());
        }

        /** \brief Throws unless every byte was read (a file with trailing data is not what it claims). */
        void expectEnd() const;

        [[noreturn]] void fail(const std::string& what) const;

        const std::string& path() const { return path_; }

      private:
        void getBytes(void* data, std::size_t size);
        std::string path_, kind_;
        std::vector<char> payload_;
        std::size_t offset_ = 0;
        std::uint32_t version_ = 0;
    };
}  // namespace ompl_hnt
