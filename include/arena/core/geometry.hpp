#pragma once
/// @file Small geometric value types shared by every part of arena.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace arena {

using Vec3 = Eigen::Vector3d;
using Index3 = Eigen::Vector3i;

/// An axis-aligned box [min, max] in metres (the planning bounds, a map's extent).
struct Box3 {
  Vec3 min = Vec3::Zero();
  Vec3 max = Vec3::Zero();

  /// Whether p lies in the closed box (false for a NaN coordinate). Scalar comparisons: this runs per sample
  /// and per zone in the evaluator, where Eigen's array reductions cost several times more.
  bool contains(const Vec3& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y() && p.z() >= min.z() &&
           p.z() <= max.z();
  }
  /// Whether the two closed boxes share a point.
  bool intersects(const Box3& other) const {
    return min.x() <= other.max.x() && max.x() >= other.min.x() && min.y() <= other.max.y() &&
           max.y() >= other.min.y() && min.z() <= other.max.z() && max.z() >= other.min.z();
  }
  Vec3 size() const { return max - min; }
  /// The box grown by `margin` on every side.
  Box3 expanded(double margin) const { return {min.array() - margin, max.array() + margin}; }
  bool valid() const { return (min.array() < max.array()).all(); }
};

/// "[(x0, y0, z0), (x1, y1, z1)]" with full precision, for messages.
std::string toString(const Box3& box);
/// "(x, y, z)" with full precision, for messages.
std::string toString(const Vec3& point);

/// Sum of the lengths of the edges of a polyline.
double polylineLength(const std::vector<Vec3>& path);

/// Distance from p to the segment [a, b] (to a when a == b).
double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b);

/// The Hausdorff distance between two polylines (each a non-empty point list), from points at most
/// `sample_step` apart along each, measured exactly to the other's edges: at most sample_step / 2 below the exact
/// value, never above it. Throws InvalidInput for an empty polyline or a non-positive sample_step.
double hausdorffDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double sample_step);

/// A fixed end of the trajectory: position and speed norm (paper Sec. IV-A, (x_a, y_a, z_a, v_a)).
struct Waypoint {
  Vec3 position = Vec3::Zero();
  double speed = 0.0;
};

}  // namespace arena
