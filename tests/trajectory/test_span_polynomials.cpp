// The curve kernel's span polynomials (src/trajectory/curve_kernel.hpp) against A2.3: the homogeneous sums
// A^(0..3)(u) = sum_k N^(d)_k(u) (w P, w)_k on every span, for degrees 1 to 5, uniform and non-uniform
// clamped knot vectors (with a repeated interior knot), and the power basis against A2.2 directly.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "trajectory/curve_kernel.hpp"
#include "arena/trajectory/basis.hpp"
#include "arena/trajectory/basis_table.hpp"

namespace arena {
namespace {

// Sums by A2.3 at u: A[d][c] = sum_k N^(d)_{span-p+k}(u) H[5 (span-p+k) + c] (derivatives above p are 0).
void sumsByA23(const std::vector<double>& knots, int n, int p, const std::vector<double>& H, double u,
               double A[4][5]) {
  const int span = findSpan(n - 1, p, u, knots.data());
  const int order = std::min(3, p);
  std::vector<double> d(static_cast<std::size_t>(order + 1) * (p + 1));
  basisFunctionDerivatives(span, u, p, order, knots.data(), d.data());
  for (int o = 0; o < 4; ++o)
    for (int c = 0; c < 5; ++c) {
      A[o][c] = 0.0;
      if (o > order) continue;
      for (int k = 0; k <= p; ++k) A[o][c] += d[o * (p + 1) + k] * H[5 * (span - p + k) + c];
    }
}

std::vector<double> knotsFor(int n, int p, bool uniform) {
  if (uniform) return clampedUniformKnots(n, p);
  // Clamped on [0, 1], uneven interior knots and one of them doubled (for n - p - 1 >= 3).
  std::vector<double> k(p + 1, 0.0);
  const int interior = n - p - 1;
  for (int i = 1; i <= interior; ++i) {
    const double x = static_cast<double>(i) / (interior + 1);
    k.push_back(x * x);
  }
  if (interior >= 3) k[p + 2] = k[p + 1];
  k.insert(k.end(), p + 1, 1.0);
  return k;
}

TEST(SpanPolynomials, MatchA23OnEverySpanAndDegree) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0), weight(0.5, 2.0), unit(0.0, 1.0);
  for (int p = 1; p <= 5; ++p)
    for (bool uniform : {true, false}) {
      const int n = p + 6;
      const std::vector<double> knots = knotsFor(n, p, uniform);
      std::vector<double> H(5 * n);
      for (int i = 0; i < n; ++i) {
        const double w = weight(rng);
        for (int c = 0; c < 4; ++c) H[5 * i + c] = w * coordinate(rng);
        H[5 * i + 4] = w;
      }
      const BasisTable table(knots, p, {0.0, 1.0});
      std::vector<double> coefficients(detail::SpanPolynomials::coefficientCount(table));
      std::vector<unsigned char> ready(detail::SpanPolynomials::spanCount(table));
      detail::SpanPolynomials curve(table, H.data(), coefficients.data(), ready.data());
      for (int trial = 0; trial < 400; ++trial) {
        const double u = trial == 0 ? 0.0 : (trial == 1 ? 1.0 : unit(rng));
        double expected[4][5], got[4][5];
        sumsByA23(knots, n, p, H, u, expected);
        curve.evaluate<4>(u, got);
        for (int o = 0; o < 4; ++o)
          for (int c = 0; c < 5; ++c) {
            const double scale = 1.0 + std::abs(expected[o][c]);
            EXPECT_NEAR(got[o][c], expected[o][c], 1e-9 * scale)
                << "p " << p << (uniform ? " uniform" : " non-uniform") << " u " << u << " order " << o;
          }
      }
    }
}

