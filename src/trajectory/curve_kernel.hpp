#pragma once
// Internal: the hot evaluation of a 4D NURBS (x, y, z, v) from homogeneous control points (w x, w y, w z,
// w v, w), at tabulated parameters (BasisTable) or at any parameter. Shared by the evaluator and the dense
// check so that both compute exactly the same curve.

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/trajectory/basis.hpp"
#include "arena/trajectory/basis_table.hpp"
#include "arena/trajectory/time_parametrisation.hpp"
#include "arena/trajectory/trajectory.hpp"
#include "trajectory/acceleration_slope.hpp"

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
inline void accelerationAndSlope(const double* A0, const double* A1, const double* A2, const double* A3,
                                 double speed_floor, double& acc2, double& slope) {
  double C[4], D1[4], D2[4], D3[4];
  rationalDerivatives(A0, A1, A2, C, D1, D2);
  rationalThirdDerivative(A0, A1, A2, A3, C, D1, D2, D3);
  const Vec3 dP(D1[0], D1[1], D1[2]), ddP(D2[0], D2[1], D2[2]), dddP(D3[0], D3[1], D3[2]);
  acc2 = pathAcceleration(dP, ddP, C[3], D1[3], speed_floor).squaredNorm();
  slope = pathAccelerationSlope(dP, ddP, dddP, C[3], D1[3], D2[3], speed_floor);
}

/// d|a|²/du alone from the homogeneous sums A^(0..3) (the rows already hold |a|²).
inline double slopeFromSums(const double* A0, const double* A1, const double* A2, const double* A3,
                            double speed_floor) {
  double C[4], D1[4], D2[4], D3[4];
  rationalDerivatives(A0, A1, A2, C, D1, D2);
  rationalThirdDerivative(A0, A1, A2, A3, C, D1, D2, D3);
  const Vec3 dP(D1[0], D1[1], D1[2]), ddP(D2[0], D2[1], D2[2]), dddP(D3[0], D3[1], D3[2]);
  return pathAccelerationSlope(dP, ddP, dddP, C[3], D1[3], D2[3], speed_floor);
}

/// d|a|²/du at tabulated row j (degree P).
template <int P>
inline double rowSlopeOfDegree(const BasisTable& table, int j, const double* H, double speed_floor) {
  const double* N = table.values(j);
  const double* h = H + 5 * table.firstIndex(j);
  // (x, y, z, v) in a vector of four, the weight apart, as in the evaluator's rows.
  typedef double v4 __attribute__((vector_size(32)));
  v4 X[4] = {};
  double W[4] = {};
#pragma GCC unroll 8
  for (int k = 0; k <= P; ++k, h += 5) {
    v4 hv;
    std::memcpy(&hv, h, sizeof hv);
#pragma GCC unroll 4
    for (int d = 0; d < 4; ++d) {
      const double b = N[d * (P + 1) + k];
      X[d] += b * hv;
      W[d] += b * h[4];
    }
  }
  double A[4][5];
  for (int d = 0; d < 4; ++d) {
    for (int c = 0; c < 4; ++c) A[d][c] = X[d][c];
    A[d][4] = W[d];
  }
  return slopeFromSums(A[0], A[1], A[2], A[3], speed_floor);
}

/// d|a|²/du at tabulated row j.
inline double rowSlope(const BasisTable& table, int j, const double* H, double speed_floor) {
  switch (table.degree()) {  // BasisTable allows degrees 1 to 7
    case 1: return rowSlopeOfDegree<1>(table, j, H, speed_floor);
    case 2: return rowSlopeOfDegree<2>(table, j, H, speed_floor);
    case 3: return rowSlopeOfDegree<3>(table, j, H, speed_floor);
    case 4: return rowSlopeOfDegree<4>(table, j, H, speed_floor);
    case 5: return rowSlopeOfDegree<5>(table, j, H, speed_floor);
    case 6: return rowSlopeOfDegree<6>(table, j, H, speed_floor);
    default: return rowSlopeOfDegree<7>(table, j, H, speed_floor);
  }
}

/// One curve's homogeneous sums A(u) = sum_k N_k(u) (w P, w)_k as polynomials on each knot span, in the power
/// form t = (u - U_s) / (U_{s+1} - U_s) of BasisTable::powerBasis. A span's coefficients are computed the first
/// time a parameter in it is asked for (the searches between rows touch a few spans per curve); A and its
/// derivatives then cost a few sums over powers of t instead of A2.3 and the sums over the control points. The caller
/// provides the storage (the evaluator keeps it on its stack): coefficientCount(table) doubles and
/// spanCount(table) flags.
class SpanPolynomials {
 public:
  static int spanCount(const BasisTable& table) { return table.controlPointCount() - table.degree(); }
  static int coefficientCount(const BasisTable& table) { return spanCount(table) * (table.degree() + 1) * 5; }

