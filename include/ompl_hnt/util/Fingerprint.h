#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <type_traits>

namespace ompl_hnt
{
    /** \brief A 64-bit FNV-1a hash built from values in order: what a file records to say which inputs it
        was made from (not a security hash). Numbers are hashed as their bytes in the machine's order. */
    class Fingerprint
    {
      public:
        void addBytes(const void* data, std::size_t size)
        {
            const auto* bytes = static_cast<const unsigned char*>(data);
            for (std::size_t i = 0; i < size; ++i)
            {
                hash_ ^= bytes[i];
                hash_ *= 1099511628211ull;
            }
        }

        template <typename T>
        Fingerprint& add(const T& value)
        {
            static_assert(std::is_trivially_copyable<T>::value, "add() takes plain values");
            addBytes(&value, sizeof(T));
            return *this;
        }

        /** \brief The length first, so "ab" + "c" differs from "a" + "bc". */
        Fingerprint& add(const std::string& text)
        {
            add<std::uint64_t>(text.size());
            addBytes(text.data(), text.size());
            return *this;
        }

        std::uint64_t value() const { return hash_; }

      private:
        std::uint64_t hash_ = 1469598103934665603ull;
    };
}  // namespace ompl_hnt
