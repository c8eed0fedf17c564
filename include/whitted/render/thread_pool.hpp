#pragma once
// A pool of worker threads that the render loop reuses from frame to frame: starting threads for
// every frame costs time and heap allocations, which a real-time viewer should not pay.
//
// `run(count, job)` calls job(i) for i = 0 … count − 1 on count threads — the caller is thread 0 —
// and returns when all have finished. Calls are serialised; jobs must not throw.

#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <thread>
#include <vector>

namespace whitted {

class ThreadPool {
public:
    /// `helpers` threads besides the caller.
    explicit ThreadPool(int helpers) {
        threads_.reserve(std::size_t(helpers > 0 ? helpers : 0));
        for (int i = 1; i <= helpers; ++i) threads_.emplace_back([this, i] { work(i); });
    }
    ~ThreadPool() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            stop_ = true;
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
            remaining_ = count - 1;
            ++generation_;
        }
        if (count > 1) start_.notify_all();
        job(0);
        std::unique_lock<std::mutex> lock(mutex_);
        done_.wait(lock, [this] { return remaining_ == 0; });
    }

    /// One pool for the process, with a helper per hardware thread beyond the first.
    static ThreadPool& shared() {
        static ThreadPool pool(int(std::thread::hardware_concurrency()) - 1);
        return pool;
    }

private:
    void work(int index) {
        std::uint64_t seen = 0;
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            start_.wait(lock, [&] { return stop_ || generation_ != seen; });
            if (stop_) return;
            seen = generation_;
            if (index >= participants_) continue;
            void* job = job_;
            void (*call)(void*, int) = call_;
            lock.unlock();
            call(job, index);
            lock.lock();
            if (--remaining_ == 0) done_.notify_all();
        }
    }

    std::mutex run_mutex_;  // one run at a time
    std::mutex mutex_;
    std::condition_variable start_, done_;
    std::uint64_t generation_ = 0;
    int participants_ = 0;
    int remaining_ = 0;
    bool stop_ = false;
    void* job_ = nullptr;
    void (*call_)(void*, int) = nullptr;
    std::vector<std::thread> threads_;
};

}  // namespace whitted