  SpanPolynomials(const BasisTable& table, const double* H, double* coefficients, unsigned char* ready)
      : table_(table), H_(H), coefficients_(coefficients), ready_(ready) {
    std::fill(ready_, ready_ + spanCount(table), static_cast<unsigned char>(0));
  }

  const double* homogeneous() const { return H_; }

  /// A^(0), ..., A^(ORDERS - 1) (ORDERS <= 4) at u in the knot range.
  template <int ORDERS>
  void evaluate(double u, double A[4][5]) {
    switch (table_.degree()) {  // BasisTable allows degrees 1 to 7
      case 1: return evaluateDegree<1, ORDERS>(u, A);
      case 2: return evaluateDegree<2, ORDERS>(u, A);
      case 3: return evaluateDegree<3, ORDERS>(u, A);
      case 4: return evaluateDegree<4, ORDERS>(u, A);
      case 5: return evaluateDegree<5, ORDERS>(u, A);
      case 6: return evaluateDegree<6, ORDERS>(u, A);
      default: return evaluateDegree<7, ORDERS>(u, A);
    }
  }

  /// An upper bound of the distance from every point of the curve's (x, y, z) on [ua, ub] to the segment
  /// [pa, pb] (the caller passes the arc's ends): the largest distance from the segment of the control points
  /// of the arc's rational Bézier pieces, one per knot span it meets. With positive weights an arc lies in
  /// its control points' convex hull, and the segment's ρ-neighbourhood is convex. +infinity where a piece's
  /// weight is not positive. The bound shrinks as (ub - ua)² under bisection, as the arc's deviation does.
  double chordDeviationBound(double ua, double ub, const Vec3& pa, const Vec3& pb) {
    switch (table_.degree()) {
      case 1: return chordDeviationBoundOfDegree<1>(ua, ub, pa, pb);
      case 2: return chordDeviationBoundOfDegree<2>(ua, ub, pa, pb);
      case 3: return chordDeviationBoundOfDegree<3>(ua, ub, pa, pb);
      case 4: return chordDeviationBoundOfDegree<4>(ua, ub, pa, pb);
      case 5: return chordDeviationBoundOfDegree<5>(ua, ub, pa, pb);
      case 6: return chordDeviationBoundOfDegree<6>(ua, ub, pa, pb);
      default: return chordDeviationBoundOfDegree<7>(ua, ub, pa, pb);
    }
  }

 private:
  template <int P>
  double chordDeviationBoundOfDegree(double ua, double ub, const Vec3& pa, const Vec3& pb) {
    const double* U = table_.knots().data();
    const int last = table_.controlPointCount() - 1;
    const Vec3 chord = pb - pa;
    const double chord2 = chord.squaredNorm();
    const double inv_chord2 = chord2 > 0.0 ? 1.0 / chord2 : 0.0;
    double worst2 = 0.0;
    // One control point (w x, w y, w z, w) of a piece: false if its weight is not positive.
    const auto consider = [&](const double* b) {
      if (!(b[3] > 0.0)) return false;
      const Vec3 x = Vec3(b[0], b[1], b[2]) / b[3] - pa;
      const double t = std::min(std::max(x.dot(chord) * inv_chord2, 0.0), 1.0);
      worst2 = std::max(worst2, (x - t * chord).squaredNorm());
      return true;
    };
    for (int span = table_.span(ua); span <= last && U[span] < ub; ++span) {
      if (U[span + 1] <= U[span]) continue;  // an empty span (repeated knot)
      const double* c = coefficients<P>(span);
      const double length = U[span + 1] - U[span];
      const double t0 = (std::max(ua, U[span]) - U[span]) / length, t1 = (std::min(ub, U[span + 1]) - U[span]) / length;
      const double h = t1 - t0;
      // (w x, w y, w z, w) of the piece in the power form of s in [0, 1], t = t0 + h s: the Taylor shift to t0
      // by repeated synthetic division, then the scaling by h^k.
      double d[P + 1][4];
#pragma GCC unroll 8
      for (int e = 0; e <= P; ++e) {
        d[e][0] = c[e * 5];
        d[e][1] = c[e * 5 + 1];
        d[e][2] = c[e * 5 + 2];
        d[e][3] = c[e * 5 + 4];
      }
      if (t0 != 0.0) {
#pragma GCC unroll 8
        for (int k = 0; k < P; ++k)
#pragma GCC unroll 8
          for (int e = P - 1; e >= k; --e)
#pragma GCC unroll 4
            for (int m = 0; m < 4; ++m) d[e][m] += t0 * d[e + 1][m];
      }
      double hk = h;
#pragma GCC unroll 8
      for (int k = 1; k <= P; ++k, hk *= h)
#pragma GCC unroll 4
        for (int m = 0; m < 4; ++m) d[k][m] *= hk;
      // The interior Bézier control points (power to Bernstein): b_i = sum_{k <= i} C(i, k) / C(P, k) d_k. The
      // end points are the arc's ends.
#pragma GCC unroll 8
      for (int i = 1; i < P; ++i) {
        double b[4] = {0.0, 0.0, 0.0, 0.0};
#pragma GCC unroll 8
        for (int k = 0; k <= i; ++k) {
          const double f = binomialRatio(P, i, k);
#pragma GCC unroll 4
          for (int m = 0; m < 4; ++m) b[m] += f * d[k][m];
        }
        if (!consider(b)) return std::numeric_limits<double>::infinity();
      }
      // A piece that starts or ends inside the arc (at a knot) has that end on the curve, not on the chord: its
      // first control point is d_0, its last the sum of the d_k.
      if (U[span] > ua || U[span + 1] < ub) {
        double last_point[4] = {0.0, 0.0, 0.0, 0.0};
        for (int k = 0; k <= P; ++k)
          for (int m = 0; m < 4; ++m) last_point[m] += d[k][m];
        if (!consider(d[0]) || !consider(last_point)) return std::numeric_limits<double>::infinity();
      }
    }
    return std::sqrt(worst2);
  }