TEST(SpanPolynomials, PowerBasisIsTheBasisOnItsSpan) {
  // N_{s-p+k}(u) = sum_e M[k (p + 1) + e] t^e on span s, against A2.2, including at both ends of the span.
  const int p = 3, n = 9;
  const std::vector<double> knots = knotsFor(n, p, false);
  const BasisTable table(knots, p, {0.5});
  for (int s = p; s < n; ++s) {
    if (!(knots[s + 1] > knots[s])) continue;
    const double* M = table.powerBasis(s);
    for (double t : {0.0, 0.3, 0.77, 1.0}) {
      const double u = knots[s] + t * (knots[s + 1] - knots[s]);
      double N[8];
      basisFunctions(s, u, p, knots.data(), N);
      for (int k = 0; k <= p; ++k) {
        double value = 0.0, power = 1.0;
        for (int e = 0; e <= p; ++e, power *= t) value += M[k * (p + 1) + e] * power;
        EXPECT_NEAR(value, N[k], 1e-12) << "span " << s << " t " << t << " k " << k;
      }
    }
  }
}

TEST(AccelerationSearch, QuietIntervalsAreThoseTheSearchWouldLeaveAlone) {
  // Six rows, h = 0.1 apart except a repeated parameter; each interval trips one test of the search or none.
  // Row values: |a|², |P'|², P'·P'', |P''|² (kResolvedChange 0.5: unresolved where h² |P''|² > 0.25 |P'|²).
  const std::vector<double> u = {0.0, 0.1, 0.2, 0.3, 0.4, 0.4, 0.5};
  const std::vector<double> acc2 = {1.0, 1.0, 1.0, 5.0, 1.0, 1.0, 1.0};
  std::vector<double> sigma2 = {4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 4.0};
  std::vector<double> g = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  std::vector<double> second2 = {1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  second2[1] = 101.0;  // h² |P''|² = 1.01 > 0.25 · 4: intervals 0 and 1 unresolved
  // Interval 2 (rows 2, 3): row 3 at |a|² 5 >= the slope threshold 4 below; so is interval 3 (rows 3, 4).
  // Interval 4 has h = 0: nothing to search. Interval 5 (rows 5, 6): |P'|² falls then rises, slopes
  // 2 g = -40 and +40 over h = 0.1, so the cubic can dip (h / 4) · 40 = 1.0 below its chord, more than
  // (1 - 1 / kDipRatio) · 4 = 0.8: a dip is possible.
  g[5] = -20.0;
  g[6] = 20.0;
  std::vector<unsigned char> quiet(u.size(), 7);
  detail::AccelerationRows rows;
  rows.count = static_cast<int>(u.size());
  rows.u = u.data();
  rows.acc2 = acc2.data();
  rows.sigma2 = sigma2.data();
  rows.g = g.data();
  rows.second2 = second2.data();
  rows.quiet = quiet.data();
  detail::markQuietIntervals(rows, /*slope_above2=*/4.0);
  const std::vector<int> expected = {0, 0, 0, 0, 1, 0};
  for (std::size_t j = 0; j < expected.size(); ++j) EXPECT_EQ(quiet[j], expected[j]) << "interval " << j;
  EXPECT_EQ(quiet.back(), 7);  // no interval after the last row

  // Calm everywhere: every interval is quiet. A monotone |P'|² (slopes of one sign, or rising then falling)
  // is quiet however steep.
  second2[1] = 1.0;
  std::vector<double> calm_acc2(u.size(), 1.0);
  rows.acc2 = calm_acc2.data();
  g[5] = 20.0;
  g[6] = -20.0;
  detail::markQuietIntervals(rows, 4.0);
  for (std::size_t j = 0; j + 1 < u.size(); ++j) EXPECT_EQ(quiet[j], 1) << "calm interval " << j;
  // A threshold below every row: nothing is quiet but the empty interval.
  detail::markQuietIntervals(rows, 0.5);
  for (std::size_t j = 0; j + 1 < u.size(); ++j) EXPECT_EQ(quiet[j], j == 4 ? 1 : 0) << "high interval " << j;
}

}  // namespace
}  // namespace arena
