#include "ompl_hnt/util/Progress.h"

#include <unistd.h>

#include <cstdio>

namespace ompl_hnt
{
    namespace
    {
        constexpr auto kBarRedraw = std::chrono::milliseconds(100);
        constexpr auto kLineEvery = std::chrono::seconds(5);
    }  // namespace

    Progress::Progress(std::string label, std::size_t total) : Progress(std::move(label), total, true) {}

    Progress::Progress(std::string label, std::size_t total, bool enabled)
        : label_(std::move(label)),
          total_(total),
          enabled_(enabled),
          terminal_(stderrIsTerminal()),
          start_(std::chrono::steady_clock::now())
    {
        lastDraw_ = start_;
    }

    Progress::~Progress()
    {
        finish();
    }

    bool Progress::stderrIsTerminal()
    {
        return ::isatty(STDERR_FILENO) == 1;
    }

    void Progress::add(std::size_t n)
    {
        done_ += n;
        if (!enabled_)
            return;
        const auto now = std::chrono::steady_clock::now();
        std::unique_lock<std::mutex> lock(mutex_, std::try_to_lock);
        const std::chrono::milliseconds every = terminal_ ? kBarRedraw : kLineEvery;
        if (lock.owns_lock() && now - lastDraw_ > every)
        {
            lastDraw_ = now;
            draw(false);
        }
    }

    void Progress::setStatus(const std::string& status)
    {
        std::lock_guard<std::mutex> lock(mutex_);
        status_ = status;
    }

    void Progress::finish()
    {
        std::lock_guard<std::mutex> lock(mutex_);
        if (finished_ || !enabled_)
            return;
        finished_ = true;
        draw(true);
    }

    void Progress::draw(bool final)
    {
        const std::size_t done = std::min(done_.load(), total_);
        const double fraction = total_ ? static_cast<double>(done) / static_cast<double>(total_) : 1.0;
        const double elapsed =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double eta = fraction > 0 ? elapsed * (1.0 - fraction) / fraction : 0.0;
        if (!terminal_)
        {
            std::fprintf(stderr, "%s: %3.0f%% %zu/%zu %.1fs%s%s %s\n", label_.c_str(), 100.0 * fraction, done,
                         total_, elapsed, final ? "" : " eta ",
                         final ? "" : std::to_string(static_cast<int>(eta)).append("s").c_str(),
                         status_.c_str());
            std::fflush(stderr);
            return;
        }
        constexpr int kWidth = 30;
        const int filled = static_cast<int>(fraction * kWidth);
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.resize(kWidth, '.');
        std::fprintf(stderr, "\r%s [%s] %3.0f%% %zu/%zu %.1fs%s%s %s\033[K%s", label_.c_str(), bar.c_str(),
                     100.0 * fraction, done, total_, elapsed, final ? "" : " eta ",
                     final ? "" : std::to_string(static_cast<int>(eta)).append("s").c_str(), status_.c_str(),
                     final ? "\n" : "");
        std::fflush(stderr);
    }
}  // namespace ompl_hnt