  // C(i, k) / C(p, k), folded at compile time in the unrolled loops above.
  static constexpr double binomialRatio(int p, int i, int k) {
    double ratio = 1.0;  // prod_{j < k} (i - j) / (p - j)
    for (int j = 0; j < k; ++j) ratio = ratio * (i - j) / (p - j);
    return ratio;
  }

  template <int P, int ORDERS>
  void evaluateDegree(double u, double A[4][5]) {
    const double* U = table_.knots().data();
    const int span = table_.span(u);
    const double* c = coefficients<P>(span);
    const double inv_length = 1.0 / (U[span + 1] - U[span]);
    const double t = (u - U[span]) * inv_length;
    double power[P + 1];  // t^e
    power[0] = 1.0;
#pragma GCC unroll 8
    for (int e = 1; e <= P; ++e) power[e] = power[e - 1] * t;
    // A^(o)(u) = inv_length^o sum_{e >= o} e! / (e - o)! c_e t^(e - o).
    double scale = 1.0;
#pragma GCC unroll 4
    for (int o = 0; o < ORDERS; ++o, scale *= inv_length) {
      double sum[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
#pragma GCC unroll 8
      for (int e = o; e <= P; ++e) {
        const double f = fallingFactorial(e, o) * power[e - o];
#pragma GCC unroll 5
        for (int k = 0; k < 5; ++k) sum[k] += f * c[e * 5 + k];
      }
#pragma GCC unroll 5
      for (int k = 0; k < 5; ++k) A[o][k] = sum[k] * scale;
    }
  }

  // e! / (e - o)!, folded at compile time in the unrolled loops above.
  static constexpr double fallingFactorial(int e, int o) {
    double f = 1.0;
    for (int i = 0; i < o; ++i) f *= e - i;
    return f;
  }

  // c[e * 5 + k]: the coefficient of t^e of component k on `span`.
  template <int P>
  const double* coefficients(int span) {
    const int index = span - P;
    double* c = coefficients_ + static_cast<std::size_t>(index) * (P + 1) * 5;
    if (!ready_[index]) {
      const double* M = table_.powerBasis(span);
      const double* h = H_ + 5 * index;
      for (int e = 0; e <= P; ++e) {
        double sum[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
#pragma GCC unroll 8
        for (int i = 0; i <= P; ++i) {
          const double m = M[i * (P + 1) + e];
#pragma GCC unroll 5
          for (int k = 0; k < 5; ++k) sum[k] += m * h[5 * i + k];
        }
        for (int k = 0; k < 5; ++k) c[e * 5 + k] = sum[k];
      }
      ready_[index] = 1;
    }
    return c;
  }

  const BasisTable& table_;
  const double* H_;
  double* coefficients_;
  unsigned char* ready_;
};

/// Path acceleration at any u.
inline Vec3 evaluateAcceleration(SpanPolynomials& curve, double u, double speed_floor) {
  double A[4][5];
  curve.evaluate<3>(u, A);
  double C[4], D1[4], D2[4];
  rationalDerivatives(A[0], A[1], A[2], C, D1, D2);
  return pathAcceleration(Vec3(D1[0], D1[1], D1[2]), Vec3(D2[0], D2[1], D2[2]), C[3], D1[3], speed_floor);
}

/// |a|² and d|a|²/du at any u (for the peak search between rows).
inline void evaluateAccelerationAndSlope(SpanPolynomials& curve, double u, double speed_floor, double& acc2,
                                         double& slope) {
  double A[4][5];
  curve.evaluate<4>(u, A);
  accelerationAndSlope(A[0], A[1], A[2], A[3], speed_floor, acc2, slope);
}

/// The curve at every row of a BasisTable, as tabulateRows writes it: |a|² (pathAccelerationSquaredNorm with the
/// speed floor), the row quantities |P'|², P'·P'', |P''|², and the curve (x, y, z, v). Each array holds at least
/// table.size() rounded up to whole blocks (BasisTable::kBlockRows).
struct TabulatedRows {
  double* acc2;
  double* sigma2;
  double* g;
  double* second2;
  double* curve[4];
};

/// Tabulates the curve with homogeneous control points H at every row of `table`, four rows at once in vector
/// lanes. Returns the largest |a|² of the rows; stops after the first block with a row above `stop_above2`
/// and returns the largest |a|² up to that row (the rows after it are then left untabulated).
double tabulateRows(const BasisTable& table, const double* H, double speed_floor, double stop_above2,
                    const TabulatedRows& rows);

/// Per tabulated row (increasing u): |a|² and the row quantities, one array each (so that the pass over all
/// intervals vectorises); `table` gives d|a|²/du at a row when the search needs it. `quiet` is the caller's
/// scratch of count bytes.
struct AccelerationRows {
  int count = 0;
  const double* u = nullptr;
  const double* acc2 = nullptr;
  const double* sigma2 = nullptr;   // |P'|²
  const double* g = nullptr;        // P'·P''
  const double* second2 = nullptr;  // |P''|²
  const BasisTable* table = nullptr;
  unsigned char* quiet = nullptr;
  double speed_floor = 0.0;  // v_floor of the acceleration (pathAcceleration); the rows' acc2 must use it too
  RowQuantities quantities(int j) const { return {g[j], sigma2[j], second2[j]}; }
};

// A local maximum of |a| above this fraction of a_max is located precisely.
constexpr double kRefineFraction = 0.7;
// The same for AccelerationPurpose::feasibility.
constexpr double kFeasibilityRefineFraction = 0.9;
// kSlopeFraction for AccelerationPurpose::feasibility: a peak between rows below 0.7 a_max that reaches a_max
// needs the overshoot (1 / 0.7 = 1.43) that one between rows below 0.5 a_max needs to reach kRefineFraction.
// Degrees 1-3 only: at degree 5 the optimiser found a peak of 2.85 m/s² between resolved rows reading 1.52 and
// 0.70 (a_max 2.2; env4, Evaluator.AccelerationPeakTheOptimiserHidAtDegreeFive), an overshoot of 1.9; from
// degree 4 on, kSlopeFraction.
constexpr double kFeasibilitySlopeFraction = 0.7;

/// What AccelerationSearch is for.
enum class AccelerationPurpose {
  maximum,      ///< the maximum of |a| (the dense check's metric): located to rounding from kRefineFraction a_max
                ///< up (kPrecisePeakIterations, kPreciseGoldenSteps), an estimate to 1 % below
  feasibility,  ///< whether |a| exceeds a_max: peaks are modelled only on intervals reaching
                ///< kFeasibilitySlopeFraction a_max and located precisely only from kFeasibilityRefineFraction
                ///< a_max up (the optimiser)
};
// Rows below this fraction of a_max at both ends of an interval skip the Hermite peak test (1): a peak
// between them that reaches kRefineFraction a_max needs an overshoot the resolution test (3) flags.
constexpr double kSlopeFraction = 0.5;
constexpr int kPeakIterations = 12;
constexpr int kDipSteps = 12;
// AccelerationPurpose::maximum locates every searched peak to rounding: the dense check's maximum decides
// whether a trajectory meets a_max (checkDensely), and 12 steps left it up to 5e-6 below the peak.
constexpr int kPrecisePeakIterations = 60;
constexpr int kPreciseGoldenSteps = 60;

/// When hermitePeakSearch stops: the model predicts the value to `value` (relative) where the slope is flat
/// (|s| h <= `slope` f), or after `iterations` steps.
struct PeakPrecision {
  double value = 1e-4, slope = 1e-3;
  int iterations = kPeakIterations;
};
// A dip of |P'|² predicted below 1/kDipRatio of its rows' values is searched.
constexpr double kDipRatio = 1.25;
// An interval over which P' may change by more than this fraction of its length (h |P''| / |P'| at either
// end) is not resolved by its rows: the tangent can turn about, |P'| can collapse, and |a| can spike inside.
// Such an interval is split (AccelerationSearch). Optimised curves often turn sharply just after a
// slow start, where the first sample intervals are not resolved: splitting them costs a few evaluations.
// 1.0 let a peak and a dip through within one interval on a real-map plan (ratio 0.71 there, both end slopes
// positive, the cubic monotone); a smaller value splits more intervals.
constexpr double kResolvedChange = 0.5;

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
  int stationary = 0;           ///< stationary points inside (0, h), whatever their values
};
inline HermiteExtrema hermiteExtrema(double f0, double f1, double d0, double d1, double h) {
  HermiteExtrema e{std::max(f0, f1), std::min(f0, f1)};
  // Two divisions instead of five: this runs at every interval the acceleration search models.
  const double inv_h = 1.0 / h;
  const double secant = (f1 - f0) * inv_h;
  const double c2 = (3.0 * secant - 2.0 * d0 - d1) * inv_h, c3 = (d0 + d1 - 2.0 * secant) * (inv_h * inv_h);
  const auto consider = [&](double t) {
    if (!(t > 0.0 && t < h)) return;
    ++e.stationary;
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
      const double root = std::sqrt(disc), inv_3c3 = 1.0 / (3.0 * c3);
      consider((-c2 + root) * inv_3c3);
      consider((-c2 - root) * inv_3c3);
    }
  }
  return e;
}

