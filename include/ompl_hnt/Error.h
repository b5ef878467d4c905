#pragma once

#include <stdexcept>
#include <string>

namespace ompl_hnt
{
    /** \brief Base class of every exception the ompl_hnt library throws on bad input.
        Catch this to handle all of them; the message always names what was wrong. */
    class Error : public std::runtime_error
    {
      public:
        using std::runtime_error::runtime_error;
    };

    /** \brief A file that cannot be read or is malformed (scene, map, mesh, model ...).
        The message reads "path[:line]: what is wrong". */
    class FileError : public Error
    {
      public:
        FileError(const std::string& path, const std::string& what, int line = 0)
            : Error(path + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + what),
              path_(path),
              line_(line)
        {
        }

        /** \brief The offending file. */
        const std::string& path() const { return path_; }

        /** \brief The 1-based line of the problem, or 0 when it is not tied to a line. */
        int line() const { return line_; }

      private:
        std::string path_;
        int line_;
    };

    /** \brief A value that is out of range, of the wrong dimension, not finite, or otherwise unusable
        (a start in collision, inverted bounds, an unknown generator parameter ...). */
    class ArgumentError : public Error
    {
      public:
        using Error::Error;
    };
}  // namespace ompl_hnt
