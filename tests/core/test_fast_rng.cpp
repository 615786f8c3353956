// BlockMt19937_64 (src/core/fast_rng.hpp) against its plain version, std::mt19937_64: the same outputs, bit for
// bit, across several refills of the state and for seeds with few and many bits set.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "core/fast_rng.hpp"

namespace {

TEST(BlockMt19937_64, SameSequenceAsStdMt19937_64) {
  for (const std::uint64_t seed : {0ULL, 1ULL, 42ULL, 5489ULL, 0x9E3779B97F4A7C15ULL, 0xFFFFFFFFFFFFFFFFULL}) {
    arena::detail::BlockMt19937_64 block(seed);
    std::mt19937_64 plain(seed);
    for (int k = 0; k < 10 * arena::detail::BlockMt19937_64::kState + 7; ++k)
      ASSERT_EQ(block(), plain()) << "seed " << seed << " draw " << k;
  }
}

TEST(BlockMt19937_64, TheStandardsTenThousandthOutput) {
  // C++11 [rand.predef]: the 10000th consecutive invocation of a default-constructed mt19937_64 (seed 5489)
  // produces 9981545732273789042, an oracle independent of any library.
  arena::detail::BlockMt19937_64 block(5489u);
  std::uint64_t value = 0;
  for (int k = 0; k < 10000; ++k) value = block();
  EXPECT_EQ(value, 9981545732273789042ULL);
}

}  // namespace
