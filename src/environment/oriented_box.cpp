#include "arena/environment/oriented_box.hpp"

#include <cmath>

#include "arena/core/error.hpp"

namespace arena {

OrientedBox OrientedBox::fromYawPitchRoll(std::string label, const Vec3& center, const Vec3& half_extents,
                                          double yaw, double pitch, double roll) {
  OrientedBox box;
  box.label = std::move(label);
  box.center = center;
  box.half_extents = half_extents;
  box.rotation = (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
                  Eigen::AngleAxisd(roll, Vec3::UnitX()))
                     .toRotationMatrix();
  return box;
}

double OrientedBox::signedDistance(const Vec3& p) const {
  // In the box frame the box is [-e, e]; q > 0 along the axes where p lies beyond a face.
  const Vec3 q = (rotation.transpose() * (p - center)).cwiseAbs() - half_extents;
  const double outside = q.cwiseMax(0.0).norm();
  const double inside = std::min(q.maxCoeff(), 0.0);
  return outside + inside;
}

Box3 OrientedBox::bounds() const {
  const Vec3 reach = rotation.cwiseAbs() * half_extents;
  return {center - reach, center + reach};
}

void OrientedBox::validate(const std::string& field) const {
  const std::string name = label.empty() ? field : field + " ('" + label + "')";
  if (!center.allFinite()) {
    throw InvalidInput(name + ".center = " + toString(center) + ": must be finite");
  }
  if (!half_extents.allFinite() || (half_extents.array() <= 0.0).any()) {
    throw InvalidInput(name + ".half_extents = " + toString(half_extents) +
                       ": must be finite and positive");
  }
  if (!rotation.allFinite()) {
    throw InvalidInput(name + ".rotation: must be finite");
  }
  const double orthogonality = (rotation.transpose() * rotation - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (orthogonality > 1e-6) {
    throw InvalidInput(name + ".rotation: not orthonormal (max |R^T R - I| = " + describe(orthogonality) + ")");
  }
  const double det = rotation.determinant();
  if (std::abs(det - 1.0) > 1e-6) {
    throw InvalidInput(name + ".rotation: determinant = " + describe(det) + ": must be +1 (a proper rotation)");
  }
}

}  // namespace arena
