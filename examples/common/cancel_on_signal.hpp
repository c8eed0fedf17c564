#pragma once
// SIGINT, SIGTERM and SIGHUP turned into a cancel flag that the render loop and the image
// writer poll (whitted::RenderOptions::cancel, ImageFile::write), so that a killed program
// removes its temporary file and exits with 128 + the signal's number, as shells expect.

#include <atomic>
#include <csignal>

namespace whitted::cli {

class CancelOnSignal {
public:
    CancelOnSignal() {
        struct sigaction action {};
        action.sa_handler = &CancelOnSignal::handle;
        sigemptyset(&action.sa_mask);
        action.sa_flags = 0;  // no SA_RESTART: a blocking write returns EINTR and sees the flag
        for (int signal : signals) sigaction(signal, &action, nullptr);
    }
    ~CancelOnSignal() {
        for (int signal : signals) std::signal(signal, SIG_DFL);
    }
    CancelOnSignal(const CancelOnSignal&) = delete;
    CancelOnSignal& operator=(const CancelOnSignal&) = delete;

    /// The flag to hand to RenderOptions::cancel and ImageFile::write.
    static const std::atomic<bool>* flag() { return &raised_; }
    static bool raised() { return raised_.load(std::memory_order_relaxed); }
    /// The exit status for the signal received (128 + its number).
    static int exit_status() { return 128 + signal_.load(std::memory_order_relaxed); }

private:
    static constexpr int signals[] = {SIGINT, SIGTERM, SIGHUP};
    static void handle(int signal) {
        // Only lock-free atomics: all a signal handler may touch.
        signal_.store(signal, std::memory_order_relaxed);
        raised_.store(true, std::memory_order_relaxed);
    }
    static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);
    static inline std::atomic<bool> raised_{false};
    static inline std::atomic<int> signal_{0};
};

}  // namespace whitted::cli
