#pragma once
// Internal: the library's one thread pool. parallelFor (arena/core/parallel.hpp) runs one loop on a pool of its
// own; NSGA-II keeps one pool for a whole run and runs a loop per generation on it.

#include <cstddef>
#include <functional>
#include <memory>

namespace arena::detail {

/// threads - 1 worker threads, started once, that run loops together with the calling thread.
class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Calls body(i) for every i in [0, count), on the workers and the calling thread, each taking the next index;
  /// returns when every call has returned. The first exception a call throws is rethrown then; the remaining
  /// items are skipped. Not reentrant: one loop at a time.
  void run(std::size_t count, const std::function<void(std::size_t)>& body);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace arena::detail
