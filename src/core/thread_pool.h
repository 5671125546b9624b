// A fixed set of worker threads that run an indexed loop ("task i of n") to completion.
// Tasks are taken from an atomic counter, so the work split is dynamic, but each task writes only
// its own output: results do not depend on the thread count.
#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>
#include <vector>

namespace paprsek {

// What ThreadPool::run calls: a reference to any callable taking (task, worker), which neither
// owns nor allocates (a std::function allocates for a lambda that captures more than two
// references: one allocation a frame in the CPU ID pass, found by the allocation test). The
// callable must outlive the run() it is passed to, as a lambda written in the call does.
class TaskRef {
  public:
    template <class F, class = std::enable_if_t<!std::is_same_v<std::decay_t<F>, TaskRef>>>
    TaskRef(F&& f) noexcept  // NOLINT(google-explicit-constructor): a lambda converts to it
        : object_(const_cast<void*>(static_cast<const void*>(std::addressof(f)))),
          call_([](void* object, std::size_t task, unsigned worker) {
              (*static_cast<std::remove_reference_t<F>*>(object))(task, worker);
          }) {}
    void operator()(std::size_t task, unsigned worker) const { call_(object_, task, worker); }

  private:
    void* object_;
    void (*call_)(void*, std::size_t, unsigned);
};

class ThreadPool {
  public:
    // threads == 0 picks std::thread::hardware_concurrency().
    explicit ThreadPool(unsigned threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    unsigned size() const { return unsigned(workers_.size()) + 1; }
    // Runs fn(task, worker) for task in [0, count); the calling thread works too (worker 0).
    // Returns when all tasks are done; rethrows the first exception a task threw.
    void run(std::size_t count, TaskRef fn);
    // The share of the latest job's tasks taken so far, 0 to 1 (1 before any job): for a
    // progress display, read from any thread while run() works.
    double progress() const {
        const std::size_t count = progressCount_.load(std::memory_order_relaxed);
        if (count == 0) return 1.0;
        const std::size_t taken = next_.load(std::memory_order_relaxed);
        return taken >= count ? 1.0 : double(taken) / double(count);
    }

  private:
    void workerLoop(unsigned worker);
    void drain(unsigned worker);

    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_;
    std::condition_variable done_;
    const TaskRef* job_ = nullptr;
    std::size_t count_ = 0;
    std::atomic<std::size_t> next_{0};
    std::atomic<std::size_t> progressCount_{0};  // count_, for progress() from other threads
    unsigned busy_ = 0;
    std::size_t generation_ = 0;
    bool stop_ = false;
    std::exception_ptr error_;
};

}  // namespace paprsek
