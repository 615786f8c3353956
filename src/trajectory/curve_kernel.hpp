#pragma once
// Internal: the hot evaluation of a 4D NURBS (x, y, z, v) from homogeneous control points (w x, w y, w z,
// w v, w), at tabulated parameters (BasisTable) or at any parameter. Shared by the evaluator and the dense
// check so that both compute exactly the same curve.

#include <algorithm>
#include <cmath>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/trajectory/basis.hpp"
#include "arena/trajectory/basis_table.hpp"
#include "arena/trajectory/time_parametrisation.hpp"
#include "arena/trajectory/trajectory.hpp"

namespace arena::detail {

/// A4.2 up to the second derivative: C, C', C'' (x, y, z, v) from the homogeneous sums A^(k) = Σ N^(k) (w P, w).
inline void rationalDerivatives(const double* A0, const double* A1, const double* A2, double* C, double* D1, double* D2) {
  const double inv_w = 1.0 / A0[4];
  for (int c = 0; c < 4; ++c) {
    C[c] = A0[c] * inv_w;
    D1[c] = (A1[c] - A1[4] * C[c]) * inv_w;
    D2[c] = (A2[c] - 2.0 * A1[4] * D1[c] - A2[4] * C[c]) * inv_w;
  }
}

/// The third derivative from A^(3) and the lower orders (A4.2 carried one order further):
/// C''' = (A^(3) - 3 w' C'' - 3 w'' C' - w''' C) / w.
inline void rationalThirdDerivative(const double* A0, const double* A1, const double* A2, const double* A3,
                                    const double* C, const double* D1, const double* D2, double* D3) {
  const double inv_w = 1.0 / A0[4];
  for (int c = 0; c < 4; ++c) D3[c] = (A3[c] - 3.0 * A1[4] * D2[c] - 3.0 * A2[4] * D1[c] - A3[4] * C[c]) * inv_w;
}

/// What the acceleration search needs at a row besides |a|²: g = P'·P'', σ² = |P'|², |P''|²; d|a|²/du is
/// computed only where the search needs it (rowSlope).
struct RowQuantities {
  double g, sigma2, second2;  // no initialisers: the evaluator keeps rows of these on its stack
};

/// The row quantities from the derivatives at a row.
inline void setRowQuantities(const Vec3& dP, const Vec3& ddP, RowQuantities& q) {
  q.g = dP.dot(ddP);
  q.sigma2 = dP.squaredNorm();
  q.second2 = ddP.squaredNorm();
}

/// |a|² and d|a|²/du from the homogeneous sums A^(0..3) (pathAccelerationSlope).
inline void accelerationAndSlope(const double* A0, const double* A1, const double* A2, const double* A3, double& acc2,
                                 double& slope) {
  double C[4], D1[4], D2[4], D3[4];
  rationalDerivatives(A0, A1, A2, C, D1, D2);
  rationalThirdDerivative(A0, A1, A2, A3, C, D1, D2, D3);
  const Vec3 dP(D1[0], D1[1], D1[2]), ddP(D2[0], D2[1], D2[2]), dddP(D3[0], D3[1], D3[2]);
  acc2 = pathAcceleration(dP, ddP, C[3], D1[3]).squaredNorm();
  slope = pathAccelerationSlope(dP, ddP, dddP, C[3], D1[3], D2[3]);
}

/// d|a|²/du at tabulated row j.
inline double rowSlope(const BasisTable& table, int j, const double* H) {
  const int stride = table.degree() + 1;
  const double* N = table.values(j);
  const double* h = H + 5 * table.firstIndex(j);
  double A[4][5] = {};
  for (int k = 0; k < stride; ++k, h += 5)
    for (int d = 0; d < 4; ++d)
      for (int c = 0; c < 5; ++c) A[d][c] += N[d * stride + k] * h[c];
  double acc2, slope;
  accelerationAndSlope(A[0], A[1], A[2], A[3], acc2, slope);
  return slope;
}

/// Position, speed and path acceleration at tabulated parameter j (A4.2 for the rational derivatives), and
/// the row quantities when asked.
inline void evaluateTabulated(const BasisTable& table, int j, const double* H, Vec3& position, double& speed,
                              Vec3& acceleration, RowQuantities* q = nullptr) {
  const int stride = table.degree() + 1;
  const double* N0 = table.values(j);
  const double* N1 = N0 + stride;
  const double* N2 = N1 + stride;
  const double* h = H + 5 * table.firstIndex(j);
  double A0[5] = {0, 0, 0, 0, 0}, A1[5] = {0, 0, 0, 0, 0}, A2[5] = {0, 0, 0, 0, 0};
  for (int k = 0; k < stride; ++k, h += 5) {
    for (int c = 0; c < 5; ++c) {
      A0[c] += N0[k] * h[c];
      A1[c] += N1[k] * h[c];
      A2[c] += N2[k] * h[c];
    }
  }
  double C[4], D1[4], D2[4];
  rationalDerivatives(A0, A1, A2, C, D1, D2);
  position = Vec3(C[0], C[1], C[2]);
  speed = C[3];
  const Vec3 dP(D1[0], D1[1], D1[2]), ddP(D2[0], D2[1], D2[2]);
  acceleration = pathAcceleration(dP, ddP, C[3], D1[3]);
  if (q) setRowQuantities(dP, ddP, *q);
}

/// Path acceleration at any u on the clamped knot vector `knots` (degree p <= 5, n control points); also
/// g = P'·P'' (half the derivative of |P'|²) and σ² = |P'|² when asked.
inline Vec3 evaluateAcceleration(const std::vector<double>& knots, int n, int p, const double* H, double u,
                                 double* g = nullptr, double* sigma2 = nullptr) {
  const int span = findSpan(n - 1, p, u, knots.data());
  double d[3 * 8];
  basisFunctionDerivatives(span, u, p, 2, knots.data(), d);
  const int stride = p + 1;
  double A0[5] = {0, 0, 0, 0, 0}, A1[5] = {0, 0, 0, 0, 0}, A2[5] = {0, 0, 0, 0, 0};
  const double* h = H + 5 * (span - p);
  for (int k = 0; k < stride; ++k, h += 5) {
    for (int c = 0; c < 5; ++c) {
      A0[c] += d[k] * h[c];
      A1[c] += d[stride + k] * h[c];
      A2[c] += d[2 * stride + k] * h[c];
    }
  }
  double C[4], D1[4], D2[4];
  rationalDerivatives(A0, A1, A2, C, D1, D2);
  const Vec3 dP(D1[0], D1[1], D1[2]), ddP(D2[0], D2[1], D2[2]);
  if (g) *g = dP.dot(ddP);
  if (sigma2) *sigma2 = dP.squaredNorm();
  return pathAcceleration(dP, ddP, C[3], D1[3]);
}

/// |a|² and d|a|²/du at any u (for the peak search between rows).
inline void evaluateAccelerationAndSlope(const std::vector<double>& knots, int n, int p, const double* H, double u,
                                         double& acc2, double& slope) {
  const int span = findSpan(n - 1, p, u, knots.data());
  double d[4 * 8] = {};
  basisFunctionDerivatives(span, u, p, std::min(3, p), knots.data(), d);
  const int stride = p + 1;
  double A[4][5] = {};
  const double* h = H + 5 * (span - p);
  for (int k = 0; k < stride; ++k, h += 5)
    for (int o = 0; o < 4; ++o)
      for (int c = 0; c < 5; ++c) A[o][c] += d[o * stride + k] * h[c];
  accelerationAndSlope(A[0], A[1], A[2], A[3], acc2, slope);
}

/// Per tabulated row (increasing u): |a|² and the row quantities; `table` and `H` give d|a|²/du at a row
/// when the search needs it.
struct AccelerationRows {
  int count = 0;
  const double* u = nullptr;
  const double* acc2 = nullptr;
  const RowQuantities* q = nullptr;
  const BasisTable* table = nullptr;
};

// A local maximum of |a| above this fraction of a_max is located precisely.
constexpr double kRefineFraction = 0.7;
// Rows below this fraction of a_max at both ends of an interval skip the Hermite peak test (1): a peak
// between them that reaches kRefineFraction a_max needs an overshoot the resolution test (3) flags.
constexpr double kSlopeFraction = 0.5;
constexpr int kPeakIterations = 5;
constexpr int kDipSteps = 12;
// A dip of |P'|² predicted below 1/kDipRatio of its rows' values is searched.
constexpr double kDipRatio = 1.25;
// An interval over which P' may change by more than this fraction of its length (h |P''| / |P'| at either
// end) is not resolved by its rows: the tangent can turn about, |P'| can collapse, and |a| can spike inside.
// (0.5 searched so many intervals of ordinary optimised curves that a plan took twice as long, and found
// nothing more on the examples' 35 plans or the brute-force tests.)
constexpr double kResolvedChange = 1.0;

/// Golden-section search for the maximum of f on [lo, hi] (steps shrink the bracket by 0.618 each); returns
/// the largest value seen.
template <class F>
double goldenMaximum(const F& f, double lo, double hi, int steps) {
  constexpr double golden = 0.6180339887498949;
  double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  double best = std::max(f1, f2);
  for (int it = 0; it < steps; ++it) {
    if (f1 > f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - golden * (hi - lo);
      f1 = f(x1);
      best = std::max(best, f1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + golden * (hi - lo);
      f2 = f(x2);
      best = std::max(best, f2);
    }
  }
  return best;
}

/// Interior extrema of the cubic Hermite interpolant on [0, h] with values f0, f1 and slopes d0, d1.
struct HermiteExtrema {
  double max_value, min_value;  ///< max / min of the cubic over its interior stationary points and ends
  double t_min = -1.0;          ///< where the interior minimum is (-1 if none)
  double t_max = -1.0;          ///< where the interior maximum is (-1 if none)
};
inline HermiteExtrema hermiteExtrema(double f0, double f1, double d0, double d1, double h) {
  HermiteExtrema e{std::max(f0, f1), std::min(f0, f1)};
  const double secant = (f1 - f0) / h;
  const double c2 = (3.0 * secant - 2.0 * d0 - d1) / h, c3 = (d0 + d1 - 2.0 * secant) / (h * h);
  const auto consider = [&](double t) {
    if (!(t > 0.0 && t < h)) return;
    const double f = f0 + t * (d0 + t * (c2 + t * c3));
    if (f > e.max_value) {
      e.max_value = f;
      e.t_max = t;
    }
    if (f < e.min_value) {
      e.min_value = f;
      e.t_min = t;
    }
  };
  // Stationary points: d0 + 2 c2 t + 3 c3 t² = 0.
  if (std::abs(c3) * h < 1e-12 * (std::abs(c2) + std::abs(d0) / h + 1e-300)) {
    if (c2 != 0.0) consider(-d0 / (2.0 * c2));
  } else {
    const double disc = c2 * c2 - 3.0 * c3 * d0;
    if (disc >= 0.0) {
      const double root = std::sqrt(disc);
      consider((-c2 + root) / (3.0 * c3));
      consider((-c2 - root) / (3.0 * c3));
    }
  }
  return e;
}

/// The peak of |a|² on [lo, hi] from its values and slopes at both ends: the cubic Hermite model's maximum is
/// evaluated (value and slope), and the end on the far side of the peak (by the slope's sign) replaced by
/// it, until the model predicts the value to 1e-4. Returns the largest value evaluated.
template <class F>
double hermitePeakSearch(const F& value_and_slope, double lo, double flo, double slo, double hi, double fhi,
                         double shi) {
  double best = std::max(flo, fhi);
  for (int it = 0; it < kPeakIterations; ++it) {
    const double h = hi - lo;
    const HermiteExtrema e = hermiteExtrema(flo, fhi, slo, shi, h);
    if (e.t_max < 0.0) break;
    const double u = lo + std::clamp(e.t_max, 0.02 * h, 0.98 * h);
    double f, s;
    value_and_slope(u, f, s);
    best = std::max(best, f);
    if (std::abs(f - e.max_value) <= 1e-4 * std::max(f, e.max_value)) break;
    if (s > 0.0) {
      lo = u, flo = f, slo = s;
    } else {
      hi = u, fhi = f, shi = s;
    }
  }
  return best;
}

/// The maximum of |a|² over the whole curve from its tabulated rows, where the rows can miss it:
/// (1) between two rows: the cubic Hermite model of |a|² from its values and exact slopes (d|a|²/du) at both
///     rows predicts an interior peak; where the prediction comes near a_max the peak is located precisely
///     (hermitePeakSearch);
/// (2) at a dip of |P'| between two rows: both terms of the acceleration scale as 1/|P'| or 1/|P'|², so a
///     narrow near-cusp of the curve (where it doubles back at a non-zero speed) spikes there however fine the
///     rows are. The interval is searched (golden section on |a|) whenever a cubic model of |P'|² predicts the
///     dip could matter;
/// (3) on an interval its rows do not resolve (P' changes by more than kResolvedChange of its length across
///     it, as at a near-cusp seen from rows too far apart for the cubic models): the interval is searched.
inline double refineAccelerationMaximum(const std::vector<double>& knots, int n, int p, const double* H,
                                        const AccelerationRows& rows, double a_max) {
  const int M = rows.count;
  const RowQuantities* q = rows.q;
  double max_acc2 = 0.0;
  for (int j = 0; j < M; ++j) max_acc2 = std::max(max_acc2, rows.acc2[j]);
  // Already above a_max at a row: infeasible whatever lies between rows, and the rows' value (a lower bound
  // of the true maximum) measures the violation well enough for the search.
  const double a_max2 = a_max * a_max;
  if (max_acc2 > a_max2) return max_acc2;
  const auto acc_at = [&](double u) { return evaluateAcceleration(knots, n, p, H, u).norm(); };
  const double refine_above2 = (kRefineFraction * a_max) * (kRefineFraction * a_max);

  // (1) Peaks between rows, from the Hermite model of |a|² with the slopes of both rows (computed once per
  // row, only where an interval reaches kSlopeFraction a_max).
  const double slope_above2 = (kSlopeFraction * a_max) * (kSlopeFraction * a_max);
  const auto value_and_slope = [&](double u, double& f, double& s) {
    evaluateAccelerationAndSlope(knots, n, p, H, u, f, s);
  };
  double slope_left = 0.0;
  int slope_row = -1;  // the row whose slope slope_left holds
  for (int j = 0; j + 1 < M && max_acc2 <= a_max2; ++j) {
    const double h = rows.u[j + 1] - rows.u[j];
    if (!(h > 0.0) || std::max(rows.acc2[j], rows.acc2[j + 1]) < slope_above2) continue;
    const double s0 = slope_row == j ? slope_left : rowSlope(*rows.table, j, H);
    const double s1 = rowSlope(*rows.table, j + 1, H);
    slope_left = s1;
    slope_row = j + 1;
    if (s0 <= 0.0 && s1 >= 0.0) continue;  // the cubic has no interior maximum
    const double estimate = hermiteExtrema(rows.acc2[j], rows.acc2[j + 1], s0, s1, h).max_value;
    if (estimate <= std::max(rows.acc2[j], rows.acc2[j + 1])) continue;
    if (estimate < refine_above2) {
      max_acc2 = std::max(max_acc2, estimate);
      continue;
    }
    max_acc2 = std::max(max_acc2, hermitePeakSearch(value_and_slope, rows.u[j], rows.acc2[j], s0, rows.u[j + 1],
                                                    rows.acc2[j + 1], s1));
  }

  // (2) Dips of |P'|: on each interval, the cubic Hermite model of |P'|² from its values and slopes (2 g)
  // at both rows predicts its minimum; where that minimum could make |a| (which scales as 1/|P'|²) exceed the
  // threshold, the interval is searched for the peak of |a|.
  for (int j = 0; j + 1 < M && max_acc2 <= a_max2; ++j) {
    const double h = rows.u[j + 1] - rows.u[j];
    if (!(h > 0.0)) continue;
    const double f0 = q[j].sigma2, f1 = q[j + 1].sigma2, d0 = 2.0 * q[j].g, d1 = 2.0 * q[j + 1].g;
    if (d0 >= 0.0 && d1 <= 0.0) continue;  // |P'|² rises then falls (or is monotone): no interior minimum
    const double secant = (f1 - f0) / h;
    // The cubic departs from its chord by at most (h / 4) max(|d0 - secant|, |d1 - secant|): skip the
    // intervals where it cannot dip below 1 / kDipRatio of the smaller row value.
    const double base_sigma2 = std::min(f0, f1);
    if (0.25 * h * std::max(std::abs(d0 - secant), std::abs(d1 - secant)) <= (1.0 - 1.0 / kDipRatio) * base_sigma2)
      continue;
    const HermiteExtrema dip = hermiteExtrema(f0, f1, d0, d1, h);
    if (dip.t_min < 0.0) continue;
    if (dip.min_value > 0.0) {
      // A shallow dip changes |a| smoothly: the peak search above covers it.
      const double ratio = base_sigma2 / dip.min_value;
      if (ratio < kDipRatio) continue;
      const double predicted2 = std::max(rows.acc2[j], rows.acc2[j + 1]) * ratio * ratio;
      if (predicted2 < refine_above2 || predicted2 <= max_acc2) continue;
    }
    // |a| peaks near the dip, not necessarily at it (the speed changes too): search the interval for it.
    const double peak = goldenMaximum(acc_at, rows.u[j], rows.u[j + 1], kDipSteps);
    max_acc2 = std::max(max_acc2, peak * peak);
  }

  // (3) Intervals the rows do not resolve.
  const double limit = kResolvedChange * kResolvedChange;
  for (int j = 0; j + 1 < M && max_acc2 <= a_max2; ++j) {
    const double h2 = (rows.u[j + 1] - rows.u[j]) * (rows.u[j + 1] - rows.u[j]);
    if (h2 * q[j].second2 <= limit * q[j].sigma2 && h2 * q[j + 1].second2 <= limit * q[j + 1].sigma2) continue;
    const double peak = goldenMaximum(acc_at, rows.u[j], rows.u[j + 1], kDipSteps);
    max_acc2 = std::max(max_acc2, peak * peak);
  }
  return max_acc2;
}

/// Position at any u in [0, 1] on the clamped knot vector `knots` (degree p, n control points).
inline Vec3 evaluatePosition(const std::vector<double>& knots, int n, int p, const double* H, double u) {
  const int span = findSpan(n - 1, p, u, knots.data());
  double Nb[8];
  basisFunctions(span, u, p, knots.data(), Nb);
  double A[4] = {0, 0, 0, 0};
  const double* h = H + 5 * (span - p);
  for (int k = 0; k <= p; ++k, h += 5) {
    A[0] += Nb[k] * h[0];
    A[1] += Nb[k] * h[1];
    A[2] += Nb[k] * h[2];
    A[3] += Nb[k] * h[4];
  }
  return Vec3(A[0] / A[3], A[1] / A[3], A[2] / A[3]);
}

inline void toHomogeneous(const ControlPoint& c, double* h) {
  h[0] = c.weight * c.position.x();
  h[1] = c.weight * c.position.y();
  h[2] = c.weight * c.position.z();
  h[3] = c.weight * c.speed;
  h[4] = c.weight;
}

}  // namespace arena::detail
