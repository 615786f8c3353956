#pragma once
/// @file Beyond the paper: a steady power model that depends on speed as well as direction.
///
/// The paper's quadric (QuadricPowerModel) is fitted at one cruise speed and ignores speed: flying slower
/// or faster costs the same power, so the energy per metre P/v always falls with speed and the energy
/// objective always prefers v_max. Real rotorcraft power is U-shaped in speed (high at hover, lowest near
/// the minimum-power speed, rising again with parasite drag), see e.g. Zeng, Xu & Zhang 2019.
///
/// This model holds quadrics fitted at several cruise speeds s_1 < ... < s_n and a hover power P_h:
///   P(v̂, s) = P_h + (s / s_1) (P_1(v̂) - P_h)                               for 0 <= s < s_1,
///   P(v̂, s) = P_i(v̂) + (s - s_i) / (s_{i+1} - s_i) (P_{i+1}(v̂) - P_i(v̂))  for s_i <= s < s_{i+1},
///   P(v̂, s) = P_n(v̂)                                                       for s >= s_n (held, not extrapolated).
/// Linear in speed between measured speeds, so it never invents a minimum that the data do not show.

#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/power/quadric_power_model.hpp"

namespace arena {

/// A quadric fitted from steady flights at one cruise speed.
struct CruiseQuadric {
  double speed = 0.0;  ///< m/s, > 0
  QuadricPowerModel model;
};

class SpeedDependentPowerModel {
 public:
  /// Throws InvalidInput unless hover_power is finite and positive, `cruise` is non-empty and every speed
  /// is finite, positive and distinct (the quadrics are sorted by speed here).
  SpeedDependentPowerModel(double hover_power, std::vector<CruiseQuadric> cruise);

  /// Steady power (W) flying along `direction` (need not be normalised) at `speed` (m/s), by the
  /// interpolation above. speed <= 0 (or a zero direction) gives the hover power; NaN speed gives NaN.
  double power(const Vec3& direction, double speed) const;

  double hoverPower() const { return hover_power_; }
  /// Sorted by increasing speed.
  const std::vector<CruiseQuadric>& cruise() const { return cruise_; }

 private:
  double hover_power_ = 0.0;
  std::vector<CruiseQuadric> cruise_;
};

}  // namespace arena
