#pragma once
/// @file Parameters of the paper's objectives and hard constraints (Sec. IV-A, Table I).

#include <functional>

#include "arena/core/geometry.hpp"
#include "arena/power/quadric_power_model.hpp"

namespace arena {

/// How the non-insertion cost combines several zones. The paper's eq. convex_hull_cost sums over the hulls
/// but calls d the distance "to the nearest convex hull" and says the cost is normalised; both readings are
/// offered.
enum class ZoneAggregation {
  nearest,  ///< F_ch from the nearest zone only (in [0, 1], default)
  sum,      ///< Σ over zones, as eq. convex_hull_cost is printed (can exceed 1)
};

struct ObjectiveSettings {
  double sdf_radius_min = 1.0;  ///< r_sdf_min (m): F_sdf = 1 at or below
  double sdf_radius_max = 5.0;  ///< r_sdf_max (m): F_sdf = 0 at or above
  double zone_radius = 2.0;     ///< r_ch_max (m): influence radius of the non-insertion zones
  double sdf_weight = 0.5;      ///< k_a (normalised with k_b to k_a + k_b = 1)
  double zone_weight = 0.5;     ///< k_b
  ZoneAggregation zone_aggregation = ZoneAggregation::nearest;
};

struct VehicleLimits {
  double max_speed = 2.0;         ///< v_max (m/s): bound of the control-point speeds
  double max_acceleration = 2.2;  ///< a_max (m/s²): hard constraint
  double min_speed = 0.1;         ///< m/s: lower bound of interior control speeds and the time rule's floor
};

/// Steady power P(direction, speed) in W. The paper's model ignores speed (the quadric at cruise speed);
/// `speed_dependent`, when set, replaces it (power issue).
struct EnergyModel {
  QuadricPowerModel quadric;
  std::function<double(const Vec3& direction, double speed)> speed_dependent;
  double power(const Vec3& direction, double speed) const {
    return speed_dependent ? speed_dependent(direction, speed) : quadric.power(direction);
  }
  /// The same along a chord whose length is known.
  double power(const Vec3& chord, double length, double speed) const {
    return speed_dependent ? speed_dependent(chord, speed) : quadric.power(chord, length);
  }
};

/// F_sdf of eq. sdf_cost in its continuous form (NOTES.md): (r_min / (r_max - r_min)) (r_max / d - 1),
/// 1 at d <= r_min, 0 at d >= r_max.
inline double sdfCost(double d, double r_min, double r_max) {
  if (d <= r_min) return 1.0;
  if (d >= r_max) return 0.0;
  return (r_min / (r_max - r_min)) * (r_max / d - 1.0);
}

/// One zone's term of eq. convex_hull_cost: 1 inside (d <= 0), 1 - d / r_ch between, 0 beyond r_ch.
inline double zoneCost(double d, double r_ch) {
  if (d <= 0.0) return 1.0;
  if (d >= r_ch) return 0.0;
  return 1.0 - d / r_ch;
}

}  // namespace arena
