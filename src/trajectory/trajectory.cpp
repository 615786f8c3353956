#include "arena/trajectory/trajectory.hpp"

#include <string>

#include "arena/core/error.hpp"
#include "arena/trajectory/basis.hpp"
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

std::vector<ControlPoint> fitControlPoints(const std::vector<ControlPoint>& points, int degree, int count,
                                           const std::optional<Vec3>& second) {
  require(count >= 2 && degree >= 1 && degree < count, "fit degree", degree, "needs 1 <= degree < control points");
  require(points.size() >= 2 * static_cast<std::size_t>(count), "fit points", points.size(),
          "a fit needs at least twice as many points as control points (" + std::to_string(count) + ")");
  const std::vector<double> knots = clampedUniformKnots(count, degree);
  const std::size_t K = points.size();
  // Basis values at the points' parameters, u_k = k / (K - 1).
  Eigen::MatrixXd basis = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(K), count);
  std::vector<double> N(degree + 1);
  for (std::size_t k = 0; k < K; ++k) {
    const double u = static_cast<double>(k) / static_cast<double>(K - 1);
    const int span = findSpan(count - 1, degree, u, knots.data());
    basisFunctions(span, u, degree, knots.data(), N.data());
    for (int j = 0; j <= degree; ++j) basis(static_cast<Eigen::Index>(k), span - degree + j) = N[j];
  }
  Eigen::MatrixXd target(static_cast<Eigen::Index>(K), 4);
  for (std::size_t k = 0; k < K; ++k)
    target.row(static_cast<Eigen::Index>(k)) << points[k].position.transpose(), points[k].speed;
  // The solution, fixed rows first: the ends (the curve is clamped) and the pinned second position.
  Eigen::MatrixXd Q = Eigen::MatrixXd::Zero(count, 4);
  Q.row(0) = target.row(0);
  Q.row(count - 1) = target.row(static_cast<Eigen::Index>(K) - 1);
  if (second) Q.block<1, 3>(1, 0) = second->transpose();
  // Columns 0-2 (position) and 3 (speed) separately: a pinned second point has a fixed position, a free speed.
  const auto solve = [&](int column, int columns, int first_free) {
    const int free = count - 1 - first_free;
    if (free <= 0) return;
    const Eigen::MatrixXd rhs =
        target.middleCols(column, columns) - basis.leftCols(first_free) * Q.block(0, column, first_free, columns) -
        basis.col(count - 1) * Q.block(count - 1, column, 1, columns);
    Q.block(first_free, column, free, columns) = basis.middleCols(first_free, free).colPivHouseholderQr().solve(rhs);
  };
  solve(0, 3, second ? 2 : 1);
  solve(3, 1, 1);
  std::vector<ControlPoint> out(count);
  for (int i = 0; i < count; ++i) out[i] = {Q.block<1, 3>(i, 0).transpose(), Q(i, 3), 1.0};
  return out;
}

}  // namespace arena
