#pragma once
// Internal to the optimiser (not installed): the random source and the variation operators of NSGA-II, with the
// semantics of pagmo2 2.18's sbx_crossover_impl and polynomial_mutation_impl. Header-only so that the tests can
// compare them with pagmo's operators directly.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "core/fast_rng.hpp"
#include "optimize/distribution_exponent.hpp"

namespace arena::optimize_detail {

/// Random numbers from one MT19937-64 stream. Draws are done by hand rather than through the standard
/// distributions, so that a seed gives the same run with every standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1) from the 53 high bits of one draw.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  /// A uniform in [0, 1) (the 53 high bits) and a fair coin (the lowest bit) from one draw.
  double uniformAndCoin(bool& coin) {
    const std::uint64_t bits = engine_();
    coin = (bits & 1u) != 0;
    return static_cast<double>(bits >> 11) * 0x1.0p-53;
  }

  /// 64 random bits.
  std::uint64_t bits() { return engine_(); }

  /// A fair coin: one bit of a buffered 64-bit word per call.
  bool coin() {
    if (bits_left_ == 0) {
      bits_ = engine_();
      bits_left_ = 64;
    }
    const bool heads = (bits_ & 1u) != 0;
    bits_ >>= 1;
    --bits_left_;
    return heads;
  }

  /// Uniform integer in [0, n), 0 < n <= 2^32 (Lemire's multiply-and-reject: unbiased).
  std::uint32_t below(std::uint32_t n) {
    std::uint64_t product = (engine_() >> 32) * static_cast<std::uint64_t>(n);
    auto low = static_cast<std::uint32_t>(product);
    if (low < n) {
      const std::uint32_t threshold = static_cast<std::uint32_t>(-n) % n;
      while (low < threshold) {
        product = (engine_() >> 32) * static_cast<std::uint64_t>(n);
        low = static_cast<std::uint32_t>(product);
      }
    }
    return static_cast<std::uint32_t>(product >> 32);
  }

  /// Fisher-Yates shuffle.
  void shuffle(std::uint32_t* values, std::size_t count) {
    for (std::size_t i = count; i > 1; --i) std::swap(values[i - 1], values[below(static_cast<std::uint32_t>(i))]);
  }

 private:
  detail::BlockMt19937_64 engine_;
  std::uint64_t bits_ = 0;
  int bits_left_ = 0;
};

struct VariationSettings {
  double crossover_probability = 0.95;  ///< cr
  double crossover_distribution = 10.0; ///< eta_c
  double mutation_probability = 0.01;   ///< m, per variable
  double mutation_distribution = 50.0;  ///< eta_m
};

/// SBX crossover and polynomial mutation on box-bounded real vectors.
class Variation {
 public:
  Variation(const VariationSettings& settings, const double* lower, const double* upper, std::size_t dimension)
      : lower_(lower),
        upper_(upper),
        dimension_(dimension),
        crossover_probability_(settings.crossover_probability),
        mutation_probability_(settings.mutation_probability),
        crossover_exponent_(settings.crossover_distribution),
        mutation_exponent_(settings.mutation_distribution),
        mutation_log_complement_(std::log1p(-settings.mutation_probability)),
        none_mutated_(std::exp(static_cast<double>(dimension) * mutation_log_complement_)) {}

  /// Simulated binary crossover (Deb & Agrawal 1995) as pagmo 2.18 applies it. With probability cr the pair
  /// is crossed: each variable then with probability 1/2, if the parents differ by more than 1e-14 and the
  /// bounds differ. One uniform u per variable; the lower child from the spread factor bounded by the lower
  /// bound, the upper child from the one bounded by the upper bound; both clipped to the bounds and handed to
  /// the two children in random order. Otherwise the children are copies of the parents.
  void crossover(const double* parent1, const double* parent2, double* child1, double* child2,
                 Random& random) const {
    std::memcpy(child1, parent1, dimension_ * sizeof(double));
    std::memcpy(child2, parent2, dimension_ * sizeof(double));
    if (!(random.uniform() < crossover_probability_)) return;
    // The variables crossed (probability 1/2 each) are the set bits of random 64-bit words, visited in
    // increasing order: no unpredictable branch per variable.
    for (std::size_t base = 0; base < dimension_; base += 64) {
      std::uint64_t chosen = random.bits();
      if (dimension_ - base < 64) chosen &= (std::uint64_t{1} << (dimension_ - base)) - 1;
      while (chosen != 0) {
        const std::size_t i = base + static_cast<std::size_t>(__builtin_ctzll(chosen));
        chosen &= chosen - 1;
        crossOne(parent1[i], parent2[i], lower_[i], upper_[i], child1[i], child2[i], random);
      }
    }
  }

