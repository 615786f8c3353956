#include "arena/objectives/dense_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../trajectory/curve_kernel.hpp"
#include "arc_certification.hpp"
#include "arena/core/error.hpp"
#include "arena/trajectory/basis_table.hpp"

namespace arena {

TrajectoryMetrics denseCheck(const Trajectory& trajectory, const Environment& env, const EnergyModel& energy,
                             const VehicleLimits& limits, int samples) {
  require(samples >= 2, "dense samples", samples, "need at least 2");
  const auto points = trajectory.controlPoints();
  const int n = static_cast<int>(points.size());
  const int p = trajectory.degree();
  require(trajectory.curve().firstParameter() == 0.0 && trajectory.curve().lastParameter() == 1.0, "knots",
          trajectory.curve().lastParameter(), "the dense check expects a knot vector on [0, 1]");
  std::vector<double> H(5 * n);
  for (int i = 0; i < n; ++i) detail::toHomogeneous(points[i], &H[5 * i]);
  const auto& knots = trajectory.curve().knots();
  // Rows: `samples` uniform parameters and the curve's own distinct interior knots (for degrees <= 2 with a
  // parameter just below each), in increasing order: BasisTable::uniform's rows, shared and cached for the
  // planner's uniform knot vectors (one table for a whole front).
  std::shared_ptr<const BasisTable> shared;
  if (knots == clampedUniformKnots(n, p)) {
    shared = BasisTable::uniform(n, p, samples, /*with_knots=*/true);
  } else {
    std::vector<double> u(samples);
    for (int j = 0; j < samples; ++j) u[j] = static_cast<double>(j) / (samples - 1);
    u.back() = 1.0;
    for (std::size_t i = p + 1; i + p + 1 < knots.size(); ++i)
      if (knots[i] != knots[i - 1]) {
        u.push_back(knots[i]);
        if (p <= 2) u.push_back(std::nextafter(knots[i], 0.0) - 1e-12);  // as BasisTable::uniform
      }
    std::sort(u.begin(), u.end());
    u.erase(std::unique(u.begin(), u.end()), u.end());
    shared = std::make_shared<const BasisTable>(knots, p, std::move(u));
  }
  const BasisTable& table = *shared;
  const std::vector<double>& u = table.parameters();
  const int rows = table.size();

  const DistanceField& field = env.field();
  const double r = env.robotRadius();
  const double err = field.resolution() * (std::sqrt(3.0) / 2.0);
  std::vector<Vec3> pos(rows);
  std::vector<double> speed(rows), trilinear(rows), margin(rows), acc2(rows);
  std::vector<double> sigma2(rows), g(rows), second2(rows);
  std::vector<unsigned char> quiet(rows);
  TrajectoryMetrics m;
  m.within_bounds = true;
  for (int j = 0; j < rows; ++j) {
    Vec3 x, a;
    double v;
    detail::RowQuantities q;
    detail::evaluateTabulated(table, j, H.data(), limits.min_speed, x, v, a, &q);
    sigma2[j] = q.sigma2;
    g[j] = q.g;
    second2[j] = q.second2;
    acc2[j] = a.squaredNorm();
    pos[j] = x;
    speed[j] = v;
    m.max_speed_mps = std::max(m.max_speed_mps, v);
    m.within_bounds = m.within_bounds && env.bounds().contains(x);
    trilinear[j] = field.distance(x);
  }
  detail::AccelerationRows accel_rows;
  accel_rows.count = rows;
  accel_rows.u = u.data();
  accel_rows.acc2 = acc2.data();
  accel_rows.sigma2 = sigma2.data();
  accel_rows.g = g.data();
  accel_rows.second2 = second2.data();
  accel_rows.quiet = quiet.data();
  accel_rows.table = &table;
  accel_rows.speed_floor = limits.min_speed;
  std::vector<double> span_coefficients(detail::SpanPolynomials::coefficientCount(table));
  std::vector<unsigned char> span_ready(detail::SpanPolynomials::spanCount(table));
  detail::SpanPolynomials curve(table, H.data(), span_coefficients.data(), span_ready.data());
  m.max_accel_mps2 = std::sqrt(detail::refineAccelerationMaximum(curve, accel_rows, limits.max_acceleration));
  samples = rows;

  double min_trilinear = std::numeric_limits<double>::infinity(), sum = 0.0;
  for (int j = 0; j < samples; ++j) {
    min_trilinear = std::min(min_trilinear, trilinear[j]);
    sum += trilinear[j];
    if (j > 0) {
      const Vec3 chord = pos[j] - pos[j - 1];
      const double dt = segmentDuration(chord.norm(), speed[j - 1], speed[j], limits.min_speed);
      m.length_m += chord.norm();
      m.duration_s += dt;
      m.energy_J += energy.power(chord, 0.5 * (speed[j - 1] + speed[j])) * dt;
    }
  }
  m.mean_clearance_m = sum / samples;
  // Exact minimum clearance, up to the field's reach (max_distance - the trilinear error, beyond which the
  // field cannot tell the rows apart: the value reported for a trajectory that never comes closer). The
  // exact value of a row lies within err of its trilinear value, so rows are queried from the smallest
  // trilinear value up, each capped by the best so far, until no remaining row can beat it.
  const double reach = std::max(field.maxDistance() - err, r);
  std::vector<int> candidates;
  for (int j = 0; j < samples; ++j)
    if (trilinear[j] - err < std::min(reach, min_trilinear + err)) candidates.push_back(j);
  std::sort(candidates.begin(), candidates.end(), [&](int a, int b) { return trilinear[a] < trilinear[b]; });
  m.min_clearance_m = reach;
  for (int j : candidates) {
    if (trilinear[j] - err >= m.min_clearance_m) break;
    m.min_clearance_m = std::min(m.min_clearance_m, env.exactClearance(pos[j], m.min_clearance_m));
  }
  for (int j = 0; j < samples; ++j) margin[j] = detail::clearanceMargin(env, pos[j], 0.0);

  bool free = true;
  for (int j = 0; j < samples && free; ++j) free = margin[j] >= 0.0;
  // With the deviation bound: the dense check is the planner's proof of the front (arc_certification.hpp).
  const detail::CurveArcs</*Bounded=*/true> arcs(env, curve);
  const auto margin_at = [&](const Vec3& x, double need) { return detail::clearanceMargin(env, x, need); };
  for (int j = 0; j + 1 < samples && free; ++j)
    free = detail::certifyArc(arcs, margin_at, table.parameter(j), pos[j], margin[j], table.parameter(j + 1),
                              pos[j + 1], margin[j + 1]) == 0.0;
  m.collision_free = free;
  return m;
}

}  // namespace arena