/// The peak of |a|² on [lo, hi] from its values and slopes at both ends, a bracket kept by the slopes' signs:
/// each step evaluates (value and slope) the cubic Hermite model's maximum, kept 5 % inside the bracket, or
/// the bracket's middle when the last two steps did not halve it (a model that keeps proposing points near
/// one end, as from a zero slope at a standing start, would otherwise creep), and replaces the end on the
/// far side of the peak by it. It stops as `precision` says (by default when the model predicts the value to
/// 1e-4 and the slope there is flat, |s| h <= 1e-3 f, or after kPeakIterations steps). With `settle_below` (the
/// feasibility search's a_max²) it stops earlier where the model predicts the value to 1 % and the peak stays
/// 2 % under settle_below: the question is then only whether the peak exceeds it. Returns the largest value
/// evaluated.
template <class F>
double hermitePeakSearch(const F& value_and_slope, double lo, double flo, double slo, double hi, double fhi,
                         double shi, double settle_below = 0.0, const PeakPrecision& precision = {}) {
  double best = std::max(flo, fhi);
  double width_before = 2.0 * (hi - lo), width_last = hi - lo;  // the bracket two steps and one step ago
  for (int it = 0; it < precision.iterations; ++it) {
    const double h = hi - lo;
    if (!(h > 0.0)) break;
    const HermiteExtrema e = hermiteExtrema(flo, fhi, slo, shi, h);
    const bool bisect = h > 0.5 * width_before || e.t_max < 0.0;
    const double u = bisect ? lo + 0.5 * h : lo + std::clamp(e.t_max, 0.05 * h, 0.95 * h);
    double f, s;
    value_and_slope(u, f, s);
    best = std::max(best, f);
    const double peak = std::max(f, e.max_value);
    if (!bisect && std::abs(f - e.max_value) <= 1e-2 * peak && 1.02 * peak < settle_below) break;
    if (!bisect && std::abs(f - e.max_value) <= precision.value * std::max(f, e.max_value) &&
        std::abs(s) * h <= precision.slope * f)
      break;
    if (s > 0.0) {
      lo = u, flo = f, slo = s;
    } else {
      hi = u, fhi = f, shi = s;
    }
    width_before = width_last;
    width_last = h;
  }
  return best;
}

