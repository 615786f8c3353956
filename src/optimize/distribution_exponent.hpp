#pragma once
// Internal to the optimiser: the powers x^(eta + 1) and x^(+-1/(eta + 1)) of SBX and polynomial mutation, by
// tables and series (DistributionExponent), and the plain version by std::pow beside it
// (PlainDistributionExponent), the oracle of tests/optimize/test_variation.cpp. The tables stay because the plan
// is slower by more than 2 % with std::pow in their place: bench/bench_plan (examples/powerline.yaml,
// --threads 1) run under taskset -c 1 on the two builds in turn. They round differently from std::pow (a few
// ulps), so the two give different fronts.

#include <cmath>
#include <cstdint>
#include <cstring>

namespace arena::optimize_detail {

/// Powers with the exponent k = eta + 1 of SBX and polynomial mutation: x^k (by squaring when k is an
/// integer, as with the defaults eta = 10 and 50) and x^(+-1/k) for x in (0, 1], the only arguments the
/// operators take. For the roots, x = 2^e m with m in [1, 2): x^(s/k) = 2^(s e/k) c^(s/k) (1 + d)^(s/k), with
/// 2^(s e/k) tabulated per exponent, c the centre of one of 256 intervals of [1, 2) (c^(s/k) tabulated) and
/// d = m/c - 1, |d| < 2^-9, expanded to fourth order: relative error below 1e-15 (a few ulps of std::pow) and no
/// division. Subnormal or out-of-range x fall back to std::pow.
class DistributionExponent {
 public:
  explicit DistributionExponent(double eta) : k_(eta + 1.0) {
    if (k_ == std::floor(k_) && k_ <= 128.0) integer_ = static_cast<unsigned>(k_);
    roots_[1].build(1.0 / k_);
    roots_[0].build(-1.0 / k_);
  }

  double power(double x) const {
    if (integer_ == 11) {  // the default eta = 10, unrolled (same products as the loop below)
      const double x2 = x * x, x4 = x2 * x2;
      return (x * x2) * (x4 * x4);
    }
    if (integer_ == 0) return std::pow(x, k_);
    double result = 1.0;
    for (unsigned k = integer_; k != 0; k >>= 1) {
      if (k & 1u) result *= x;
      x *= x;
    }
    return result;
  }
  /// x^(1/k).
  double root(double x) const { return roots_[1](x); }
  /// x^(-1/k).
  double inverseRoot(double x) const { return roots_[0](x); }
  /// x^(1/k) if `positive` is 1, x^(-1/k) if it is 0, without a branch on `positive`.
  double signedRoot(double x, int positive) const { return roots_[positive](x); }

 private:
  struct Root {
    static constexpr int kBits = 8;
    static constexpr int kIntervals = 1 << kBits;
    double s = 0.0;                      // the exponent s = +-1/k
    double c1 = 0, c2 = 0, c3 = 0, c4 = 0;  // binomial coefficients of (1 + d)^s
    double by_exponent[1024] = {};       // 2^(s e) for the biased exponent 1..1023 (e = -1022..0)
    double centre_power[kIntervals] = {};
    double inverse_centre[kIntervals] = {};

    void build(double exponent) {
      s = exponent;
      c1 = s;
      c2 = c1 * (s - 1.0) / 2.0;
      c3 = c2 * (s - 2.0) / 3.0;
      c4 = c3 * (s - 3.0) / 4.0;
      for (int biased = 1; biased < 1024; ++biased) by_exponent[biased] = std::exp2(s * (biased - 1023));
      for (int j = 0; j < kIntervals; ++j) {
        const double centre = 1.0 + (j + 0.5) / kIntervals;
        centre_power[j] = std::pow(centre, s);
        inverse_centre[j] = 1.0 / centre;
      }
    }

    double operator()(double x) const {
      if (!(x >= 0x1.0p-1022 && x <= 1.0)) return std::pow(x, s);
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      const auto biased = static_cast<std::size_t>(bits >> 52);  // 1..1023 (sign bit clear)
      const auto j = static_cast<std::size_t>((bits >> (52 - kBits)) & (kIntervals - 1));
      const std::uint64_t mantissa_bits = (bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL;
      double m;
      std::memcpy(&m, &mantissa_bits, sizeof m);
      const double d = m * inverse_centre[j] - 1.0;
      const double expansion = 1.0 + d * (c1 + d * (c2 + d * (c3 + d * c4)));
      return by_exponent[biased] * centre_power[j] * expansion;
    }
  };

  double k_;
  unsigned integer_ = 0;
  Root roots_[2];  ///< x^(-1/k), x^(1/k)
};

/// The same powers by std::pow.
class PlainDistributionExponent {
 public:
  explicit PlainDistributionExponent(double eta) : k_(eta + 1.0) {}
  double power(double x) const { return std::pow(x, k_); }
  double root(double x) const { return std::pow(x, 1.0 / k_); }
  double inverseRoot(double x) const { return std::pow(x, -1.0 / k_); }
  double signedRoot(double x, int positive) const { return positive ? root(x) : inverseRoot(x); }

 private:
  double k_;
};

}  // namespace arena::optimize_detail
