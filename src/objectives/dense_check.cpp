#include "arena/objectives/dense_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "trajectory/curve_kernel.hpp"
#include "objectives/arc_certification.hpp"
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
  // The rows four at a time (detail::tabulateRows), then the field at each; arrays padded to whole blocks.
  const std::size_t padded = static_cast<std::size_t>(rows) + BasisTable::kBlockRows;
  std::vector<double> acc2(padded), sigma2(padded), g(padded), second2(padded), curve_rows(4 * padded);
  const detail::TabulatedRows tabulated{acc2.data(), sigma2.data(), g.data(), second2.data(),
                                        {&curve_rows[0], &curve_rows[padded], &curve_rows[2 * padded],
                                         &curve_rows[3 * padded]}};
  detail::tabulateRows(table, H.data(), limits.min_speed, std::numeric_limits<double>::infinity(), tabulated);
  const double* const* axes = tabulated.curve;  // x, y, z, then v
  std::vector<Vec3> pos(rows);
  std::vector<double> speed(rows), trilinear(rows), margin(rows);
  std::vector<unsigned char> quiet(rows);
  TrajectoryMetrics m;
  m.within_bounds = true;
  for (int j = 0; j < rows; ++j) {
    pos[j] = Vec3(axes[0][j], axes[1][j], axes[2][j]);
    speed[j] = axes[3][j];
    m.max_speed_mps = std::max(m.max_speed_mps, speed[j]);
    m.within_bounds = m.within_bounds && env.bounds().contains(pos[j]);
  }
  field.distances(axes[0], axes[1], axes[2], rows, trilinear.data());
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
  // Margins for the certification: the field's lower bound of each row's clearance minus r, exact where it is
  // negative.
  for (int j = 0; j < samples; ++j) margin[j] = detail::clearanceMargin(env, pos[j], 0.0);

  // Exact minimum clearance, up to the field's reach (max_distance - the trilinear error, beyond which the
  // field cannot tell the rows apart: the value reported for a trajectory that never comes closer). A row's
  // exact clearance lies within err of its trilinear value and above its margin + r (a lower bound), so the
  // smallest trilinear value + err bounds the minimum from above, and rows are queried from the smallest lower
  // bound up, each capped by the best so far, until no remaining row can beat it. A query capped at c returns
  // c when the clearance is at least c, so the minimum is exact (the row that set the first cap returns it).
  const double reach = std::max(field.maxDistance() - err, r);
  m.min_clearance_m = std::min(reach, min_trilinear + err);
  std::vector<int> candidates;
  for (int j = 0; j < samples; ++j)
    if (margin[j] + r < m.min_clearance_m) candidates.push_back(j);
  std::sort(candidates.begin(), candidates.end(), [&](int a, int b) { return margin[a] < margin[b]; });
  for (int j : candidates) {
    if (margin[j] + r >= m.min_clearance_m) break;
    m.min_clearance_m = std::min(m.min_clearance_m, env.exactClearance(pos[j], m.min_clearance_m));
  }

  bool free = true;
  for (int j = 0; j < samples && free; ++j) free = margin[j] >= 0.0;
  // With the deviation bound: the dense check is the planner's proof of the front (arc_certification.hpp).
  // Blocks of kBlock rows whose end balls cover the whole block's arc are certified at once; the arcs of the
  // other blocks one by one, between consecutive rows.
  constexpr int kBlock = 8;
  const detail::CurveArcs</*Bounded=*/true> arcs(env, curve);
  const auto margin_at = [&](const Vec3& x, double need) { return detail::clearanceMargin(env, x, need); };
  const auto certified = [&](int a, int b) {
    return detail::certifyArc(arcs, margin_at, table.parameter(a), pos[a], margin[a], table.parameter(b), pos[b],
                              margin[b]) == 0.0;
  };
  for (int j = 0; j + 1 < samples && free; j += kBlock) {
    const int end = std::min(j + kBlock, samples - 1);
    const double chord = (pos[end] - pos[j]).norm();
    const auto deviation = [&] {
      return arcs.ballDeviation(table.parameter(j), pos[j], table.parameter(end), pos[end], chord);
    };
    if (end - j > 1 && margin[j] + margin[end] >= chord + 2.0 * deviation()) continue;
    for (int k = j; k < end && free; ++k) free = certified(k, k + 1);
  }
  m.collision_free = free;
  return m;
}

bool meetsLimits(const TrajectoryMetrics& m, const VehicleLimits& limits) {
  return m.collision_free && m.within_bounds && m.max_speed_mps <= limits.max_speed * (1 + kLimitRounding) &&
         m.max_accel_mps2 <= limits.max_acceleration;
}

}  // namespace arena
