#pragma once
// SIGINT, SIGTERM and SIGHUP turned into a cancel flag that the render loop and the image
// writer poll (whitted::RenderOptions::cancel, ImageFile::write), so that a killed program
// removes its temporary file and exits with 128 + the signal's number, as shells expect.
//
// The flag is answered within milliseconds everywhere but inside the few encoders that take a
// whole image in one call (OpenImageIO's WebP, JPEG 2000, GIF and IFF writers). For those a
// watchdog is the last resort: a signal the program has not answered after `grace`, it removes
// the temporaries of the files being written (abandon_files_in_flight) and ends the process.

#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include <whitted/io/atomic_file.hpp>

namespace whitted::cli {

class CancelOnSignal {
public:
    /// `program` names the messages of the last resort.
    explicit CancelOnSignal(const char* program, std::chrono::milliseconds grace = std::chrono::milliseconds(250))
        : program_(program), grace_(grace) {
        if (::pipe2(wake_, O_CLOEXEC) == 0) {
            wake_write_.store(wake_[1], std::memory_order_relaxed);
            watchdog_ = std::thread([this] { watch(); });
        }
        struct sigaction action {};
        action.sa_handler = &CancelOnSignal::handle;
        sigemptyset(&action.sa_mask);
        action.sa_flags = 0;  // no SA_RESTART: a blocking write returns EINTR and sees the flag
        for (int signal : signals) sigaction(signal, &action, nullptr);
    }
    ~CancelOnSignal() {
        for (int signal : signals) std::signal(signal, SIG_DFL);
        wake_write_.store(-1, std::memory_order_relaxed);
        if (watchdog_.joinable()) {
            const char stop = 0;
            while (::write(wake_[1], &stop, 1) < 0 && errno == EINTR) {
            }
            watchdog_.join();
        }
        if (wake_[0] >= 0) {
            ::close(wake_[0]);
            ::close(wake_[1]);
        }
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
        // Only lock-free atomics and write(2): all a signal handler may touch.
        signal_.store(signal, std::memory_order_relaxed);
        raised_.store(true, std::memory_order_relaxed);
        const int saved = errno;
        if (const int fd = wake_write_.load(std::memory_order_relaxed); fd >= 0) {
            const char wake = 1;
            [[maybe_unused]] const ssize_t n = ::write(fd, &wake, 1);
        }
        errno = saved;
    }

    /// Waits for a signal (a byte 1) or the end (a byte 0). After a signal, if the program has
    /// not ended within the grace period, nothing of it can be waited for: its files' temporaries
    /// go, and so does the process.
    void watch() {
        char byte = 0;
        for (;;) {
            const ssize_t n = ::read(wake_[0], &byte, 1);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0 || byte == 0) return;
            break;
        }
        pollfd end{wake_[0], POLLIN, 0};
        const auto deadline = std::chrono::steady_clock::now() + grace_;
        for (;;) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
            if (left.count() <= 0) break;
            const int ready = ::poll(&end, 1, int(left.count()));
            if (ready < 0 && errno == EINTR) continue;
            if (ready > 0) {
                if (::read(wake_[0], &byte, 1) == 1 && byte == 0) return;  // the program is ending on its own
                continue;  // another signal
            }
            if (ready == 0) break;
        }
        for (const std::filesystem::path& lost : abandon_files_in_flight())
            std::fprintf(stderr, "%s: interrupted by a signal; '%s' was not written\n", program_, lost.c_str());
        std::fflush(stderr);
        std::_Exit(exit_status());
    }

    static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);
    static inline std::atomic<bool> raised_{false};
    static inline std::atomic<int> signal_{0};
    static inline std::atomic<int> wake_write_{-1};  ///< where the handler wakes the watchdog

    const char* program_;
    std::chrono::milliseconds grace_;
    int wake_[2] = {-1, -1};
    std::thread watchdog_;
};

}  // namespace whitted::cli
