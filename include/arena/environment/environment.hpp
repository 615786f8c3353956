#pragma once
/// @file The planning environment: bounds, robot radius, exact occupancy, distance field and zones.

#include <memory>
#include <vector>

#include "arena/environment/distance_field.hpp"
#include "arena/environment/occupancy_grid.hpp"
#include "arena/environment/oriented_box.hpp"
#include "arena/environment/voxel_map.hpp"

namespace arena {

struct EnvironmentSettings {
  Box3 bounds;                       ///< planning bounds for the trajectory (control points are kept inside)
  double robot_radius = 0.5;         ///< m; a point is in collision if an occupied cube is closer than this
  double field_resolution = 0.5;     ///< m; voxel_size / k
  double field_max_distance = 6.0;   ///< m; the field is exact up to this distance (>= r_sdf_max)
  UnknownSpace unknown_space = UnknownSpace::free;
  int threads = 1;                   ///< threads building the distance field (the same field for any count)
};

/// Immutable after construction and safe to share between threads (std::shared_ptr<const Environment>).
class Environment {
 public:
  /// Builds the occupancy grid over bounds grown by field_max_distance and the distance field over the
  /// same region. Throws InvalidInput naming the bad setting (non-positive radius or resolution, invalid
  /// bounds, a zone that fails OrientedBox::validate).
  Environment(const VoxelMap& map, const EnvironmentSettings& settings, std::vector<OrientedBox> zones = {});

  const EnvironmentSettings& settings() const { return settings_; }
  const Box3& bounds() const { return settings_.bounds; }
  double robotRadius() const { return settings_.robot_radius; }
  const OccupancyGrid& occupancy() const { return occupancy_; }
  const DistanceField& field() const { return field_; }
  const std::vector<OrientedBox>& zones() const { return zones_; }

  /// Exact distance from p to the nearest occupied cube, capped at `cap`.
  double exactClearance(const Vec3& p, double cap) const { return occupancy_.distanceToOccupied(p, cap); }

  /// Exact distance from the segment [a, b] to the nearest occupied cube, capped at `cap`.
  double exactSegmentClearance(const Vec3& a, const Vec3& b, double cap) const {
    return occupancy_.segmentDistanceToOccupied(a, b, cap);
  }

  /// Exact: p is inside the bounds and no occupied cube is closer than the robot radius.
  bool pointFree(const Vec3& p) const;

  /// Exact for the whole straight segment [a, b] (sphere tracing on exact clearances; no unchecked gap).
  bool segmentFree(const Vec3& a, const Vec3& b) const;

  /// False only if no path joins a and b whose every point is inside the bounds with a clearance of at least
  /// the robot radius: a proof on the distance field's lattice, for telling an unreachable goal from a search
  /// that ran out of time. Each node n stands for the cube of edge h around it, where no point is clearer
  /// than d(n) + (√3/2) h (d(n) is exact and the distance is 1-Lipschitz); the cubes that could hold a free
  /// point and meet the bounds are flooded from a's, 26-connected (a path passes from a cube to the next
  /// through a face, an edge or a corner). True when b's cube is reached. Linear in the lattice's nodes. It can
  /// only prove what the lattice resolves: a wall thinner than about two field cells may look passable.
  bool mayConnect(const Vec3& a, const Vec3& b) const;

  /// Signed distance to the nearest zone (+infinity without zones) and the index of that zone.
  double nearestZoneDistance(const Vec3& p, int* zone_index = nullptr) const;

 private:
  EnvironmentSettings settings_;
  OccupancyGrid occupancy_;
  DistanceField field_;
  std::vector<OrientedBox> zones_;
};

}  // namespace arena
