#pragma once
/// @file Independent re-evaluation of a trajectory from its NURBS definition alone, at many samples, against
/// the raw voxels: what every returned trajectory must pass, and where the result's metrics come from.

#include "arena/environment/environment.hpp"
#include "arena/objectives/objective_settings.hpp"
#include "arena/trajectory/trajectory.hpp"

namespace arena {

struct TrajectoryMetrics {
  double duration_s = 0;        ///< time rule on the dense samples
  double length_m = 0;          ///< sum of dense chords
  double energy_J = 0;          ///< Σ P Δt on the dense samples
  double min_clearance_m = 0;   ///< exact distance from the path to the nearest occupied voxel
  double mean_clearance_m = 0;  ///< mean distance-field value (capped at the field's max distance)
  double max_speed_mps = 0;
  double max_accel_mps2 = 0;
  bool collision_free = false;  ///< certified for the whole curve (clearance balls + bisection, exact)
  bool within_bounds = false;   ///< every dense sample inside the planning bounds
};

/// `samples` >= 1000 uniform parameters (plus the interior knots for the acceleration).
TrajectoryMetrics denseCheck(const Trajectory& trajectory, const Environment& env, const EnergyModel& energy,
                             const VehicleLimits& limits, int samples = 2000);

/// Relative allowance for rounding in meetsLimits's comparison with v_max (the speeds along the curve are convex
/// combinations of control speeds within v_max, so only rounding can exceed it).
constexpr double kLimitRounding = 1e-9;

/// Whether a dense check's metrics meet the hard limits, what every returned trajectory must: certified
/// collision-free, inside the bounds, speed <= v_max (to kLimitRounding) and max |a| <= a_max, the maximum as the
/// dense check locates it (to rounding from 0.7 a_max up).
bool meetsLimits(const TrajectoryMetrics& metrics, const VehicleLimits& limits);

}  // namespace arena
