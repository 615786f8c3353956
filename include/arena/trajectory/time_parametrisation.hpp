#pragma once
/// @file The one time rule of arena, used for the time cost, the energy Δt, the exported timestamps and the
/// dense checks alike.
///
/// The paper's time cost (eq. time_cost) is Σ d_i / |v_{i+1}|, infinite when the goal speed is 0. arena uses
/// instead, for the segment between samples i and i+1 of chord length d_i and speeds v_i, v_{i+1}:
///
///     Δt_i = d_i / max((v_i + v_{i+1}) / 2, v_floor)
///
/// i.e. the mean speed of the segment, floored at v_floor (the `min_speed` parameter, also the lower bound
/// of the interior control-point speeds). It is finite for zero start and goal speeds, and as the samples
/// get denser it converges to t = ∫ ds / max(v(s), v_floor), so a dense re-evaluation agrees with the
/// optimiser's value up to the sampling error. (Without a floor, a speed that falls linearly to 0 at the
/// goal makes the integral diverge logarithmically: more samples, longer durations.)

#include <algorithm>

#include <Eigen/Geometry>  // cross products

#include "arena/core/geometry.hpp"

namespace arena {

/// Δt of one segment (see the file comment).
inline double segmentDuration(double length, double speed_a, double speed_b, double speed_floor) {
  return length / std::max(0.5 * (speed_a + speed_b), speed_floor);
}

/// The acceleration that the limit a_max applies to, for a vehicle that follows the path P(u) with speed
/// v(u) along it (v a function of the position on the path): a = v dv/ds T + V² κ N, with dv/ds = v'(u) / |P'(u)|
/// and V = max(v, v_floor). Where v >= v_floor (everywhere but the first and last millimetres of a standing
/// start or stop) V = v and this is the vehicle's acceleration. Below the floor the time rule moves at v_floor
/// (segmentDuration), a motion of acceleration v_floor² κ N, while the curve's speed reads v dv/ds T + v² κ N:
/// a keeps the tangential part of the one and the normal part of the other, so that |a| bounds both, and it
/// is continuous where v crosses v_floor. Pass speed_floor = 0 for the curve's own reading. `dP`, `ddP` are
/// P'(u) and P''(u); `v`, `dv` are v(u) and v'(u). Zero where |P'| = 0 (no direction defined).
inline Vec3 pathAcceleration(const Vec3& dP, const Vec3& ddP, double v, double dv, double speed_floor) {
  const double sigma2 = dP.squaredNorm();
  if (!(sigma2 > 0.0)) return Vec3::Zero();
  const double inv_sigma2 = 1.0 / sigma2, V = std::max(v, speed_floor);
  // Tangential part v dv/ds T = v v' P' / σ²; normal part V² (P'' - (P''·P') P'/σ²) / σ².
  const double along = ddP.dot(dP) * inv_sigma2;
  return (v * dv * inv_sigma2) * dP + (V * V * inv_sigma2) * (ddP - along * dP);
}

/// |a|² of pathAcceleration from σ² = |P'|², c² = |P' × P''|² and v, v': the tangential part v v' P'/σ² and
/// the normal part (V²/σ²)(P'' - (P'·P''/σ²) P') are orthogonal, and the normal one has length
/// (V²/σ²) |P' × P''| / σ, so |a|² = v² v'²/σ² + V⁴ c²/σ⁶ (the cross product keeps it exact on straight
/// paths, where |P''|² - (P'·P'')²/σ² would cancel). Zero where σ² = 0, as pathAcceleration.
inline double pathAccelerationSquaredNorm(double sigma2, double cross2, double v, double dv, double speed_floor) {
  if (!(sigma2 > 0.0)) return 0.0;
  const double inv_sigma2 = 1.0 / sigma2, V = std::max(v, speed_floor);
  const double beta = V * V * inv_sigma2;
  return (v * v * dv * dv + beta * beta * cross2) * inv_sigma2;
}

}  // namespace arena
