#pragma once
/// @file A dense bitset of occupied voxels: the exact collision oracle against the raw map.

#include <cstdint>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/environment/voxel_map.hpp"

namespace arena {

/// What the planner assumes about space the map does not describe (paper: unspecified; the authors: free).
enum class UnknownSpace {
  free,      ///< only occupied voxels are obstacles (default; needed for scans that store no free space)
  occupied,  ///< every voxel inside the grid that is neither occupied nor known free is an obstacle
};

/// Occupied voxels of a VoxelMap inside an index box, at the map's resolution. Voxel (i, j, k) is the
/// closed cube [i r, (i+1) r] x ... Voxels outside the box are treated as free.
class OccupancyGrid {
 public:
  /// Covers every voxel that intersects `region`. Throws InvalidInput on a non-positive resolution or an
  /// invalid region.
  OccupancyGrid(const VoxelMap& map, const Box3& region, UnknownSpace unknown = UnknownSpace::free);

  double voxelSize() const { return voxel_size_; }
  const Index3& minIndex() const { return min_index_; }
  const Index3& dims() const { return dims_; }
  bool occupied(const Index3& voxel) const;
  std::size_t occupiedCount() const { return occupied_count_; }

  /// Exact Euclidean distance from `p` to the nearest occupied voxel cube (0 inside one), or `cap` when
  /// no occupied voxel is closer than `cap`.
  double distanceToOccupied(const Vec3& p, double cap) const;

  /// Exact Euclidean distance from the straight segment [a, b] to the nearest occupied voxel cube (0 where
  /// the segment meets one), or `cap` when no occupied voxel is closer than `cap`. Unlike sphere tracing,
  /// its cost does not grow as the segment grazes a voxel: it visits the occupied voxels within `cap` of
  /// the segment once each.
  double segmentDistanceToOccupied(const Vec3& a, const Vec3& b, double cap) const;

  /// True iff no occupied voxel cube comes strictly closer than `radius` to `p`.
  bool sphereFree(const Vec3& p, double radius) const { return distanceToOccupied(p, radius) >= radius; }

 private:
  double voxel_size_;
  Index3 min_index_;
  Index3 dims_;
  std::vector<std::uint64_t> bits_;
  // Per row (j, k) along x and per plane k: whether it holds an occupied voxel, so that the distance queries
  // skip empty rows and planes (most of them, away from the obstacles) at one test each.
  std::vector<std::uint64_t> row_occupied_;  // bit (k - min z) dims.y + (j - min y)
  std::vector<unsigned char> plane_occupied_;
  bool rowOccupied(int j, int k) const {
    const std::size_t b = static_cast<std::size_t>(k - min_index_.z()) * dims_.y() + (j - min_index_.y());
    return (row_occupied_[b >> 6] >> (b & 63)) & 1U;
  }
  std::size_t occupied_count_ = 0;
};

}  // namespace arena
