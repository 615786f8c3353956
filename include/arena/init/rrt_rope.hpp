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
  /// Budget of the lattice search and all RRT-Connect runs with their quick ropes (the full ropes come on top).
  double time_limit_s = 1.0;
  double rrt_range = 0.0;        ///< RRT-Connect step (m); 0 lets OMPL choose (a fifth of the bounds' diagonal)
  std::uint64_t seed = 1;
  /// Independent RRT-Connect runs (seeds derived from `seed`). 1 (with rope_candidates 1) is RRT-Rope as
  /// published; more avoids a seed's unlucky homotopy class (docs/seeding.md).
  int rrt_attempts = 16;
  /// Of those runs, the `rope_candidates` whose quickRopeLength is shortest (ties: the earlier run) are
  /// shortened by the full rope, and the shortest rope is kept. A run costs far less than its rope (about a
  /// tenth on the examples), so many runs are screened and few roped.
  int rope_candidates = 2;
  /// Node spacing (m) of the lattice candidate (latticePath, docs/seeding.md), roped beside the RRT-Connect
  /// runs' candidates; 0 leaves it out (the paper's seeding). Rounded to a multiple of the field resolution.
  double lattice_spacing = 1.5;
  /// A* expansions at most for the lattice candidate (bounds its cost on any map).
  int lattice_max_expansions = 50000;
  /// The rope every candidate gets (ropeShortcut); `published` with rrt_attempts 1, rope_candidates 1 and
  /// lattice_spacing 0 is the paper's seeding.
  RopeVariant rope = RopeVariant::arena;
};

/// Where the kept rope came from.
enum class SeedSource { straight_segment, rrt_connect, lattice };
const char* toString(SeedSource source);

enum class SeedStatus { ok, no_path };

struct RopePath {
  SeedStatus status = SeedStatus::no_path;
  SeedSource source = SeedSource::rrt_connect;
  std::vector<Vec3> roped_path;  ///< the path the kept rope shortened (RRT-Connect's, the lattice's or start-goal)
  std::vector<Vec3> nodes;       ///< rope-shortened path, equidistant nodes (start and goal included)
  /// The other full ropes made (the lattice's and the RRT-Connect runs' not kept), shortest first, as `nodes`:
  /// often another homotopy class, which the planner seeds beside the kept one.
  std::vector<std::vector<Vec3>> other_ropes;
  double length = 0.0;           ///< of `nodes`
  double planning_time_s = 0.0;  ///< total: validation + lattice search + RRT-Connect + ropes
  double rrt_time_s = 0.0;       ///< RRT-Connect and the quick ropes (about 0 when start-goal is free)
  double lattice_time_s = 0.0;   ///< the lattice search (its rope is in rope_time_s)
  double rope_time_s = 0.0;      ///< rope shortcut and resampling alone
  std::string reason;            ///< set when status == no_path
  int attempts = 0;              ///< RRT-Connect runs made (0 when the straight segment start-goal is free)
  int ropes = 0;                 ///< full ropes made: the lattice's and the screened runs' (rope_candidates)
  /// quickRopeLength of each run's path, in run order (+infinity for a run that found none)
  std::vector<double> quick_lengths;
  int best_attempt = -1;         ///< index of the run whose rope was kept (-1: the lattice's or start-goal)
  int lattice_expansions = 0;    ///< A* expansions of the lattice search (0: not run)
  double lattice_length = 0.0;   ///< of the lattice candidate's rope (0: none found or not run)
};

/// Finds a collision-free polyline from start to goal inside env.bounds() (validity: Environment::pointFree;
/// edges: Environment::segmentFree, exact): RRT-Connect's runs, screened by their quick ropes, and the lattice
/// candidate (latticePath, when lattice_spacing > 0), which is always roped; shortens them with the rope,
/// keeps the shortest (ties: the lattice's) and resamples it every node_spacing metres (at least 2 intermediate
/// nodes, so that a degree-3 curve has enough control points). Deterministic
/// for a seed. An unreachable goal is status no_path with a reason, not an exception; a start or goal not
/// free throws InvalidInput naming it, so do non-positive or non-finite settings and a goal equal to the start.
/// When the straight segment start-goal is free, the search is skipped (roped_path = {start, goal}).
/// A lattice path and no RRT-Connect path (a run that timed out) is still status ok.
/// Results are identical for equal seeds as long as every RRT-Connect run ends well within the budget.
/// See docs/seeding.md.
RopePath planRopePath(const Environment& env, const Vec3& start, const Vec3& goal, const RopeSettings& settings);

}  // namespace arena