/// Test (3) at one end of an interval of squared length h2: P' may change there by more than kResolvedChange of
/// its length across the interval (h |P''| / |P'| > kResolvedChange).
inline bool unresolvedAt(double h2, double sigma2, double second2) {
  return h2 * second2 > (kResolvedChange * kResolvedChange) * sigma2;
}

/// The early exits of dipBetween(): false where |P'|² (values f0, f1, slopes d0, d1 at the ends) cannot dip
/// below 1/kDipRatio of its smaller end value.
inline bool dipPossible(double f0, double f1, double d0, double d1, double h) {
  const bool monotone_or_peak = (d0 >= 0.0) & (d1 <= 0.0);  // no interior minimum
  const double secant = (f1 - f0) / h;
  // The cubic departs from its chord by at most (h / 4) max(|d0 - secant|, |d1 - secant|).
  const bool deep_enough = 0.25 * h * std::max(std::abs(d0 - secant), std::abs(d1 - secant)) >
                           (1.0 - 1.0 / kDipRatio) * std::min(f0, f1);
  return !monotone_or_peak & deep_enough;
}

/// quiet[j] for every interval (row j, row j + 1): whether AccelerationSearch would do nothing there: resolved
/// at both ends (3), both rows below `slope_above2` (1), and no dip of |P'|² possible (2). The same tests as
/// AccelerationSearch::interval(), peakBetween() and dipBetween() (up to fused multiply-adds in the AVX2
/// build, which can only move a threshold by an ulp), on the row arrays and without branches, so that the
/// loop vectorises (curve_kernel.cpp): most intervals of a curve are quiet, and they then cost a few
/// instructions each.
void markQuietIntervals(const AccelerationRows& rows, double slope_above2);

