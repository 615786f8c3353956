// parallelFor: every index once, on one or more threads, and the first exception rethrown.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "arena/core/parallel.hpp"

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

}  // namespace
}  // namespace arena