  void crossOne(double a, double b, double yl, double yu, double& child1, double& child2, Random& random) const {
    if (!(std::abs(a - b) > 1e-14) || yl == yu) return;
    const double y1 = std::min(a, b), y2 = std::max(a, b);
    bool keep_order;
    const double u = random.uniformAndCoin(keep_order);
    const double spread = y2 - y1;
    // 1 / beta for the two bound-limited spreads beta = 1 + 2 (y1 - yl) / spread and 1 + 2 (yu - y2) / spread.
    const double inverse_beta1 = spread / (spread + 2.0 * (y1 - yl));
    const double inverse_beta2 = spread / (spread + 2.0 * (yu - y2));
    const double c1 = 0.5 * ((y1 + y2) - spreadFactor(inverse_beta1, u) * spread);
    const double c2 = 0.5 * ((y1 + y2) + spreadFactor(inverse_beta2, u) * spread);
    const double children[2] = {std::min(std::max(c2, yl), yu), std::min(std::max(c1, yl), yu)};
    child1 = children[keep_order];  // selected by index: a coin-flip branch would mispredict half the time
    child2 = children[!keep_order];
  }

  /// The SBX spread factor beta_q from 1 / beta and the uniform u: alpha = 2 - beta^-(eta+1);
  /// beta_q = (u alpha)^(1/(eta+1)) if u <= 1/alpha, else (2 - u alpha)^(-1/(eta+1)). Both roots are computed by
  /// the same code on selected tables, so the coin-flip condition costs no mispredicted branch.
  double spreadFactor(double inverse_beta, double u) const {
    const double u_alpha = u * (2.0 - crossover_exponent_.power(inverse_beta));
    const int inside = u_alpha <= 1.0;  // selected by index: the outcome is a coin flip, a branch mispredicts
    const double argument[2] = {2.0 - u_alpha, u_alpha};
    return crossover_exponent_.signedRoot(argument[inside], inside);
  }

  /// Polynomial mutation (Deb & Goyal 1996) as pagmo applies it: each variable with probability m. The mutated
  /// variables are found by geometric skipping (one draw per mutation instead of one per variable), which gives
  /// every variable the same independent probability m.
  void mutate(double* child, Random& random) const {
    if (!(mutation_probability_ > 0.0)) return;
    for (std::size_t j = 0;; ++j) {
      if (mutation_probability_ < 1.0) {
        // skip = floor(log(v) / log(1 - m)) with v = 1 - u in (0, 1]; for the first draw, skip >= n iff
        // v <= (1 - m)^n (no mutation in this child, 54 % of children by default): no logarithm then.
        const double v = 1.0 - random.uniform();
        if (j == 0 && v <= none_mutated_) return;
        const double skip = std::floor(std::log(v) / mutation_log_complement_);
        if (!(skip < static_cast<double>(dimension_ - j))) return;
        j += static_cast<std::size_t>(skip);
      }
      if (j >= dimension_) return;
      if (lower_[j] != upper_[j]) mutateOne(child[j], lower_[j], upper_[j], random.uniform());
    }
  }

  /// Polynomial mutation of one variable y in [yl, yu] with the uniform u (pagmo's formula).
  void mutateOne(double& y, double yl, double yu, double u) const {
    const double span = yu - yl;
    double delta_q;
    if (u < 0.5) {
      const double xy = 1.0 - (y - yl) / span;
      delta_q = mutation_exponent_.root(2.0 * u + (1.0 - 2.0 * u) * mutation_exponent_.power(xy)) - 1.0;
    } else {
      const double xy = 1.0 - (yu - y) / span;
      delta_q = 1.0 - mutation_exponent_.root(2.0 * (1.0 - u) + 2.0 * (u - 0.5) * mutation_exponent_.power(xy));
    }
    y = std::min(std::max(y + delta_q * span, yl), yu);
  }

 private:
  const double* lower_;
  const double* upper_;
  std::size_t dimension_;
  double crossover_probability_, mutation_probability_;
  DistributionExponent crossover_exponent_, mutation_exponent_;
  double mutation_log_complement_;
  double none_mutated_;  ///< (1 - m)^n, the probability that a child is not mutated at all
};

}  // namespace arena::optimize_detail