/// One end of an interval of the acceleration search: |a|², the row quantities, and d|a|²/du once known.
struct SearchPoint {
  double u, acc2;
  RowQuantities q;
  double slope = 0.0;       // d|a|²/du from the right (the table's rows are right-sided at knots)
  double left_slope = 0.0;  // from the left, where they differ (interior knots, degree >= 3)
  bool has_slope = false, has_left_slope = false;
  bool at_knot = false;
  int row = -1;  // the tabulated row it is (its slope is computed from the table when needed), or -1
};

/// The maximum of |a|² over the whole curve from its tabulated rows, where the rows can miss it. Each
/// interval between consecutive rows is examined:
/// (3) an interval its ends do not resolve (P' may change by more than kResolvedChange of its length across
///     it: h |P''| / |P'| above it at either end, as at a near-cusp, where the tangent can turn about and
///     |P'| collapse) is split at its middle, recursively (at most kMaxSplits deep, then a golden-section
///     search), and the halves are examined in turn;
/// (1) on a resolved interval, the cubic Hermite model of |a|² from its values and exact slopes (d|a|²/du) at
///     both ends predicts an interior peak; where the prediction comes near a_max the peak is located
///     precisely (hermitePeakSearch);
/// (2) at a dip of |P'| inside a resolved interval: both terms of the acceleration scale as 1/|P'| or
///     1/|P'|², so a narrow near-cusp of the curve (where it doubles back at a non-zero speed) spikes there
///     however fine the rows are. The interval is searched (golden section on |a|) whenever a cubic model of
///     |P'|² predicts the dip could matter.
/// The search stops as soon as |a|² exceeds a_max² somewhere: the trajectory is infeasible, and that value
/// (a lower bound of the true maximum) measures the violation well enough for the optimiser.
class AccelerationSearch {
 public:
  static constexpr int kMaxSplits = 8;

  AccelerationSearch(SpanPolynomials& curve, const AccelerationRows& rows, double a_max, AccelerationPurpose purpose)
      : curve_(curve),
        rows_(rows),
        a_max2_(a_max * a_max),
        refine_above2_(squared(a_max * (purpose == AccelerationPurpose::feasibility ? kFeasibilityRefineFraction
                                                                                     : kRefineFraction))),
        slope_above2_(squared(a_max * (purpose == AccelerationPurpose::feasibility && rows.table->degree() <= 3
                                           ? kFeasibilitySlopeFraction
                                           : kSlopeFraction))),
        purpose_(purpose),
        peak_precision_(purpose == AccelerationPurpose::maximum ? PeakPrecision{1e-12, 1e-9, kPrecisePeakIterations}
                                                                 : PeakPrecision{}),
        golden_steps_(purpose == AccelerationPurpose::maximum ? kPreciseGoldenSteps : kDipSteps) {}

