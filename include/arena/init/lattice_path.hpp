#pragma once
/// @file A deterministic seeding candidate beside RRT-Connect's runs: the shortest path on a coarse sub-lattice
/// of the distance field's nodes (A*), every edge of it free by the field's exact node values alone. RRT-Connect
/// finds a path quickly but in a homotopy class of its seed's choosing; the lattice search finds the shortest
/// class that the lattice resolves, whatever the seed (docs/seeding.md, "The lattice candidate").

#include <vector>

#include "arena/core/geometry.hpp"

namespace arena {

class Environment;

struct LatticePath {
  std::vector<Vec3> points;  ///< start, lattice nodes, goal; empty when the search found no path
  double spacing = 0.0;      ///< the sub-lattice's node spacing used (m): a multiple of the field resolution
  int expansions = 0;        ///< nodes expanded by A*
  bool expansion_limit_reached = false;
};

/// A* (26-connected; the octile distance to the goal, less a constant that keeps it a lower bound, so the path
/// is the shortest on this graph) on the sub-lattice of env.field()'s nodes every s-th node, s =
/// max(1, round(spacing / field resolution)), inside env.bounds(). A node is usable when its exact distance d to
/// the occupied cubes reaches the robot radius r; the edge between usable neighbours a and b of length L is used
/// when d(a) + d(b) - L >= 2 r: every point of it is then at least (d(a) + d(b) - L) / 2 >= r from the
/// obstacles (the distance is 1-Lipschitz), so the path needs no segment test. The start and the goal join the
/// usable nodes within two lattice steps that they see (Environment::segmentFree). Every edge of the result is
/// free (Environment::segmentFree, checked once more). At most `max_expansions` nodes are expanded, so the cost
/// is bounded on any map; memory grows with the nodes reached, not with the map. Deterministic. Narrow passages
/// that no lattice edge certifies are not found; RRT-Connect covers them.
/// Throws InvalidInput for a non-positive or non-finite spacing or a max_expansions below 1.
LatticePath latticePath(const Environment& env, const Vec3& start, const Vec3& goal, double spacing,
                        int max_expansions = 50000);

}  // namespace arena
