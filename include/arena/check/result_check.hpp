#pragma once
/// @file An independent check of a saved result: every trajectory re-evaluated from its `nurbs` block alone
/// against the raw voxels, with code that shares nothing with the planner (its own Cox-de Boor evaluation,
/// derivative curves, voxel distances and finite differences), as anyone re-checking a result would. `arena
/// check` runs it.

#include <string>
#include <vector>

#include "arena/environment/voxel_map.hpp"
#include "arena/io/result_io.hpp"

namespace arena {

/// What the check measured on one trajectory, at `samples` parameters equally spaced over its knot range.
struct TrajectoryCheck {
  double min_clearance_m = 0;  ///< exact distance to the nearest occupied cube, capped at radius + 1 m
  double max_speed_mps = 0;
  double max_accel_mps2 = 0;   ///< second differences of the positions over the time rule's timestamps
  /// |a| = |v dv/ds T + V^2 kappa N| (V = max(v, min_speed)) from the curve's own derivatives (derivative
  /// curves and the quotient rule), its maximum at the parameters refined by a golden-section search around
  /// each sampled peak above 0.5 max_acceleration (0 for degree 1, whose curvature is not a function)
  double max_path_accel_mps2 = 0;
  double duration_s = 0;       ///< by the time rule (docs/algorithms.md)
  double length_m = 0;         ///< sum of the chords between the samples
  /// The larger distance of the curve's first and last points from the result's start and goal (m), and of
  /// their speeds from the start's and the goal's (m/s): a trajectory must join them.
  double end_position_gap_m = 0, end_speed_gap_mps = 0;
  bool well_formed = false;    ///< degree, knot count and order, clamped ends, positive weights
  bool within_bounds = false;
};

struct ResultCheck {
  std::vector<TrajectoryCheck> trajectories;  ///< per pareto entry
  int expected_selection = -1;                ///< the vote recomputed (eq. voting_equation), -1 for an empty front
  std::vector<std::string> failures;          ///< one line each: "pareto[3]: clearance 0.41 m < robot radius 0.5 m"
  bool passed() const { return failures.empty(); }
};

/// How far a trajectory's ends may lie from the start and the goal, in position (m) and speed (m/s): rounding.
constexpr double kCheckEndTolerance = 1e-6;
/// The limits the check applies: clearance >= robot radius, speed <= v_max (1e-9), acceleration <= a_max and
/// this tolerance (5 %; second differences are no exact derivative).
constexpr double kCheckAccelerationTolerance = 0.05;
/// The same for the acceleration from the curve's derivatives: rounding only (the planner returns trajectories
/// within a_max to 1e-9, docs/algorithms.md, "The dense check's acceleration").
constexpr double kCheckPathAccelerationTolerance = 1e-9;

/// Checks every trajectory of `result` (its ends at the start and the goal, clearance, bounds, speed,
/// acceleration), the front (mutually
/// non-dominated and distinct objectives) and the vote (the coefficients from eq.
/// coefficient_adjustment_functions and the selection from eq. voting_equation). `samples` >= 1000.
ResultCheck checkResult(const SavedResult& result, const VoxelMap& map, int samples = 20000);

}  // namespace arena
