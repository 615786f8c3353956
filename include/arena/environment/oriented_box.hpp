#pragma once
/// @file Non-insertion zones (paper Sec. IV-A, "convex hulls modeled as oriented bounding boxes").

#include <string>

#include <Eigen/Geometry>

#include "arena/core/geometry.hpp"

namespace arena {

/// An oriented box: centre, half extents along its own axes, and the rotation whose columns are those axes
/// in world coordinates.
struct OrientedBox {
  std::string label;
  Vec3 center = Vec3::Zero();
  Vec3 half_extents = Vec3::Ones();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();

  /// From yaw (about z), pitch (about y), roll (about x), in radians: R = Rz(yaw) Ry(pitch) Rx(roll).
  static OrientedBox fromYawPitchRoll(std::string label, const Vec3& center, const Vec3& half_extents,
                                      double yaw, double pitch, double roll);

  /// Exact signed Euclidean distance: positive outside, 0 on the surface, minus the depth inside.
  double signedDistance(const Vec3& p) const;

  /// The smallest axis-aligned box holding it: half sizes sum_j |R_ij| e_j about the centre.
  Box3 bounds() const;

  /// Throws InvalidInput (naming `field`) on non-finite values, non-positive extents or a non-rotation.
  void validate(const std::string& field) const;
};

}  // namespace arena
