#pragma once
/// @file Voxelising procedural geometry the way a LiDAR map holds it: occupied surfaces on the voxel lattice of
/// VoxelMap (voxel (i, j, k) is the cube [i r, (i+1) r] x [j r, (j+1) r] x [k r, (k+1) r]).
///
/// Two rules, one per kind of primitive:
///  - thin members (beams, legs, conductors, cables: capsules of radius rho around a segment) occupy every voxel
///    whose closed cube comes within rho of the segment. With rho = 0 this is the segment's supercover, so a
///    polyline of consecutive segments is a 26-connected chain of voxels with no gap, whatever its direction.
///  - bodies (boxes, spheres, the ground) occupy the voxels whose centre lies within half a voxel of the
///    body's surface, -r/2 < sd(centre) <= r/2 with sd the body's signed distance: a closed shell at least one
///    voxel thick, hollow inside (a LiDAR sees surfaces, not interiors). A plate thinner than a voxel still
///    occupies one layer.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <unordered_set>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/environment/oriented_box.hpp"

namespace arena::scenario {

/// A set of voxel indices at one resolution. Iteration order never leaks out: sorted() is the only way to
/// enumerate, so everything built from a VoxelSet is deterministic.
class VoxelSet {
 public:
  /// Throws InvalidInput unless `resolution` is a positive finite number of metres.
  explicit VoxelSet(double resolution);

  double resolution() const { return resolution_; }
  std::size_t size() const { return keys_.size(); }
  bool empty() const { return keys_.empty(); }

  /// Throws InvalidInput if an index lies outside [-2^20, 2^20).
  void insert(const Index3& voxel);
  bool contains(const Index3& voxel) const;
  /// Adds every voxel of `other` (same resolution, else InvalidInput).
  void merge(const VoxelSet& other);
  /// The voxels ordered by (z, y, x).
  std::vector<Index3> sorted() const;

  /// The voxel whose half-open cube [i r, (i+1) r) x ... contains p.
  Index3 voxelOf(const Vec3& p) const;
  Vec3 center(const Index3& voxel) const { return (voxel.cast<double>().array() + 0.5) * resolution_; }

 private:
  double resolution_;
  std::unordered_set<std::uint64_t> keys_;
};

/// Exact squared Euclidean distance between the segment [a, b] and the axis-aligned box [lo, hi].
double segmentBoxDistanceSquared(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi);

/// A thin member: every voxel whose closed cube comes within `radius` (>= 0, plus 1 nm for rounding) of the
/// segment [a, b].
void addCapsule(VoxelSet& set, const Vec3& a, const Vec3& b, double radius);

/// Consecutive capsules along `points` (a cable or a conductor): 26-connected when radius = 0.
void addPolyline(VoxelSet& set, const std::vector<Vec3>& points, double radius);

/// A body given by a signed distance (negative inside) over the axis-aligned region `extent`: the voxels
/// whose centre c satisfies -r/2 < sd(c) <= r/2. `extent` must contain the body grown by one voxel.
void addSurface(VoxelSet& set, const std::function<double(const Vec3&)>& signed_distance, const Box3& extent);

/// The surface shell of an oriented box (a building, a container, a crane cab, a fence panel).
void addBoxSurface(VoxelSet& set, const OrientedBox& box);

/// The surface shell of a sphere (a tree crown).
void addSphereSurface(VoxelSet& set, const Vec3& center, double radius);

/// Terrain: over the columns whose centres lie in [x0, x1] x [y0, y1], the voxel holding the height
/// h(x, y) of the column centre and the one below it (two layers, so that flat ground prunes well in the
/// octree), extended downwards to the lowest neighbouring top so that steep ground has no hole.
void addGround(VoxelSet& set, double x0, double x1, double y0, double y1,
               const std::function<double(double, double)>& height);

}  // namespace arena::scenario
