#pragma once
/// @file A dense Euclidean distance field to the occupied voxels, with trilinear lookup (the paper's SDF).

#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/environment/occupancy_grid.hpp"

namespace arena {

/// k when `resolution` is `voxel_size` / k for an integer k from 1 to 1024 (to 1e-9), else 0: the resolutions a
/// DistanceField accepts, whose nodes include every voxel corner.
int voxelFraction(double voxel_size, double resolution);

/// Distances sampled on a node lattice of spacing h = voxel_size / k (k a positive integer), whose nodes
/// include every voxel corner. Because the nearest point of a closed voxel cube to a lattice node is itself a
/// lattice node, the node values are the exact Euclidean distances to the union of occupied cubes, up to
/// `max_distance` (values are clamped there). Inside obstacles the value is negative: minus the distance to
/// the nearest node outside the occupied set. Between nodes the field is trilinear.
class DistanceField {
 public:
  /// The largest max_distance in field nodes (max_distance / resolution): squared distances in node steps
  /// stay below 2^24, exact in float.
  static constexpr double kMaxNodesToMaxDistance = 4000.0;

  /// Builds the field over `region` (grown to whole cells), the transform's lines on `threads` threads (the
  /// field is the same for any count). Throws InvalidInput unless `resolution` is voxel_size / k for an integer
  /// k >= 1 (to 1e-9), or unless 0 < `max_distance` <= kMaxNodesToMaxDistance · resolution.
  DistanceField(const OccupancyGrid& occupancy, const Box3& region, double resolution, double max_distance,
                int threads = 1);

  /// Trilinear, signed distance (m). Points outside the field's region get the value of the nearest node.
  double distance(const Vec3& p) const;

  /// distance() at each of `count` points, into `out` (one call for a trajectory's samples).
  void distances(const Vec3* points, int count, double* out) const;
  /// The same from the points' coordinates, one array per axis (x[k], y[k], z[k]), four points at a time in
  /// vector lanes; equal to distance() bit for bit.
  void distances(const double* x, const double* y, const double* z, int count, double* out) const;

  /// A rigorous lower bound of the exact distance from `p` to the occupied cubes, from the 8 surrounding
  /// node values (1-Lipschitz: d(p) >= d(node) - |p - node|).
  double lowerBound(const Vec3& p) const;

  /// Trilinear distance and its gradient (for diagnostics and seeding).
  double distance(const Vec3& p, Vec3& gradient) const;

  double resolution() const { return h_; }
  double maxDistance() const { return max_distance_; }
  const Box3& region() const { return region_; }
  const Index3& dims() const { return dims_; }
  /// Value at node (i, j, k), 0 <= i < dims.x() ...
  float node(int i, int j, int k) const { return values_[(static_cast<std::size_t>(k) * dims_.y() + j) * dims_.x() + i]; }
  std::size_t memoryBytes() const { return values_.capacity() * sizeof(float); }

 private:
  double h_;
  double inv_h_ = 0.0;  ///< 1 / h_, so that lookups multiply instead of dividing
  double max_distance_;
  Box3 region_;  ///< region_.min is node (0, 0, 0)
  Index3 dims_;
  std::vector<float> values_;
};

}  // namespace arena
