// parallelFor and the thread pool under it: every index once, on one or more threads, loop after loop on the same
// workers, and the first exception rethrown.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "arena/core/parallel.hpp"
#include "core/parallel.hpp"

namespace arena {
namespace {

TEST(ParallelFor, CallsEveryIndexOnceWhateverTheThreadCount) {
  for (int threads : {1, 2, 3, 8}) {
    std::vector<std::atomic<int>> calls(257);
    parallelFor(calls.size(), threads, [&](std::size_t i) { ++calls[i]; });
    for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i].load(), 1) << i << ", " << threads << " threads";
  }
  int called = 0;
  parallelFor(0, 4, [&](std::size_t) { ++called; });
  EXPECT_EQ(called, 0);
}

TEST(ParallelFor, TheFirstExceptionIsRethrownAndTheRestSkipped) {
  for (int threads : {1, 2}) {
    std::atomic<int> started{0};
    EXPECT_THROW(parallelFor(200, threads,
                             [&](std::size_t i) {
                               ++started;
                               if (i == 3) throw std::runtime_error("item 3");
                               std::this_thread::sleep_for(std::chrono::milliseconds(1));
                             }),
                 std::runtime_error);
    if (threads == 1)
      EXPECT_EQ(started.load(), 4);
    else
      EXPECT_LT(started.load(), 100);
  }
}

TEST(ThreadPool, LoopAfterLoopOnTheSameWorkersEveryIndexOnce) {
  for (int threads : {1, 2, 4}) {
    detail::ThreadPool pool(threads);
    std::vector<std::atomic<int>> calls(97);
    std::atomic<long> sum{0};
    for (int loop = 0; loop < 300; ++loop) {
      const std::size_t count = static_cast<std::size_t>(loop % 97);  // 0, 1, and fewer items than threads too
      pool.run(count, [&](std::size_t i) {
        ++calls[i];
        sum += static_cast<long>(i);
      });
    }
    // Index i is in the loops whose count exceeds it: 300 loops of counts 0..96 three times, then 0..8.
    long expected_sum = 0;
    for (std::size_t i = 0; i < calls.size(); ++i) {
      const int index = static_cast<int>(i);
      const int expected = 3 * (96 - index) + (index < 8 ? 8 - index : 0);
      EXPECT_EQ(calls[i].load(), expected) << "index " << i << ", " << threads << " threads";
      expected_sum += static_cast<long>(i) * expected;
    }
    EXPECT_EQ(sum.load(), expected_sum);
  }
}

TEST(ThreadPool, AnExceptionEndsItsLoopOnlyAndTheNextLoopRunsWhole) {
  detail::ThreadPool pool(2);
  EXPECT_THROW(pool.run(50, [](std::size_t i) { if (i == 7) throw std::runtime_error("item 7"); }),
               std::runtime_error);
  std::vector<std::atomic<int>> calls(50);
  pool.run(calls.size(), [&](std::size_t i) { ++calls[i]; });
  for (std::size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i].load(), 1) << i;
}

}  // namespace
}  // namespace arena
