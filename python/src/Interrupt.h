#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <chrono>
#include <optional>
#include <thread>

// Ctrl-C while the GIL is released: long C++ work (a training, a plan) asks requested() between its steps,
// which now and then runs Python's signal handlers; the KeyboardInterrupt they raise, or a callback's
// exception, is kept and raised when the work has stopped.
namespace ompl_hnt::python
{
    namespace py = pybind11;

    class Interrupt
    {
      public:
        /** Whether the work should stop. On the thread that made this (the caller's, which released the GIL),
            asks Python's signal handlers at most every kPeriod; other threads only see the answer. */
        bool requested()
        {
            if (stop_.load(std::memory_order_relaxed) || std::this_thread::get_id() != owner_)
                return stop_.load(std::memory_order_relaxed);
            const auto now = std::chrono::steady_clock::now();
            if (now - last_ < kPeriod)
                return false;
            last_ = now;
            py::gil_scoped_acquire acquire;
            if (PyErr_CheckSignals() != 0)
                raise(py::error_already_set());
            return stop_.load(std::memory_order_relaxed);
        }

        /** Keeps \e e (a callback's exception, with the GIL held) to be raised afterwards; the work stops at
           its next check. */
        void raise(py::error_already_set e)
        {
            if (!raised_)
                raised_.emplace(std::move(e));
            stop_ = true;
        }

        bool pending() const { return stop_.load(std::memory_order_relaxed); }

        /** Raises what was kept, if anything (with the GIL held). */
        void rethrow()
        {
            if (raised_)
                throw std::move(*raised_);
        }

      private:
        static constexpr std::chrono::milliseconds kPeriod{20};
        const std::thread::id owner_ = std::this_thread::get_id();
        std::atomic<bool> stop_{false};
        std::optional<py::error_already_set> raised_;
        std::chrono::steady_clock::time_point last_{};
    };
}  // namespace ompl_hnt::python
