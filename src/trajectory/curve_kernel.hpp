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

/// Position, speed and path acceleration at tabulated parameter j (A4.2 for the rational derivatives).
inline void evaluateTabulated(const BasisTable& table, int j, const double* H, Vec3& position, double& speed,
                              Vec3& acceleration, double* g = nullptr, double* sigma2 = nullptr) {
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
  if (g) *g = dP.dot(ddP);
  if (sigma2) *sigma2 = dP.squaredNorm();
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

/// Per tabulated row (increasing u): |a|², g = P'·P'' and σ² = |P'|².
struct AccelerationRows {
  int count = 0;
  const double* u = nullptr;
  const double* acc2 = nullptr;
  const double* g = nullptr;
  const double* sigma2 = nullptr;
};

// A local maximum of |a| above this fraction of a_max is located precisely.
constexpr double kRefineFraction = 0.7;
constexpr int kPeakSteps = 10;
constexpr int kDipSteps = 12;
// A dip of |P'|² predicted below 1/kDipRatio of its rows' values is searched.
constexpr double kDipRatio = 1.25;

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

/// The maximum of |a|² over the whole curve from its tabulated rows, where the rows can miss it:
/// (1) between rows around a local maximum of |a|: a parabolic estimate, and a golden-section search where
///     the estimate comes near a_max;
/// (2) at a dip of |P'| between two rows: both terms of the acceleration scale as 1/|P'| or 1/|P'|², so a
///     narrow near-cusp of the curve (where it doubles back at a non-zero speed) spikes there however fine the
///     rows are. The interval is searched (golden section on |a|) whenever a cubic model of |P'|² predicts the
///     dip could matter.
inline double refineAccelerationMaximum(const std::vector<double>& knots, int n, int p, const double* H,
                                        const AccelerationRows& rows, double a_max) {
  const int M = rows.count;
  double max_acc2 = 0.0;
  for (int j = 0; j < M; ++j) max_acc2 = std::max(max_acc2, rows.acc2[j]);
  // Already above a_max at a row: infeasible whatever lies between rows, and the rows' value (a lower bound
  // of the true maximum) measures the violation well enough for the search.
  if (max_acc2 > a_max * a_max) return max_acc2;
  const auto acc_at = [&](double u) { return evaluateAcceleration(knots, n, p, H, u).norm(); };

  // (1) Peaks: the parabola through a local maximum and its neighbours estimates it; where the estimate comes
  // near a_max the peak is located precisely.
  const auto estimate_peak = [&](int j) {
    const double u0 = rows.u[j - 1], u1 = rows.u[j], u2 = rows.u[j + 1];
    const double f0 = std::sqrt(rows.acc2[j - 1]), f1 = std::sqrt(rows.acc2[j]), f2 = std::sqrt(rows.acc2[j + 1]);
    const double d01 = (f1 - f0) / (u1 - u0), d12 = (f2 - f1) / (u2 - u1), curvature = (d12 - d01) / (u2 - u0);
    double estimate = f1;
    if (curvature < 0.0) {
      const double vertex = 0.5 * (u0 + u1) - d01 / (2.0 * curvature);
      if (vertex > u0 && vertex < u2)
        estimate = std::max(f1, f1 + d01 * (vertex - u1) + curvature * (vertex - u0) * (vertex - u1));
    }
    return estimate;
  };
  const auto is_peak = [&](int j) { return rows.acc2[j - 1] <= rows.acc2[j] && rows.acc2[j + 1] <= rows.acc2[j]; };
  const double refine_above = kRefineFraction * a_max;
  for (int j = 1; j + 1 < M && max_acc2 <= a_max * a_max; ++j) {
    if (!is_peak(j)) continue;
    const double estimate = estimate_peak(j);
    if (estimate < refine_above) {
      max_acc2 = std::max(max_acc2, estimate * estimate);
      continue;
    }
    const double peak = goldenMaximum(acc_at, rows.u[j - 1], rows.u[j + 1], kPeakSteps);
    max_acc2 = std::max(max_acc2, peak * peak);
  }

  // (2) Dips of |P'|: on each interval, the cubic Hermite model of |P'|² from its values and slopes (2 g)
  // at both rows predicts its minimum; where that minimum could make |a| (which scales as 1/|P'|²) exceed the
  // threshold, a golden-section search for the minimum of |P'|² around the prediction follows, tracking |a|.
  const double threshold2 = (kRefineFraction * a_max) * (kRefineFraction * a_max);
  for (int j = 0; j + 1 < M && max_acc2 <= a_max * a_max; ++j) {
    const double h = rows.u[j + 1] - rows.u[j];
    const double f0 = rows.sigma2[j], f1 = rows.sigma2[j + 1], d0 = 2.0 * rows.g[j], d1 = 2.0 * rows.g[j + 1];
    if (d0 >= 0.0 && d1 <= 0.0) continue;  // |P'|² rises then falls (or is monotone): no interior minimum
    const double secant = (f1 - f0) / h;
    // The cubic departs from its chord by at most (h / 4) max(|d0 - secant|, |d1 - secant|): skip the
    // intervals where it cannot dip below 1 / kDipRatio of the smaller row value.
    const double base = std::min(f0, f1);
    if (0.25 * h * std::max(std::abs(d0 - secant), std::abs(d1 - secant)) <= (1.0 - 1.0 / kDipRatio) * base) continue;
    const double c2 = (3.0 * secant - 2.0 * d0 - d1) / h, c3 = (d0 + d1 - 2.0 * secant) / (h * h);
    // Interior stationary points of the cubic: d0 + 2 c2 t + 3 c3 t² = 0.
    double t_min = -1.0, f_min = std::min(f0, f1);
    const auto consider = [&](double t) {
      if (!(t > 0.0 && t < h)) return;
      const double f = f0 + t * (d0 + t * (c2 + t * c3));
      if (f < f_min) {
        f_min = f;
        t_min = t;
      }
    };
    if (std::abs(c3) < 1e-300) {
      if (c2 != 0.0) consider(-d0 / (2.0 * c2));
    } else {
      const double disc = c2 * c2 - 3.0 * c3 * d0;
      if (disc >= 0.0) {
        const double root = std::sqrt(disc);
        consider((-c2 + root) / (3.0 * c3));
        consider((-c2 - root) / (3.0 * c3));
      }
    }
    if (t_min < 0.0) continue;
    const double base_acc2 = std::max(rows.acc2[j], rows.acc2[j + 1]);
    const double base_sigma2 = std::min(f0, f1);
    if (f_min > 0.0) {
      // A shallow dip changes |a| smoothly: the peak search above covers it.
      const double ratio = base_sigma2 / f_min;
      if (ratio < kDipRatio) continue;
      const double predicted2 = base_acc2 * ratio * ratio;
      if (predicted2 < threshold2 || predicted2 <= max_acc2) continue;
    }
    // |a| peaks near the dip, not necessarily at it (the speed changes too): search the interval for it.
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