  double run() {
    const int M = rows_.count;
    for (int j = 0; j < M; ++j) max_acc2_ = std::max(max_acc2_, rows_.acc2[j]);
    if (max_acc2_ > a_max2_ || M < 2) return max_acc2_;
    // Peaks are also modelled near the curve's own maximum (from 0.6 of it), so that the reported maximum
    // stays within a few percent of the true one on curves far below a_max.
    if (purpose_ == AccelerationPurpose::maximum) slope_above2_ = std::min(slope_above2_, 0.36 * max_acc2_);
    markQuietIntervals(rows_, slope_above2_);
    SearchPoint left = rowPoint(0);
    bool left_is_row = true;  // `left` holds row j (with its slope, if the interval before computed it)
    for (int j = 0; j + 1 < M && max_acc2_ <= a_max2_; ++j) {
      if (rows_.quiet[j]) {
        left_is_row = false;
        continue;
      }
      if (!left_is_row) left = rowPoint(j);
      SearchPoint right = rowPoint(j + 1);
      interval(left, right, 0);
      left = right;  // keeps its slope if one was computed
      left_is_row = true;
    }
    return max_acc2_;
  }

 private:
  static double squared(double x) { return x * x; }

  SearchPoint rowPoint(int j) const {
    SearchPoint point;
    point.u = rows_.u[j];
    point.acc2 = rows_.acc2[j];
    point.q = rows_.quantities(j);
    point.row = j;
    point.at_knot = rows_.table->atInteriorKnot(j);
    return point;
  }

  SearchPoint evaluatedPoint(double u) {
    double A[4][5], C[4], D1[4], D2[4], D3[4];
    curve_.evaluate<4>(u, A);
    rationalDerivatives(A[0], A[1], A[2], C, D1, D2);
    rationalThirdDerivative(A[0], A[1], A[2], A[3], C, D1, D2, D3);
    const Vec3 dP(D1[0], D1[1], D1[2]), ddP(D2[0], D2[1], D2[2]), dddP(D3[0], D3[1], D3[2]);
    SearchPoint point;
    point.u = u;
    setRowQuantities(dP, ddP, point.q);
    point.acc2 =
        pathAccelerationSquaredNorm(point.q.sigma2, dP.cross(ddP).squaredNorm(), C[3], D1[3], rows_.speed_floor);
    point.slope = pathAccelerationSlope(dP, ddP, dddP, C[3], D1[3], D2[3], rows_.speed_floor);
    point.has_slope = true;
    return point;
  }

  double slope(SearchPoint& point) const {
    if (!point.has_slope) {
      point.slope = rowSlope(*rows_.table, point.row, curve_.homogeneous(), rows_.speed_floor);
      point.has_slope = true;
    }
    return point.slope;
  }

  // The slope at the right end of an interval: from the left span at an interior knot, where P''' jumps
  // (degree >= 3; below that the table has a row just left of each knot, and |a| itself jumps there).
  double leftSlope(SearchPoint& point) {
    if (!point.at_knot || rows_.table->degree() <= 2) return slope(point);
    if (!point.has_left_slope) {
      double acc2;
      evaluateAccelerationAndSlope(curve_, std::nextafter(point.u, 0.0) - 1e-12, rows_.speed_floor, acc2,
                                   point.left_slope);
      point.has_left_slope = true;
    }
    return point.left_slope;
  }

  double accelerationAt(double u) { return evaluateAcceleration(curve_, u, rows_.speed_floor).norm(); }

  void interval(SearchPoint& a, SearchPoint& b, int depth) {
    const double h = b.u - a.u;
    if (!(h > 0.0)) return;
    const double h2 = h * h;
    // (3) Not resolved: split. (1) also asks for a split where its cubic model cannot be trusted.
    if (unresolvedAt(h2, a.q.sigma2, a.q.second2) || unresolvedAt(h2, b.q.sigma2, b.q.second2) || !peakBetween(a, b, h)) {
      if (depth >= kMaxSplits) {
        const double peak = goldenMaximum([&](double u) { return accelerationAt(u); }, a.u, b.u, golden_steps_);
        max_acc2_ = std::max(max_acc2_, peak * peak);
        return;
      }
      SearchPoint middle = evaluatedPoint(0.5 * (a.u + b.u));
      max_acc2_ = std::max(max_acc2_, middle.acc2);
      if (max_acc2_ > a_max2_) return;
      interval(a, middle, depth + 1);
      if (max_acc2_ > a_max2_) return;
      interval(middle, b, depth + 1);
      return;
    }
    if (max_acc2_ <= a_max2_) dipBetween(a, b, h);
  }

