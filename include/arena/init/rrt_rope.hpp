#pragma once
/// @file Seeding: RRT-Connect (OMPL) + the deterministic rope shortcut of RRT-Rope
/// (Petit & Lussier Desbiens, IEEE SMC 2021), implemented here because OMPL 1.5.2 has no ropeShortcutPath.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/init/rope_shortcut.hpp"

namespace arena {

class Environment;

struct RopeSettings {
  double node_spacing = 5.0;     ///< δ_rope (m): the final path has nodes every δ_rope metres
  double time_limit_s = 1.0;     ///< budget of all RRT-Connect runs and their quick ropes (the ropes on top)
  double rrt_range = 0.0;        ///< RRT-Connect step (m); 0 lets OMPL choose (a fifth of the bounds' diagonal)
  std::uint64_t seed = 1;
  /// Independent RRT-Connect runs (seeds derived from `seed`). 1 (with rope_candidates 1) is RRT-Rope as
  /// published; more avoids a seed's unlucky homotopy class (docs/seeding.md).
  int rrt_attempts = 16;
  /// Of those runs, the `rope_candidates` whose quickRopeLength is shortest (ties: the earlier run) are
  /// shortened by the full rope, and the shortest rope is kept. A run costs far less than its rope (about a
  /// tenth on the examples), so many runs are screened and few roped.
  int rope_candidates = 2;
};

enum class SeedStatus { ok, no_path };

struct RopePath {
  SeedStatus status = SeedStatus::no_path;
  std::vector<Vec3> rrt_path;    ///< RRT-Connect's path (for diagnostics)
  std::vector<Vec3> nodes;       ///< rope-shortened path, equidistant nodes (start and goal included)
  double length = 0.0;           ///< of `nodes`
  double planning_time_s = 0.0;  ///< total: validation + RRT-Connect + rope
  double rrt_time_s = 0.0;       ///< RRT-Connect and the quick ropes (about 0 when start-goal is free)
  double rope_time_s = 0.0;      ///< rope shortcut and resampling alone
  std::string reason;            ///< set when status == no_path
  int attempts = 0;              ///< RRT-Connect runs made (0 when the straight segment start-goal is free)
  int ropes = 0;                 ///< of these, the runs shortened by the full rope
  /// quickRopeLength of each run's path, in run order (+infinity for a run that found none)
  std::vector<double> quick_lengths;
  int best_attempt = -1;         ///< index of the run whose rope was kept
};

/// Finds a collision-free polyline from start to goal inside env.bounds() (validity: Environment::pointFree;
/// edges: Environment::segmentFree, exact), shortens it with the rope and resamples it every node_spacing
/// metres (at least 2 intermediate nodes, so that a degree-3 curve has enough control points). Deterministic
/// for a seed. An unreachable goal is status no_path with a reason, not an exception; a start or goal not
/// free throws InvalidInput naming it, so do non-positive or non-finite settings and a goal equal to the start.
/// When the straight segment start-goal is free, RRT-Connect is skipped (rrt_path = {start, goal}).
/// Results are identical for equal seeds as long as every RRT-Connect run ends well within the budget.
/// See docs/seeding.md.
RopePath planRopePath(const Environment& env, const Vec3& start, const Vec3& goal, const RopeSettings& settings);

}  // namespace arena
