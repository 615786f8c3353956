// The NSGA-II variation operators (src/optimize/variation.hpp) against pagmo2 2.18's public sbx_crossover
// and polynomial_mutation: same distributions (two-sample Kolmogorov-Smirnov distance), and the arithmetic
// shortcuts (tabulated roots, geometric skipping, bit coins) against their plain definitions.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <pagmo/rng.hpp>
#include <pagmo/types.hpp>
#include <pagmo/utils/genetic_operators.hpp>

#include "optimize/variation.hpp"

namespace {

using arena::optimize_detail::DistributionExponent;
using arena::optimize_detail::PlainDistributionExponent;
using arena::optimize_detail::Random;
using arena::optimize_detail::Variation;
using arena::optimize_detail::VariationSettings;

/// Two-sample Kolmogorov-Smirnov statistic sup |F_a - F_b|.
double ksDistance(std::vector<double> a, std::vector<double> b) {
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  std::size_t i = 0, j = 0;
  double worst = 0.0;
  while (i < a.size() && j < b.size()) {
    const double v = std::min(a[i], b[j]);
    while (i < a.size() && a[i] <= v) ++i;
    while (j < b.size() && b[j] <= v) ++j;
    worst = std::max(worst, std::abs(static_cast<double>(i) / a.size() - static_cast<double>(j) / b.size()));
  }
  return worst;
}

// Critical KS distance for two samples of n at significance 1e-6: sqrt(ln(2/alpha) (2n) / n^2) ~ 0.038 for
// n = 20000; identical distributions give about 0.005-0.01.
constexpr int kSamples = 20000;
constexpr double kKsLimit = 0.03;

struct SbxSamples {
  std::vector<double> low, high;  // the smaller and larger child of each crossed pair
};

SbxSamples ourSbx(double p1, double p2, double eta, std::uint64_t seed) {
  const double lower = 0.0, upper = 1.0;
  Variation variation(VariationSettings{1.0, eta, 0.0, 50.0}, &lower, &upper, 1);
  Random random(seed);
  SbxSamples samples;
  while (samples.low.size() < static_cast<std::size_t>(kSamples)) {
    double c1 = 0, c2 = 0;
    variation.crossover(&p1, &p2, &c1, &c2, random);
    if (c1 == p1 && c2 == p2) continue;  // the variable was not chosen (probability 1/2)
    samples.low.push_back(std::min(c1, c2));
    samples.high.push_back(std::max(c1, c2));
  }
  return samples;
}

SbxSamples pagmoSbx(double p1, double p2, double eta, unsigned seed) {
  pagmo::detail::random_engine_type engine(seed);
  const std::pair<pagmo::vector_double, pagmo::vector_double> bounds{{0.0}, {1.0}};
  SbxSamples samples;
  while (samples.low.size() < static_cast<std::size_t>(kSamples)) {
    const auto children = pagmo::sbx_crossover({p1}, {p2}, bounds, 0u, 1.0, eta, engine);
    const double c1 = children.first[0], c2 = children.second[0];
    if (c1 == p1 && c2 == p2) continue;
    samples.low.push_back(std::min(c1, c2));
    samples.high.push_back(std::max(c1, c2));
  }
  return samples;
}

TEST(Sbx, SameChildDistributionsAsPagmoNearTheLowerBound) {
  // Given parents 0.05 and 0.5 in [0, 1]: the lower child's spread is limited by the lower bound
  // (beta = 1.22), the upper child's by the upper bound (beta = 3.22); a one-beta SBX would differ here.
  for (const double eta : {10.0, 2.0}) {
    const auto ours = ourSbx(0.05, 0.5, eta, 7);
    const auto theirs = pagmoSbx(0.05, 0.5, eta, 11u);
    EXPECT_LT(ksDistance(ours.low, theirs.low), kKsLimit) << "eta_c " << eta;
    EXPECT_LT(ksDistance(ours.high, theirs.high), kKsLimit) << "eta_c " << eta;
  }
}

TEST(Sbx, OneBetaVariantIsDetectedByTheComparison) {
  // The test above can fail: the children of the older one-beta SBX (both from the lower-bound beta) are
  // far from pagmo 2.18's in KS distance. Reproduce that variant's upper child by hand.
  const double y1 = 0.05, y2 = 0.5, eta = 10.0;
  std::mt19937_64 engine(3);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<double> one_beta_high;
  for (int k = 0; k < kSamples; ++k) {
    const double u = uniform(engine);
    const double beta = 1.0 + 2.0 * (y1 - 0.0) / (y2 - y1);
    const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
    const double beta_q = u <= 1.0 / alpha ? std::pow(u * alpha, 1.0 / (eta + 1.0))
                                          : std::pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
    one_beta_high.push_back(std::min(0.5 * ((y1 + y2) + beta_q * (y2 - y1)), 1.0));
  }
  const auto theirs = pagmoSbx(y1, y2, eta, 13u);
  EXPECT_GT(ksDistance(one_beta_high, theirs.high), 1.5 * kKsLimit);  // measured 0.057
}

TEST(Sbx, EachVariableCrossedWithProbabilityOneHalfAndNoneWithoutCrossover) {
  const std::size_t n = 62;
  std::vector<double> lower(n, 0.0), upper(n, 1.0), p1(n, 0.25), p2(n, 0.75), c1(n), c2(n);
  Variation variation(VariationSettings{1.0, 10.0, 0.0, 50.0}, lower.data(), upper.data(), n);
  Random random(5);
  std::vector<int> crossed(n, 0);
  const int pairs = 4000;
  for (int k = 0; k < pairs; ++k) {
    variation.crossover(p1.data(), p2.data(), c1.data(), c2.data(), random);
    for (std::size_t i = 0; i < n; ++i) crossed[i] += (c1[i] != p1[i] || c2[i] != p2[i]);
  }
  int total = 0;
  for (std::size_t i = 0; i < n; ++i) {
    // Binomial(4000, 1/2): sd = 31.6; 6 sd = 190.
    EXPECT_NEAR(crossed[i], pairs / 2, 190) << "variable " << i;
    total += crossed[i];
  }
  EXPECT_NEAR(total, pairs * static_cast<int>(n) / 2, 1500);  // sd 249

  Variation never(VariationSettings{0.0, 10.0, 0.0, 50.0}, lower.data(), upper.data(), n);
  never.crossover(p1.data(), p2.data(), c1.data(), c2.data(), random);
  EXPECT_EQ(c1, p1);
  EXPECT_EQ(c2, p2);
}

TEST(Sbx, EqualParentsAndFixedVariablesAreLeftAlone) {
  const double lower[2] = {0.0, 0.4}, upper[2] = {1.0, 0.4};
  Variation variation(VariationSettings{1.0, 10.0, 0.0, 50.0}, lower, upper, 2);
  Random random(9);
  for (int k = 0; k < 200; ++k) {
    const double p1[2] = {0.3, 0.4}, p2[2] = {0.3 + 1e-15, 0.4};
    double c1[2], c2[2];
    variation.crossover(p1, p2, c1, c2, random);
    EXPECT_EQ(c1[0], p1[0]);
    EXPECT_EQ(c2[0], p2[0]);
    EXPECT_EQ(c1[1], 0.4);
  }
}

std::vector<double> ourMutations(double y, std::uint64_t seed) {
  const double lower = 0.0, upper = 1.0;
  Variation variation(VariationSettings{0.0, 10.0, 1.0, 50.0}, &lower, &upper, 1);
  Random random(seed);
  std::vector<double> values;
  for (int k = 0; k < kSamples; ++k) {
    double x = y;
    variation.mutate(&x, random);
    values.push_back(x);
  }
  return values;
}

std::vector<double> pagmoMutations(double y, unsigned seed) {
  pagmo::detail::random_engine_type engine(seed);
  const std::pair<pagmo::vector_double, pagmo::vector_double> bounds{{0.0}, {1.0}};
  std::vector<double> values;
  for (int k = 0; k < kSamples; ++k) {
    pagmo::vector_double x{y};
    pagmo::polynomial_mutation(x, bounds, 0u, 1.0, 50.0, engine);
    values.push_back(x[0]);
  }
  return values;
}

TEST(PolynomialMutation, SameDistributionAsPagmo) {
  for (const double y : {0.3, 0.97, 0.0}) {
    EXPECT_LT(ksDistance(ourMutations(y, 21), pagmoMutations(y, 23u)), kKsLimit) << "y " << y;
  }
}

TEST(PolynomialMutation, HandWorkedValue) {
  // y = 0.3 in [0, 1], eta_m = 50, u = 0.25 < 0.5: xy = 0.7, val = 0.5 + 0.5 * 0.7^51,
  // delta_q = val^(1/51) - 1, y' = 0.3 + delta_q.
  const double lower = 0.0, upper = 1.0;
  Variation variation(VariationSettings{0.0, 10.0, 1.0, 50.0}, &lower, &upper, 1);
  double y = 0.3;
  variation.mutateOne(y, 0.0, 1.0, 0.25);
  const double expected = 0.3 + (std::pow(0.5 + 0.5 * std::pow(0.7, 51.0), 1.0 / 51.0) - 1.0);
  EXPECT_NEAR(y, expected, 1e-14);
  EXPECT_NEAR(y, 0.286501, 1e-6);  // 0.3 + (0.5^(1/51) - 1), 0.7^51 ~ 1e-8
}

TEST(PolynomialMutation, GeometricSkippingMutatesEachVariableWithProbabilityM) {
  const std::size_t n = 62;
  std::vector<double> lower(n, 0.0), upper(n, 1.0), x(n);
  Variation variation(VariationSettings{0.0, 10.0, 0.01, 50.0}, lower.data(), upper.data(), n);
  Random random(17);
  const int children = 100000;
  std::vector<int> per_variable(n, 0);
  long long total = 0;
  double sum_sq = 0.0;
  for (int k = 0; k < children; ++k) {
    std::fill(x.begin(), x.end(), 0.5);
    variation.mutate(x.data(), random);
    int count = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (x[i] != 0.5) ++per_variable[i], ++count;
    total += count;
    sum_sq += static_cast<double>(count) * count;
  }
  // Expected mutations per child n m = 0.62 (sd of the mean 0.0025), variance n m (1 - m) = 0.6138.
  const double mean = static_cast<double>(total) / children;
  EXPECT_NEAR(mean, 0.62, 0.015);
  EXPECT_NEAR(sum_sq / children - mean * mean, 0.6138, 0.03);
  for (std::size_t i = 0; i < n; ++i) EXPECT_NEAR(per_variable[i], 1000, 200) << "variable " << i;  // sd 31.5
}

TEST(PolynomialMutation, ProbabilityZeroAndOne) {
  const std::size_t n = 5;
  std::vector<double> lower(n, 0.0), upper(n, 1.0), x(n, 0.5);
  Random random(1);
  Variation none(VariationSettings{0.0, 10.0, 0.0, 50.0}, lower.data(), upper.data(), n);
  none.mutate(x.data(), random);
  EXPECT_EQ(x, std::vector<double>(n, 0.5));
  Variation all(VariationSettings{0.0, 10.0, 1.0, 50.0}, lower.data(), upper.data(), n);
  all.mutate(x.data(), random);
  for (double v : x) EXPECT_NE(v, 0.5);
}

TEST(DistributionExponent, AgreesWithThePlainStdPowVersion) {
  // The tables and series against PlainDistributionExponent (std::pow): relative error below 1e-14 for the roots
  // on (0, 1], subnormals included, and for the integer and non-integer powers.
  Random random(3);
  for (const double eta : {10.0, 50.0, 1.0, 100.0, 10.5, 37.25}) {
    const DistributionExponent exponent(eta);
    const PlainDistributionExponent plain(eta);
    double worst_root = 0.0, worst_power = 0.0;
    for (int i = 0; i < 200000; ++i) {
      double x = random.uniform();
      if (i % 5 == 0) x = std::ldexp(x, -static_cast<int>(random.below(1070)));  // down to subnormals
      if (x == 0.0) continue;
      worst_root = std::max(worst_root, std::abs(exponent.root(x) / plain.root(x) - 1.0));
      worst_root = std::max(worst_root, std::abs(exponent.inverseRoot(x) / plain.inverseRoot(x) - 1.0));
      worst_root = std::max(worst_root, std::abs(exponent.signedRoot(x, 1) / plain.signedRoot(x, 1) - 1.0));
      worst_root = std::max(worst_root, std::abs(exponent.signedRoot(x, 0) / plain.signedRoot(x, 0) - 1.0));
      if (plain.power(x) > 1e-300)
        worst_power = std::max(worst_power, std::abs(exponent.power(x) / plain.power(x) - 1.0));
    }
    EXPECT_LT(worst_root, 1e-14) << "eta " << eta;
    EXPECT_LT(worst_power, 1e-14) << "eta " << eta;
    EXPECT_EQ(exponent.root(0.0), 0.0);
    EXPECT_NEAR(exponent.root(1.0), 1.0, 1e-15);
    EXPECT_NEAR(exponent.power(1.5), plain.power(1.5), 1e-13 * plain.power(1.5));
  }
  // The oracle itself, by hand: 2^11 and 1024^(1/10).
  EXPECT_EQ(PlainDistributionExponent(10.0).power(2.0), 2048.0);
  EXPECT_NEAR(PlainDistributionExponent(9.0).root(1024.0), 2.0, 1e-15);
}

TEST(Random, BelowIsUniformAndShuffleIsAPermutation) {
  Random random(99);
  const std::uint32_t n = 40;
  std::vector<int> counts(n, 0);
  const int draws = 400000;
  for (int k = 0; k < draws; ++k) ++counts[random.below(n)];
  double chi_square = 0.0;
  for (int c : counts) chi_square += (c - 10000.0) * (c - 10000.0) / 10000.0;
  EXPECT_LT(chi_square, 90.0);  // 39 degrees of freedom: P(chi2 > 90) ~ 6e-6

  std::vector<std::uint32_t> values(n);
  for (std::uint32_t i = 0; i < n; ++i) values[i] = i;
  random.shuffle(values.data(), n);
  std::vector<std::uint32_t> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  for (std::uint32_t i = 0; i < n; ++i) EXPECT_EQ(sorted[i], i);
  std::vector<std::uint32_t> identity(n);
  for (std::uint32_t i = 0; i < n; ++i) identity[i] = i;
  EXPECT_NE(values, identity);
}

}  // namespace
