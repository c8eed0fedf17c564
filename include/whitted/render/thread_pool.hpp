#pragma once
// A pool of worker threads that the render loop reuses from frame to frame: starting threads for
// every frame costs time and heap allocations, which a real-time viewer should not pay.
//
// `run(count, job)` calls job(i) for i = 0 … count − 1 on count threads — the caller is thread 0 —
// and returns when all have finished. Calls are serialised; jobs must not throw.
//
// Waking a sleeping thread goes through the kernel and, in a virtual machine, through the host:
// on this project's machine that cost about a tenth of a 9 ms frame, twice per frame (start and
// finish). So a helper that finished a job spins for a short while (`spin_time`) before it
// sleeps, and so does the caller waiting for the helpers: a viewer's next frame, or the last
// tile of this one, usually comes within that window. Idle longer, the threads block on
// condition variables and cost nothing.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

#include "../math/lanes/neon.hpp"
#include "../math/lanes/x86.hpp"

namespace whitted {

class ThreadPool {
public:
    /// How long a thread polls for work (or for the helpers to finish) before it blocks.
    static constexpr std::chrono::microseconds spin_time{2000};

    /// `helpers` threads besides the caller.
    explicit ThreadPool(int helpers) {
        threads_.reserve(std::size_t(helpers > 0 ? helpers : 0));
        for (int i = 1; i <= helpers; ++i) threads_.emplace_back([this, i] { work(i); });
    }
    ~ThreadPool() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_.store(true);
        }
        start_.notify_all();
        for (std::thread& t : threads_) t.join();
    }
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    /// The most threads a run can use (helpers plus the caller).
    int capacity() const { return int(threads_.size()) + 1; }

    template <class Job>
    void run(int count, Job& job) {
        std::lock_guard<std::mutex> serial(run_mutex_);
        count = count < 1 ? 1 : (count > capacity() ? capacity() : count);
        {
            std::lock_guard<std::mutex> lock(mutex_);
            job_ = &job;
            call_ = [](void* j, int i) { (*static_cast<Job*>(j))(i); };
            participants_ = count;
            remaining_.store(count - 1, std::memory_order_relaxed);
            generation_.fetch_add(1, std::memory_order_release);
        }
        if (count > 1) start_.notify_all();
        job(0);
        if (spin_until([this] { return remaining_.load(std::memory_order_acquire) == 0; })) return;
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [this] { return remaining_.load(std::memory_order_acquire) == 0; });
    }

    /// One pool for the process, with a helper per hardware thread beyond the first.
    static ThreadPool& shared() {
        static ThreadPool pool(int(std::thread::hardware_concurrency()) - 1);
        return pool;
    }

private:
    /// Polls `ready` for up to spin_time; whether it became true.
    template <class Ready>
    static bool spin_until(Ready&& ready) {
        const auto deadline = std::chrono::steady_clock::now() + spin_time;
        for (;;) {
            for (int i = 0; i < 64; ++i) {
                if (ready()) return true;
#if WHITTED_X86
                x86::cpu_relax();
#elif WHITTED_NEON
                neon::cpu_relax();
#endif
            }
            if (std::chrono::steady_clock::now() > deadline) return false;
        }
    }

    void work(int index) {
        std::uint64_t seen = 0;
        for (;;) {
            spin_until([&] { return stop_.load(std::memory_order_relaxed) || generation_.load(std::memory_order_acquire) != seen; });
            void* job = nullptr;
            void (*call)(void*, int) = nullptr;
            {
                std::unique_lock<std::mutex> lock(mutex_);
                start_.wait(lock, [&] { return stop_.load() || generation_.load() != seen; });
                if (stop_.load()) return;
                seen = generation_.load();
                if (index >= participants_) continue;
                job = job_;
                call = call_;
            }
            call(job, index);
            if (remaining_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
                std::lock_guard<std::mutex> lock(mutex_);  // the caller may be about to wait
                done_.notify_all();
            }
        }
    }

    std::mutex run_mutex_;  // one run at a time
    std::mutex mutex_;
    std::condition_variable start_, done_;
    std::atomic<std::uint64_t> generation_{0};
    std::atomic<int> remaining_{0};
    std::atomic<bool> stop_{false};
    int participants_ = 0;
    void* job_ = nullptr;
    void (*call_)(void*, int) = nullptr;
    std::vector<std::thread> threads_;
};

}  // namespace whitted
