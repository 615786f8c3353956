#include "arena/core/parallel.hpp"

#include "core/parallel.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace arena {
namespace detail {

namespace {

/// One step of a wait: a pause instruction, and every 64th step a yield, so that a spinning thread gives its core
/// away when the machine is busy with other work.
void pause(int step) {
  if ((step & 63) == 63) {
    std::this_thread::yield();
    return;
  }
#if defined(__SSE2__)
  _mm_pause();
#else
  std::this_thread::yield();
#endif
}

}  // namespace

// Between loops the workers spin for kSpins steps before they sleep on a condition variable, and the caller
// spins as long before it sleeps until they are done. NSGA-II runs one short loop per generation (the offspring's
// evaluations), and a sleep and a wake-up per worker and loop would be a large share of it: without the spin the
// plan on two threads is slower by more than 2 % (bench/bench_plan --threads 2, the two builds run in turn).
// Spinning only pays when every thread has a core; with more threads than cores it starves them.
struct ThreadPool::State {
  explicit State(int threads)
      : spins(static_cast<unsigned>(threads) <= std::max(1u, std::thread::hardware_concurrency()) ? kSpins : 0) {}

  static constexpr int kSpins = 1000;
  const int spins;

  // The loop being run.
  const std::function<void(std::size_t)>* body = nullptr;
  std::size_t count = 0;
  std::atomic<std::size_t> next{0};
  std::mutex error_lock;
  std::exception_ptr error;

  // Workers wait for a new epoch (a loop) or stop; busy counts those still in the current loop.
  std::vector<std::thread> workers;
  std::mutex lock;
  std::condition_variable start, done;
  std::atomic<std::uint64_t> epoch{0};
  std::atomic<std::size_t> busy{0};
  std::atomic<bool> stop{false};

  void work() {
    while (true) {
      const std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= count) return;
      try {
        (*body)(i);
      } catch (...) {
        std::lock_guard<std::mutex> guard(error_lock);
        if (!error) error = std::current_exception();
        next.store(count, std::memory_order_relaxed);
      }
    }
  }

  void workerLoop() {
    std::uint64_t seen = 0;
    while (true) {
      auto fresh = [&] {
        return stop.load(std::memory_order_acquire) || epoch.load(std::memory_order_acquire) != seen;
      };
      for (int spin = 0; spin < spins && !fresh(); ++spin) pause(spin);
      if (!fresh()) {
        std::unique_lock<std::mutex> guard(lock);
        start.wait(guard, fresh);
      }
      if (stop.load(std::memory_order_acquire)) return;
      seen = epoch.load(std::memory_order_acquire);
      work();
      if (busy.fetch_sub(1, std::memory_order_acq_rel) == 1) {
        std::lock_guard<std::mutex> guard(lock);  // (no lost wake-up for the caller about to sleep)
        done.notify_one();
      }
    }
  }
};

ThreadPool::ThreadPool(int threads) : state_(std::make_unique<State>(threads)) {
  for (int t = 1; t < threads; ++t) state_->workers.emplace_back([this] { state_->workerLoop(); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> guard(state_->lock);
    state_->stop.store(true, std::memory_order_release);
  }
  state_->start.notify_all();
  for (auto& worker : state_->workers) worker.join();
}

void ThreadPool::run(std::size_t count, const std::function<void(std::size_t)>& body) {
  State& s = *state_;
  s.body = &body;
  s.count = count;
  s.next.store(0, std::memory_order_relaxed);
  s.error = nullptr;
  if (!s.workers.empty()) {
    s.busy.store(s.workers.size(), std::memory_order_relaxed);
    {
      std::lock_guard<std::mutex> guard(s.lock);  // (no lost wake-up for a worker about to sleep)
      s.epoch.fetch_add(1, std::memory_order_release);
    }
    s.start.notify_all();
  }
  s.work();
  if (!s.workers.empty()) {
    for (int spin = 0; spin < s.spins && s.busy.load(std::memory_order_acquire) != 0; ++spin) pause(spin);
    if (s.busy.load(std::memory_order_acquire) != 0) {
      std::unique_lock<std::mutex> guard(s.lock);
      s.done.wait(guard, [&] { return s.busy.load(std::memory_order_acquire) == 0; });
    }
  }
  if (s.error) std::rethrow_exception(s.error);
}

}  // namespace detail

void parallelFor(std::size_t count, int threads, const std::function<void(std::size_t)>& body) {
  const auto used = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), count));
  detail::ThreadPool pool(used);
  pool.run(count, body);
}

}  // namespace arena
