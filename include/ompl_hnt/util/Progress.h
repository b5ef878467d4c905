#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace ompl_hnt
{
    /** \brief Progress with rate and ETA on stderr: on a terminal a bar redrawn at most ten times a second;
        otherwise (a log file, CI) a plain line every few seconds and one at the end, so logs show that long
        work moves. add() is thread-safe and cheap. */
    class Progress
    {
      public:
        /** \brief Reports progress (bar or lines, by what stderr is). */
        Progress(std::string label, std::size_t total);
        /** \brief Reports nothing unless \e enabled. */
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
        bool terminal_;
        bool finished_ = false;
        std::atomic<std::size_t> done_{0};
        std::chrono::steady_clock::time_point start_, lastDraw_;
        std::string status_;
        std::mutex mutex_;
    };
}  // namespace ompl_hnt
