#pragma once
/// @file The paper's design vector (eq. design_vector):
///   z = [w_0, x_1, y_1, z_1, |v_1|, w_1, ..., x_{n-1}, y_{n-1}, z_{n-1}, |v_{n-1}|, w_{n-1}, w_n].
/// Start and goal (position and speed) are fixed; only their weights are decision variables.

#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/trajectory/trajectory.hpp"

namespace arena {

/// Box bounds of the decision variables.
struct DesignBounds {
  Box3 position;               ///< planning bounds
  double min_speed = 0.1;      ///< interior speeds in [min_speed, max_speed] (NOTES: the paper's [-v_max, v_max] is a norm)
  double max_speed = 2.0;
  double min_weight = 0.5;
  double max_weight = 2.0;
};

class DesignVectorLayout {
 public:
  /// `interior_points` = n - 1 >= 1 control points between start and goal.
  explicit DesignVectorLayout(int interior_points);

  int interiorPoints() const { return interior_; }
  int controlPointCount() const { return interior_ + 2; }
  std::size_t dimension() const { return 5 * static_cast<std::size_t>(interior_) + 2; }
  std::size_t startWeightIndex() const { return 0; }
  std::size_t goalWeightIndex() const { return dimension() - 1; }
  /// Index of x of interior point i (1-based, 1 <= i <= n - 1); y, z, v, w follow.
  std::size_t interiorIndex(int i) const { return 1 + 5 * static_cast<std::size_t>(i - 1); }

  /// z from the full list of control points (start and goal included; their positions and speeds unused).
  std::vector<double> encode(const std::vector<ControlPoint>& points) const;

  /// The full list of control points: start and goal from the fixed waypoints with weights from z.
  std::vector<ControlPoint> decode(const double* z, const Waypoint& start, const Waypoint& goal) const;

  void bounds(const DesignBounds& b, std::vector<double>& lower, std::vector<double>& upper) const;

 private:
  int interior_;
};

}  // namespace arena