  // (1) Peaks of |a|² between the ends, from the Hermite model with the slopes of both ends (computed only
  // where the interval reaches kSlopeFraction a_max). Returns false, asking for a split, where the cubic has
  // two interior stationary points (a maximum and a minimum, whatever their values): |a|² then rises and
  // falls within the interval faster than a cubic follows (a curvature peak and a dip beside it), and the
  // model's maximum can be far too low (2.38 m/s² read as 1.53 on an env2 plan, 2.45 hidden under a row
  // reading 1.99 on env7).
  bool peakBetween(SearchPoint& a, SearchPoint& b, double h) {
    if (std::max(a.acc2, b.acc2) < slope_above2_) return true;
    const double s0 = slope(a), s1 = leftSlope(b);
    if (s0 <= 0.0 && s1 >= 0.0) return true;  // the cubic has no interior maximum
    const HermiteExtrema model = hermiteExtrema(a.acc2, b.acc2, s0, s1, h);
    if (model.stationary == 2) return false;
    const double estimate = model.max_value;
    if (estimate <= std::max(a.acc2, b.acc2)) return true;
    const auto value_and_slope = [&](double u, double& f, double& s) {
      evaluateAccelerationAndSlope(curve_, u, rows_.speed_floor, f, s);
    };
    if (estimate < refine_above2_) {
      // A low prediction is checked once at the model's maximum: a narrow curvature peak can stand far above
      // the cubic (2.34 m/s² where it predicted 1.49 on a real-map plan). Where the two disagree by more
      // than 2 %, the peak is searched as a high prediction would be.
      double f, slope_there;
      value_and_slope(a.u + model.t_max, f, slope_there);
      max_acc2_ = std::max(max_acc2_, std::max(estimate, f));
      if (f <= 1.02 * estimate) return true;
    }
    const double settle_below = purpose_ == AccelerationPurpose::feasibility ? a_max2_ : 0.0;
    max_acc2_ = std::max(max_acc2_, hermitePeakSearch(value_and_slope, a.u, a.acc2, s0, b.u, b.acc2, s1, settle_below,
                                                      peak_precision_));
    return true;
  }

  // (2) Dips of |P'|: the cubic Hermite model of |P'|² from its values and slopes (2 g) at both ends predicts
  // its minimum; where that minimum could make |a| (which scales as 1/|P'|²) exceed the threshold, the
  // interval is searched for the peak of |a|.
  void dipBetween(const SearchPoint& a, const SearchPoint& b, double h) {
    const double f0 = a.q.sigma2, f1 = b.q.sigma2, d0 = 2.0 * a.q.g, d1 = 2.0 * b.q.g;
    if (!dipPossible(f0, f1, d0, d1, h)) return;
    const double base_sigma2 = std::min(f0, f1);
    const HermiteExtrema dip = hermiteExtrema(f0, f1, d0, d1, h);
    if (dip.t_min < 0.0) return;
    if (dip.min_value > 0.0) {
      // A shallow dip changes |a| smoothly: the peak search covers it.
      const double ratio = base_sigma2 / dip.min_value;
      if (ratio < kDipRatio) return;
      const double predicted2 = std::max(a.acc2, b.acc2) * ratio * ratio;
      if (predicted2 < refine_above2_ || predicted2 <= max_acc2_) return;
    }
    // |a| peaks near the dip, not necessarily at it (the speed changes too): search the interval for it.
    const double peak = goldenMaximum([&](double u) { return accelerationAt(u); }, a.u, b.u, golden_steps_);
    max_acc2_ = std::max(max_acc2_, peak * peak);
  }

  SpanPolynomials& curve_;
  const AccelerationRows& rows_;
  const double a_max2_, refine_above2_;
  double slope_above2_;
  const AccelerationPurpose purpose_;
  const PeakPrecision peak_precision_;
  const int golden_steps_;
  double max_acc2_ = 0.0;
};

inline double refineAccelerationMaximum(SpanPolynomials& curve, const AccelerationRows& rows, double a_max,
                                        AccelerationPurpose purpose = AccelerationPurpose::maximum) {
  return AccelerationSearch(curve, rows, a_max, purpose).run();
}

/// Position at any u.
inline Vec3 evaluatePosition(SpanPolynomials& curve, double u) {
  double A[4][5];
  curve.evaluate<1>(u, A);
  const double inv_w = 1.0 / A[0][4];
  return Vec3(A[0][0] * inv_w, A[0][1] * inv_w, A[0][2] * inv_w);
}

inline void toHomogeneous(const ControlPoint& c, double* h) {
  h[0] = c.weight * c.position.x();
  h[1] = c.weight * c.position.y();
  h[2] = c.weight * c.position.z();
  h[3] = c.weight * c.speed;
  h[4] = c.weight;
}

}  // namespace arena::detail
