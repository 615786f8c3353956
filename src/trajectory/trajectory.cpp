#include "arena/trajectory/trajectory.hpp"

#include <string>

#include "arena/core/error.hpp"
#include "arena/trajectory/time_parametrisation.hpp"

namespace arena {

double SampledTrajectory::length() const {
  double total = 0.0;
  for (std::size_t i = 1; i < samples.size(); ++i) total += (samples[i].position - samples[i - 1].position).norm();
  return total;
}

Trajectory::Trajectory(NurbsCurve curve) : curve_(std::move(curve)) {
  require(curve_.dimension() == 4, "trajectory dimension", curve_.dimension(), "a trajectory is a 4D curve (x, y, z, v)");
  for (int i = 0; i < curve_.controlPointCount(); ++i)
    require(curve_.controlPoints()(i, 3) >= 0.0, "control_points[" + std::to_string(i) + "].speed",
            curve_.controlPoints()(i, 3), "a speed norm cannot be negative");
}

Trajectory Trajectory::fromControlPoints(int degree, const std::vector<ControlPoint>& points) {
  Eigen::MatrixXd P(points.size(), 4);
  Eigen::VectorXd w(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    P.row(i) << points[i].position.transpose(), points[i].speed;
    w[i] = points[i].weight;
  }
  return Trajectory(NurbsCurve::clampedUniform(degree, std::move(P), std::move(w)));
}

std::vector<ControlPoint> Trajectory::controlPoints() const {
  std::vector<ControlPoint> out(curve_.controlPointCount());
  for (int i = 0; i < curve_.controlPointCount(); ++i) {
    out[i].position = curve_.controlPoints().row(i).head<3>().transpose();
    out[i].speed = curve_.controlPoints()(i, 3);
    out[i].weight = curve_.weights()[i];
  }
  return out;
}

TrajectorySample Trajectory::state(double u, double speed_floor) const {
  const Eigen::MatrixXd d = curve_.derivatives(u, 2);
  TrajectorySample s;
  s.u = u;
  s.position = d.row(0).head<3>().transpose();
  s.speed = d(0, 3);
  const Vec3 dP = d.row(1).head<3>().transpose();
  const Vec3 ddP = d.row(2).head<3>().transpose();
  const double norm = dP.norm();
  s.velocity = norm > 0.0 ? Vec3(dP * (s.speed / norm)) : Vec3::Zero();
  s.acceleration = pathAcceleration(dP, ddP, s.speed, d(1, 3), speed_floor);
  return s;
}

SampledTrajectory Trajectory::sample(int count, double speed_floor) const {
  require(count >= 2, "sample count", count, "need at least 2 samples");
  require(speed_floor > 0.0, "speed floor", speed_floor, "must be positive");
  SampledTrajectory out;
  out.samples.resize(count);
  const double u0 = curve_.firstParameter(), u1 = curve_.lastParameter();
  for (int j = 0; j < count; ++j) {
    const double u = (j + 1 == count) ? u1 : u0 + (u1 - u0) * j / (count - 1);
    out.samples[j] = state(u, speed_floor);
    if (j > 0) {
      const auto& a = out.samples[j - 1];
      auto& b = out.samples[j];
      b.t = a.t + segmentDuration((b.position - a.position).norm(), a.speed, b.speed, speed_floor);
    }
  }
  return out;
}

}  // namespace arena
