#pragma once
// Internal: d|a|²/du, the slope of the path acceleration's squared norm, for the peak search of the hot curve
// evaluation (curve_kernel.hpp). Forced inline there: left to the compiler, bench_plan's total is about 2 %
// slower.

#include <Eigen/Geometry>  // cross products

#include "arena/core/geometry.hpp"

#if defined(__GNUC__)
#define ARENA_ALWAYS_INLINE __attribute__((always_inline))
#else
#define ARENA_ALWAYS_INLINE
#endif

namespace arena::detail {

/// d|a|²/du for pathAccelerationSquaredNorm, from P', P'', P''' and v, v', v''. Above the floor, with
/// σ² = |P'|² and g = P'·P'', a = α P' + β P'' where β = v²/σ² and α = v v'/σ² - v² g/σ⁴, so
/// a' = α' P' + (α + β') P'' + β P''' and d|a|²/du = 2 a·a'. Below it, with c = P' × P'' (so (σ²)' = 2 g and
/// (|c|²)' = 2 c·(P' × P''')) and V = v_floor constant:
///   d|a|²/du = (v² v'²/σ²)' + (V⁴ |c|²/σ⁶)' = 2 v v' (v'² + v v'')/σ² - 2 g v² v'²/σ⁴ + V⁴ ((|c|²)'/σ⁶ - 6 g |c|²/σ⁸).
/// (From above where v = v_floor exactly: |a|² has a kink there.)
ARENA_ALWAYS_INLINE inline double pathAccelerationSlope(const Vec3& dP, const Vec3& ddP, const Vec3& dddP, double v,
                                                        double dv, double ddv, double speed_floor) {
  const double sigma2 = dP.squaredNorm();
  if (!(sigma2 > 0.0)) return 0.0;
  const double s2 = 1.0 / sigma2, s4 = s2 * s2;
  const double g = dP.dot(ddP);
  if (v < speed_floor) {
    const Vec3 c = dP.cross(ddP);
    const double c2 = c.squaredNorm(), dc2 = 2.0 * c.dot(dP.cross(dddP));
    const double V4 = speed_floor * speed_floor * speed_floor * speed_floor;
    const double tangential = 2.0 * v * dv * (dv * dv + v * ddv) * s2 - 2.0 * g * v * v * dv * dv * s4;
    return tangential + V4 * (dc2 - 6.0 * g * c2 * s2) * s4 * s2;
  }
  const double dg = ddP.squaredNorm() + dP.dot(dddP);
  const double alpha = v * dv * s2 - v * v * g * s4, beta = v * v * s2;
  const double dbeta = 2.0 * v * dv * s2 - 2.0 * v * v * g * s4;
  const double dalpha = (dv * dv + v * ddv) * s2 - 2.0 * v * dv * g * s4 - (2.0 * v * dv * g + v * v * dg) * s4 +
                        4.0 * v * v * g * g * s4 * s2;
  const Vec3 a = alpha * dP + beta * ddP;
  const Vec3 da = dalpha * dP + (alpha + dbeta) * ddP + beta * dddP;
  return 2.0 * a.dot(da);
}

}  // namespace arena::detail
