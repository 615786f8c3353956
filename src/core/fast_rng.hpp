#pragma once
// Internal: MT19937-64 with its outputs made a block at a time, the random source of NSGA-II's variation. The
// plain version is std::mt19937_64: same seeding, same output sequence (tests/core/test_fast_rng.cpp compares
// them bit for bit). It stays because the plan is slower by more than 2 % with std::mt19937_64 in its place:
// bench/bench_plan (examples/powerline.yaml, --threads 1) run under taskset -c 1 on the two builds in turn.

#include <cstdint>

namespace arena::detail {

/// MT19937-64 (Matsumoto & Nishimura; Nishimura 2000): a refill updates the 312 words of state and tempers them
/// into a buffer in one pass, so that a draw is one load and a compare.
class BlockMt19937_64 {
 public:
  static constexpr int kState = 312, kShift = 156;

  explicit BlockMt19937_64(std::uint64_t seed) {
    state_[0] = seed;
    for (int i = 1; i < kState; ++i)
      state_[i] = 6364136223846793005ULL * (state_[i - 1] ^ (state_[i - 1] >> 62)) + static_cast<std::uint64_t>(i);
  }

  std::uint64_t operator()() {
    if (next_ == kState) refill();
    return output_[next_++];
  }

 private:
  static constexpr std::uint64_t kMatrix = 0xB5026F5AA96619E9ULL;
  static constexpr std::uint64_t kUpper = 0xFFFFFFFF80000000ULL, kLower = 0x7FFFFFFFULL;

  static std::uint64_t twist(std::uint64_t a, std::uint64_t b, std::uint64_t far) {
    const std::uint64_t x = (a & kUpper) | (b & kLower);
    return far ^ (x >> 1) ^ ((0 - (x & 1u)) & kMatrix);
  }
  static std::uint64_t temper(std::uint64_t z) {
    z ^= (z >> 29) & 0x5555555555555555ULL;
    z ^= (z << 17) & 0x71D67FFFEDA60000ULL;
    z ^= (z << 37) & 0xFFF7EEE000000000ULL;
    return z ^ (z >> 43);
  }

  void refill() {
    // Word i takes word i + 156 (not yet updated) in the first half, word i - 156 (updated) in the second.
    int i = 0;
    for (; i < kState - kShift; ++i) state_[i] = twist(state_[i], state_[i + 1], state_[i + kShift]);
    for (; i < kState - 1; ++i) state_[i] = twist(state_[i], state_[i + 1], state_[i - (kState - kShift)]);
    state_[kState - 1] = twist(state_[kState - 1], state_[0], state_[kShift - 1]);
    for (int k = 0; k < kState; ++k) output_[k] = temper(state_[k]);
    next_ = 0;
  }

  std::uint64_t state_[kState];
  std::uint64_t output_[kState];
  int next_ = kState;
};

}  // namespace arena::detail
