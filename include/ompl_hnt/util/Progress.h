#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace ompl_hnt
{
    /** \brief A progress bar with rate and ETA on stderr, drawn only when stderr is a terminal (so logs and
        CI stay clean). add() is thread-safe and cheap; the bar redraws at most ten times a second. */
    class Progress
    {
      public:
        Progress(std::string label, std::size_t total);
        Progress(std::string label, std::size_t total, bool enabled);
        ~Progress();
        Progress(const Progress&) = delete;
        Progress& operator=(const Progress&) = delete;

        void add(std::size_t n = 1);
        /** \brief Extra text after the bar, e.g. current loss values. */
        void setStatus(const std::string& status);
        /** \brief Draws the final state and ends the line (also done by the destructor). */
        void finish();

        static bool stderrIsTerminal();

      private:
        void draw(bool final);

        std::string label_;
        std::size_t total_;
        bool enabled_;
        bool finished_ = false;
        std::atomic<std::size_t> done_{0};
        std::chrono::steady_clock::time_point start_, lastDraw_;
        std::string status_;
        std::mutex mutex_;
    };
}  // namespace ompl_hnt
