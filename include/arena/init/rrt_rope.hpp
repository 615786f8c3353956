#pragma once
/// @file Seeding: RRT-Connect (OMPL) + the deterministic rope shortcut of RRT-Rope
/// (Petit & Lussier Desbiens, IEEE SMC 2021), implemented here because OMPL 1.5.2 has no ropeShortcutPath.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "arena/core/geometry.hpp"

namespace arena {

class Environment;

struct RopeSettings {
  double node_spacing = 5.0;     ///< δ_rope (m): the final path has nodes every δ_rope metres
  double time_limit_s = 1.0;     ///< RRT-Connect time limit
  double rrt_range = 0.0;        ///< RRT-Connect step (m); 0 lets OMPL choose
  std::uint64_t seed = 1;
};

enum class SeedStatus { ok, no_path };

struct RopePath {
  SeedStatus status = SeedStatus::no_path;
  std::vector<Vec3> rrt_path;    ///< RRT-Connect's path (for diagnostics)
  std::vector<Vec3> nodes;       ///< rope-shortened path, equidistant nodes (start and goal included)
  double length = 0.0;           ///< of `nodes`
  double planning_time_s = 0.0;
  std::string reason;            ///< set when status == no_path
};

/// Finds a collision-free polyline from start to goal inside env.bounds() (validity: Environment::pointFree;
/// edges: Environment::segmentFree, exact), shortens it with the rope and resamples it every node_spacing
/// metres (at least 2 intermediate nodes, so that a degree-3 curve has enough control points). Deterministic
/// for a seed. An unreachable goal is status no_path with a reason, not an exception; a start or goal not
/// free throws InvalidInput naming it.
RopePath planRopePath(const Environment& env, const Vec3& start, const Vec3& goal, const RopeSettings& settings);

/// The rope shortcut alone on any valid polyline (exposed for tests): repeatedly pulls each node toward
/// the straight line between its neighbours while edges stay free, then resamples every node_spacing.
std::vector<Vec3> ropeShortcut(const std::vector<Vec3>& path, double node_spacing,
                               const std::function<bool(const Vec3&, const Vec3&)>& segment_free);

}  // namespace arena
