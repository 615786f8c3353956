#pragma once
/// @file A vehicle profile: the figures of one drone the planner needs (limits and steady power model).
/// Shipped as YAML under share/vehicles/<name>.yaml (schema in docs/power-model.md; I/O in
/// arena/io/vehicle_profile_io.hpp).

#include <optional>
#include <string>

#include "arena/core/geometry.hpp"
#include "arena/power/quadric_power_model.hpp"
#include "arena/power/speed_dependent_power_model.hpp"

namespace arena {

struct VehicleProfile {
  std::string name;         ///< Identifier, the file stem under share/vehicles.
  std::string description;  ///< Free text: what the vehicle is and where its figures come from.
  double mass_kg = 0.0;
  double max_speed = 2.0;         ///< v_max, m/s (paper default 2.0).
  double max_acceleration = 2.2;  ///< a_max, m/s² (paper default 2.2).
  double cruise_speed = 2.0;      ///< Speed at which the quadric's axis powers were measured, m/s.
  QuadricPowerModel power_model;  ///< The paper's model P(v̂) at cruise_speed.
  /// Optional, beyond the paper: power by direction and speed. When present, power() uses it.
  std::optional<SpeedDependentPowerModel> speed_dependent;

  /// Steady power (W) flying along `direction` (need not be normalised) at `speed` (m/s): the
  /// speed-dependent model when present, else the paper's quadric, which ignores speed.
  double power(const Vec3& direction, double speed) const {
    return speed_dependent ? speed_dependent->power(direction, speed) : power_model.power(direction);
  }
};

}  // namespace arena
