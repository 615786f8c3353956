#pragma once
/// @file The 4D NURBS trajectory of the paper (Sec. IV-A): control points (x, y, z, v) with weights.

#include <optional>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/trajectory/nurbs_curve.hpp"

namespace arena {

/// One control point of the 4D curve: position, speed norm v, weight w.
struct ControlPoint {
  Vec3 position = Vec3::Zero();
  double speed = 0.0;
  double weight = 1.0;
};

/// The state of the vehicle at one curve parameter u.
struct TrajectorySample {
  double t = 0.0;   ///< s, by the time rule of time_parametrisation.hpp (0 at the start)
  double u = 0.0;
  Vec3 position = Vec3::Zero();
  double speed = 0.0;                     ///< the curve's 4th coordinate, m/s
  Vec3 velocity = Vec3::Zero();           ///< speed times the unit tangent
  Vec3 acceleration = Vec3::Zero();       ///< v dv/ds T + V² κ N, V = max(v, speed floor) (pathAcceleration)
};

struct SampledTrajectory {
  std::vector<TrajectorySample> samples;
  double duration() const { return samples.empty() ? 0.0 : samples.back().t; }
  double length() const;  ///< sum of chords between samples
};

class Trajectory {
 public:
  /// Takes a 4D curve (x, y, z, v). Throws InvalidInput if the dimension is not 4 or a control speed is
  /// negative.
  explicit Trajectory(NurbsCurve curve);

  /// Degree p with a clamped uniform knot vector on [0, 1].
  static Trajectory fromControlPoints(int degree, const std::vector<ControlPoint>& points);

  const NurbsCurve& curve() const { return curve_; }
  int degree() const { return curve_.degree(); }
  std::vector<ControlPoint> controlPoints() const;

  /// Position, speed, velocity and acceleration at u (t left at 0: time needs the samples before u). The
  /// acceleration is pathAcceleration's with `speed_floor` (0: the curve's own reading; the time rule's v_floor:
  /// the one a_max limits).
  TrajectorySample state(double u, double speed_floor = 0.0) const;

  /// `count` >= 2 samples at u_j = j / (count - 1), timed by segmentDuration with `speed_floor`, their
  /// accelerations with the same floor.
  SampledTrajectory sample(int count, double speed_floor) const;

 private:
  NurbsCurve curve_;
};

/// A least-squares fit (The NURBS Book, Sec. 9.4.1): `count` control points, weights 1, of degree p on the clamped
/// uniform knot vector, whose curve starts and ends at the first and last of `points` and is otherwise nearest to
/// them in x, y, z and speed, at parameters uniform in their index (the spacing Trajectory::sample gives, so a
/// sampled trajectory keeps its speed profile). `second`, when given, pins the second control point's position
/// (a pinned start tangent). Throws InvalidInput unless there are at least 2 count points and
/// 1 <= degree < count.
std::vector<ControlPoint> fitControlPoints(const std::vector<ControlPoint>& points, int degree, int count,
                                           const std::optional<Vec3>& second = std::nullopt);

}  // namespace arena
