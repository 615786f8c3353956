#include "arena/objectives/trajectory_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "arc_certification.hpp"
#include "../trajectory/curve_kernel.hpp"
#include "arena/core/error.hpp"
#include "arena/trajectory/basis.hpp"
#include "arena/trajectory/time_parametrisation.hpp"

namespace arena {
namespace {

// A local maximum of |a| above this fraction of a_max is refined between its neighbours.
constexpr double kRefineFraction = 0.7;
// Peaks whose estimate is within this fraction of the largest are refined too (they may hold the maximum).
constexpr double kTopPeakFraction = 0.85;
constexpr int kGoldenSteps = 8;

// Per-thread scratch, grown on first use and reused: evaluate() allocates nothing afterwards.
struct Scratch {
  std::vector<double> homogeneous;  // 5 per control point: w x, w y, w z, w v, w
  std::vector<Vec3> positions;
  std::vector<double> speeds;
  std::vector<double> margins;
  std::vector<double> acceleration2;  // |a|² per tabulated parameter
  std::vector<int> peak_rows;         // local maxima of |a| among the tabulated parameters
  std::vector<double> peak_estimates;
  void reserve(std::size_t control_points, std::size_t samples, std::size_t rows) {
    if (homogeneous.size() < 5 * control_points) homogeneous.resize(5 * control_points);
    if (acceleration2.size() < rows) {
      acceleration2.resize(rows);
      peak_rows.resize(rows);
      peak_estimates.resize(rows);
    }
    if (positions.size() < samples) {
      positions.resize(samples);
      speeds.resize(samples);
      margins.resize(samples);
    }
  }
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

void validatePoint(const Waypoint& w, const char* name, const Environment& env, const VehicleLimits& limits) {
  for (int a = 0; a < 3; ++a) requireFinite(w.position[a], std::string(name) + ".position");
  require(env.bounds().contains(w.position), std::string(name) + ".position", w.position.transpose(),
          "outside the planning bounds");
  require(std::isfinite(w.speed) && w.speed >= 0.0 && w.speed <= limits.max_speed, std::string(name) + ".speed",
          w.speed, "must be in [0, max_speed]");
  require(env.pointFree(w.position), std::string(name) + ".position", w.position.transpose(),
          "in collision: an obstacle is closer than the robot radius " + describe(env.robotRadius()) + " m");
}

}  // namespace

TrajectoryEvaluator::TrajectoryEvaluator(TrajectoryProblemDefinition definition)
    : def_(std::move(definition)), layout_(std::max(def_.interior_points, 1)) {
  require(def_.environment != nullptr, "environment", "null", "a problem needs an environment");
  require(def_.degree >= 2 && def_.degree <= 5, "degree", def_.degree, "the paper allows degrees 2 to 5");
  require(def_.interior_points >= 1, "interior_points", def_.interior_points, "need at least one");
  require(def_.degree < def_.interior_points + 2, "degree", def_.degree,
          "must be below the number of control points (" + std::to_string(def_.interior_points + 2) + ")");
  require(def_.samples >= 2, "samples", def_.samples, "need at least 2 samples");
  const auto& L = def_.limits;
  require(std::isfinite(L.max_speed) && L.max_speed > 0, "max_speed", L.max_speed, "must be positive");
  require(std::isfinite(L.max_acceleration) && L.max_acceleration > 0, "max_acceleration", L.max_acceleration,
          "must be positive");
  require(std::isfinite(L.min_speed) && L.min_speed > 0 && L.min_speed <= L.max_speed, "min_speed", L.min_speed,
          "must be positive and at most max_speed");
  const auto& O = def_.objectives;
  require(std::isfinite(O.sdf_radius_min) && O.sdf_radius_min > 0, "sdf_radius_min", O.sdf_radius_min, "must be positive");
  require(std::isfinite(O.sdf_radius_max) && O.sdf_radius_max > O.sdf_radius_min, "sdf_radius_max", O.sdf_radius_max,
          "must exceed sdf_radius_min");
  require(std::isfinite(O.zone_radius) && O.zone_radius > 0, "zone_radius", O.zone_radius, "must be positive");
  require(std::isfinite(O.sdf_weight) && O.sdf_weight >= 0, "sdf_weight", O.sdf_weight, "must be non-negative");
  require(std::isfinite(O.zone_weight) && O.zone_weight >= 0, "zone_weight", O.zone_weight, "must be non-negative");
  require(O.sdf_weight + O.zone_weight > 0, "sdf_weight + zone_weight", O.sdf_weight + O.zone_weight,
          "must be positive");
  sdf_weight_ = O.sdf_weight / (O.sdf_weight + O.zone_weight);
  zone_weight_ = O.zone_weight / (O.sdf_weight + O.zone_weight);
  validatePoint(def_.start, "start", *def_.environment, L);
  validatePoint(def_.goal, "goal", *def_.environment, L);
  DesignBounds b;
  b.position = def_.environment->bounds();
  b.min_speed = L.min_speed;
  b.max_speed = L.max_speed;
  b.min_weight = def_.min_weight;
  b.max_weight = def_.max_weight;
  layout_.bounds(b, lower_, upper_);
  table_ = BasisTable::uniform(layout_.controlPointCount(), def_.degree, def_.samples, /*with_knots=*/true);
}

std::vector<ControlPoint> TrajectoryEvaluator::controlPoints(const double* z) const {
  return layout_.decode(z, def_.start, def_.goal);
}

Trajectory TrajectoryEvaluator::trajectory(const double* z) const {
  return Trajectory::fromControlPoints(def_.degree, controlPoints(z));
}

TrajectoryEvaluation TrajectoryEvaluator::evaluate(const double* z) const {
  const int p = def_.degree;
  const int n = layout_.controlPointCount();
  const int N = def_.samples;
  const int M = table_->size();  // samples and interior knots, sorted
  Scratch& s = scratch();
  s.reserve(n, N, M);
  double* H = s.homogeneous.data();

  // Decode into homogeneous coordinates (w P, w).
  detail::toHomogeneous({def_.start.position, def_.start.speed, z[layout_.startWeightIndex()]}, H);
  for (int i = 1; i <= layout_.interiorPoints(); ++i) {
    const double* c = z + layout_.interiorIndex(i);
    detail::toHomogeneous({Vec3(c[0], c[1], c[2]), c[3], c[4]}, H + 5 * i);
  }
  detail::toHomogeneous({def_.goal.position, def_.goal.speed, z[layout_.goalWeightIndex()]}, H + 5 * (n - 1));

  // Curve, speed and acceleration at every tabulated parameter: the N samples and the interior knots, in
  // increasing order.
  TrajectoryEvaluation out;
  double max_acc2 = 0.0;
  for (int j = 0, next_sample = 0; j < M; ++j) {
    Vec3 position, acceleration;
    double speed;
    detail::evaluateTabulated(*table_, j, H, position, speed, acceleration);
    const double acc2 = acceleration.squaredNorm();
    s.acceleration2[j] = acc2;
    max_acc2 = std::max(max_acc2, acc2);
    if (next_sample < N && table_->sampleRow(next_sample) == j) {
      s.positions[next_sample] = position;
      s.speeds[next_sample] = speed;
      ++next_sample;
    }
  }
  // Peaks of |a| between the tabulated parameters. Each local maximum is first estimated by the parabola
  // through it and its neighbours; the peaks that can decide the maximum (estimate within kTopPeakFraction of
  // the largest estimate, or near a_max) are then found by a golden-section search between the neighbours,
  // so that the constraint agrees with a dense check.
  const double a_max = def_.limits.max_acceleration;
  double top_estimate = std::sqrt(max_acc2);
  int peaks = 0;
  for (int j = 1; j + 1 < M; ++j) {
    const double a2 = s.acceleration2[j];
    if (s.acceleration2[j - 1] > a2 || s.acceleration2[j + 1] > a2) continue;
    const double u0 = table_->parameter(j - 1), u1 = table_->parameter(j), u2 = table_->parameter(j + 1);
    const double f0 = std::sqrt(s.acceleration2[j - 1]), f1 = std::sqrt(a2), f2 = std::sqrt(s.acceleration2[j + 1]);
    // Vertex of the interpolating parabola (divided differences).
    const double d01 = (f1 - f0) / (u1 - u0), d12 = (f2 - f1) / (u2 - u1), curvature = (d12 - d01) / (u2 - u0);
    double estimate = f1;
    if (curvature < 0.0) {
      const double vertex = 0.5 * (u0 + u1) - d01 / (2.0 * curvature);
      if (vertex > u0 && vertex < u2)
        estimate = std::max(f1, f1 + d01 * (vertex - u1) + curvature * (vertex - u0) * (vertex - u1));
    }
    s.peak_rows[peaks] = j;
    s.peak_estimates[peaks++] = estimate;
    top_estimate = std::max(top_estimate, estimate);
  }
  const double refine_above = std::min(kTopPeakFraction * top_estimate, kRefineFraction * a_max);
  const std::vector<double>& knots = table_->knots();
  const auto acc2_at = [&](double u) { return detail::evaluateAcceleration(knots, n, p, H, u).squaredNorm(); };
  for (int k = 0; k < peaks; ++k) {
    if (s.peak_estimates[k] < refine_above) continue;
    const int j = s.peak_rows[k];
    double lo = table_->parameter(j - 1), hi = table_->parameter(j + 1);
    constexpr double golden = 0.6180339887498949;
    double x1 = hi - golden * (hi - lo), x2 = lo + golden * (hi - lo);
    double g1 = acc2_at(x1), g2 = acc2_at(x2);
    for (int it = 0; it < kGoldenSteps; ++it) {
      if (g1 > g2) {
        hi = x2;
        x2 = x1;
        g2 = g1;
        x1 = hi - golden * (hi - lo);
        g1 = acc2_at(x1);
      } else {
        lo = x1;
        x1 = x2;
        g1 = g2;
        x2 = lo + golden * (hi - lo);
        g2 = acc2_at(x2);
      }
    }
    max_acc2 = std::max(max_acc2, std::max(g1, g2));
  }
  out.max_acceleration = std::sqrt(max_acc2);
  out.acceleration_violation =
      std::max(0.0, out.max_acceleration - def_.limits.max_acceleration) / def_.limits.max_acceleration;

  // Time (eq. time_cost) and energy (eq. energy_cost) over the N - 1 segments, with the one time rule.
  const double floor_speed = def_.limits.min_speed;
  for (int i = 0; i + 1 < N; ++i) {
    const Vec3 chord = s.positions[i + 1] - s.positions[i];
    const double dt = segmentDuration(chord.norm(), s.speeds[i], s.speeds[i + 1], floor_speed);
    out.time += dt;
    out.energy += def_.energy.power(chord, 0.5 * (s.speeds[i] + s.speeds[i + 1])) * dt;
  }

  // Safety (eq. safety_cost) and the collision constraint, from the distance field at the samples.
  const Environment& env = *def_.environment;
  const DistanceField& field = env.field();
  const double r = env.robotRadius();
  const double trilinear_error = field.resolution() * (std::sqrt(3.0) / 2.0);
  const auto& zones = env.zones();
  const auto& O = def_.objectives;
  double sdf_sum = 0, sdf_max = 0, zone_sum = 0, zone_max = 0, shallow = 0, deep = 0;
  for (int j = 0; j < N; ++j) {
    const Vec3& x = s.positions[j];
    const double d = field.distance(x);
    const double f_sdf = sdfCost(d, O.sdf_radius_min, O.sdf_radius_max);
    sdf_sum += f_sdf;
    sdf_max = std::max(sdf_max, f_sdf);
    if (!zones.empty()) {
      double f_ch = 0.0;
      if (O.zone_aggregation == ZoneAggregation::nearest) {
        double nearest = std::numeric_limits<double>::infinity();
        for (const auto& zone : zones) nearest = std::min(nearest, zone.signedDistance(x));
        f_ch = zoneCost(nearest, O.zone_radius);
      } else {
        for (const auto& zone : zones) f_ch += zoneCost(zone.signedDistance(x), O.zone_radius);
      }
      zone_sum += f_ch;
      zone_max = std::max(zone_max, f_ch);
    }
    shallow += std::max(0.0, r - d);
    // Clearance margin c = (lower bound of the exact clearance) - r; exact when the cheap bounds fail.
    double c = d - trilinear_error - r;
    if (c < 0.0) {
      c = field.lowerBound(x) - r;
      if (c < 0.0) {
        c = env.exactClearance(x, r + field.resolution()) - r;
        if (c < 0.0) deep += -c;
      }
    }
    s.margins[j] = c;
  }
  out.safety = sdf_weight_ * (sdf_sum / N + sdf_max) + zone_weight_ * (zone_sum / N + zone_max);

  // Arcs between samples: certified by the clearance balls, bisected with exact checks where needed.
  if (deep == 0.0 && shallow == 0.0) {
    const std::vector<double>& knots = table_->knots();
    const auto point = [&](double u) { return detail::evaluatePosition(knots, n, p, H, u); };
    const auto margin = [&](const Vec3& x) {
      double c = field.lowerBound(x) - r;
      if (c < 0.0) c = env.exactClearance(x, r + field.resolution()) - r;
      return c;
    };
    for (int i = 0; i + 1 < N; ++i) {
      deep += detail::certifyArc(point, margin, table_->parameter(table_->sampleRow(i)), s.positions[i],
                                 s.margins[i], table_->parameter(table_->sampleRow(i + 1)), s.positions[i + 1],
                                 s.margins[i + 1]);
    }
  }
  out.collision_violation = shallow + deep;
  return out;
}

}  // namespace arena
