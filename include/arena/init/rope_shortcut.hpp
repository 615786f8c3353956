#pragma once
/// @file The deterministic rope shortcut of RRT-Rope (Petit & Lussier Desbiens, "RRT-Rope: A deterministic
/// shortening approach for fast near-optimal path planning in large-scale uncluttered 3D environments",
/// IEEE SMC 2021), written for arena because OMPL 1.5.2 has no PathSimplifier::ropeShortcutPath.
/// Pure geometry: the obstacles are seen only through `segment_free`.

#include <functional>
#include <vector>

#include "arena/core/geometry.hpp"

namespace arena {

/// Which rope shortcut (docs/seeding.md, "ropeShortcut"): `arena` adds refinement levels to RRT-Rope's passes and
/// keeps every resampled edge free; `published` is RRT-Rope as published (level 0 alone) with the equidistant
/// nodes the paper makes the control points, whatever their chords cross.
enum class RopeVariant { arena, published };
/// "arena" or "published" (result.json's parameters.planner.rope).
const char* toString(RopeVariant variant);

/// The rope shortcut on any polyline whose edges are free: subdivides the path
/// with intermediate nodes at most min(node_spacing, length / 3) apart, connects each node to the farthest
/// node ahead that it sees (a forward then a backward pass), and repeats until the length stops improving;
/// then resamples at equal arc length, node_spacing at most (at least 3 edges, so at least 4 nodes), keeping a
/// rope corner wherever a resampled edge would not be free. Every edge of the result satisfies segment_free.
/// `published`: the passes of level 0 only, then the equal-arc-length samples as they fall (their chords may cut
/// the rope's corners). Throws InvalidInput for fewer than 2 points, a non-finite point, a bad node_spacing or an
/// input edge that is not free. A path whose rope has zero length (start == goal) gives 4 copies of the start.
std::vector<Vec3> ropeShortcut(const std::vector<Vec3>& path, double node_spacing,
                               const std::function<bool(const Vec3&, const Vec3&)>& segment_free,
                               RopeVariant variant = RopeVariant::arena);

/// The length after one forward and one backward pass of ropeShortcut's level 0 (intermediate nodes every
/// min(node_spacing, length / 3), each connected to the farthest node ahead it sees), without the repeated
/// passes, the refinement levels and the resampling: a cheap estimate of ropeShortcut's length, to rank
/// candidate paths (planRopePath). Same preconditions as ropeShortcut.
double quickRopeLength(const std::vector<Vec3>& path, double node_spacing,
                       const std::function<bool(const Vec3&, const Vec3&)>& segment_free);

}  // namespace arena
