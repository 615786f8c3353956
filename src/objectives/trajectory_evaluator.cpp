#include "arena/objectives/trajectory_evaluator.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "objectives/arc_certification.hpp"
#include "objectives/segment_costs.hpp"
#include "trajectory/curve_kernel.hpp"
#include "arena/core/error.hpp"
#include "arena/trajectory/basis.hpp"
#include "arena/trajectory/time_parametrisation.hpp"
#include "core/target_clones.hpp"

namespace arena {
namespace {


// Scratch on the stack, so that evaluate() neither allocates nor touches thread-local storage. The
// constructor checks the problem fits.
constexpr int kMaxControlPoints = TrajectoryEvaluator::kMaxControlPoints;
constexpr int kMaxSamples = 512;
constexpr int kMaxRows = 2 * kMaxSamples + 2 * kMaxControlPoints;
// Zone culling by chunks of samples (zoneCosts).
constexpr int kZoneChunk = 8;
constexpr std::size_t kChunkCulledZones = 64;  // the bits of a mask
struct Scratch {
  double homogeneous[5 * kMaxControlPoints];  // w x, w y, w z, w v, w per control point
  Vec3 positions[kMaxSamples];
  double speeds[kMaxSamples];
  double margins[kMaxSamples];
  double durations[kMaxSamples], energies[kMaxSamples];  // per segment (quadricSegmentCosts)
  // Per tabulated parameter (rounded up to whole blocks of rows): |a|² and what the peak search needs, and the
  // curve (x, y, z, v).
  static constexpr int kPaddedRows = kMaxRows + BasisTable::kBlockRows;
  double acceleration2[kPaddedRows];
  double sigma2[kPaddedRows], g[kPaddedRows], second2[kPaddedRows];  // the row quantities (AccelerationRows)
  double curve[4][kPaddedRows];
  unsigned char quiet[kMaxRows];
  // The samples' coordinates, one array per axis, padded to whole chunks of zones (zoneCosts), and each
  // sample's zone term.
  double sample_axes[3][kMaxSamples + kZoneChunk];
  double zone_terms[kMaxSamples];
  int arcs[kMaxSamples];  // arcsNotCoveredByBalls
  double span_coefficients[6 * 5 * kMaxControlPoints];  // SpanPolynomials, degree <= 5
  unsigned char span_ready[kMaxControlPoints];
};

// The samples' rows of the tabulation: positions, one array per axis (padded to whole chunks of zones) and
// speeds.
ARENA_TARGET_CLONES
void gatherSamples(const BasisTable& table, int N, Scratch& s) {
  for (int i = 0; i < N; ++i) {
    const int r = table.sampleRow(i);
    s.positions[i] = Vec3(s.curve[0][r], s.curve[1][r], s.curve[2][r]);
    s.speeds[i] = s.curve[3][r];
    for (int a = 0; a < 3; ++a) s.sample_axes[a][i] = s.curve[a][r];
  }
  for (int i = N; i % kZoneChunk != 0; ++i)
    for (int a = 0; a < 3; ++a) s.sample_axes[a][i] = s.sample_axes[a][N - 1];
}

// A zone's frame as TrajectoryEvaluator keeps it (zone_frames_), kZoneFrameSize doubles per zone: the centre,
// then axis a = column a of the rotation for a = 0, 1, 2 (so that the local coordinate a is axis a · (x - centre)),
// then the half extents.
constexpr std::size_t kZoneFrameSize = 15, kFrameAxes = 3, kFrameHalfExtents = 12;

// The zones' term of eq. convex_hull_cost at each sample (Σ over the zones of zoneCost, or zoneCost of the
// nearest with ZoneAggregation::nearest), from the samples' coordinates per axis (`axes`, padded to whole
// chunks). Zones whose reach does not hold a sample are farther than zone_radius from it: cost 0, distance not
// needed (and the nearest zone only matters when it is within zone_radius). The reach is tested in two stages:
// each chunk of kZoneChunk consecutive samples keeps only the zones whose reach meets its bounding box (a
// trajectory passes near few of the zones; zones past the 64th are not culled by chunk), then each sample
// takes the cost of those whose reach holds it (and 0 from the others, so that the sum is that over every
// zone bit for bit). The samples of a chunk are computed four at a time, one per vector lane. The lanes here, in
// sampleSums and in arcsNotCoveredByBalls stay because the plan is slower by more than 2 % with plain loops in
// their place (bench/bench_plan under taskset -c 1, the two builds in turn);
// Evaluator.ZoneCostMatchesEveryZoneAtEverySample holds the zone terms to zoneCost.
ARENA_TARGET_CLONES
void zoneCosts(const double* frames, const Box3* reach, std::size_t zone_count,
               const double* const* axes, int N, double zone_radius, bool nearest_only, double* terms) {
  typedef double v4 __attribute__((vector_size(32)));
  constexpr int kGroups = kZoneChunk / 4;
  const v4 zero = {0.0, 0.0, 0.0, 0.0}, one = zero + 1.0, radius = zero + zone_radius;
  const v4 infinity = zero + std::numeric_limits<double>::infinity();
  const std::size_t culled = std::min(zone_count, kChunkCulledZones);
  for (int first = 0; first < N; first += kZoneChunk) {
    v4 x[3][kGroups];
    for (int a = 0; a < 3; ++a)
      for (int g = 0; g < kGroups; ++g) std::memcpy(&x[a][g], axes[a] + first + 4 * g, sizeof(v4));
    // The chunk's bounding box; a NaN coordinate meets every reach.
    Box3 chunk;
    bool finite = true;
    for (int a = 0; a < 3; ++a) {
      v4 lo = x[a][0], hi = x[a][0];
      for (int g = 1; g < kGroups; ++g) {
        lo = x[a][g] < lo ? x[a][g] : lo;
        hi = x[a][g] > hi ? x[a][g] : hi;
      }
      chunk.min[a] = std::min(std::min(lo[0], lo[1]), std::min(lo[2], lo[3]));
      chunk.max[a] = std::max(std::max(hi[0], hi[1]), std::max(hi[2], hi[3]));
      for (int g = 0; g < kGroups; ++g) {
        const auto nan = x[a][g] != x[a][g];
        finite &= (nan[0] | nan[1] | nan[2] | nan[3]) == 0;
      }
    }
    std::uint64_t mask = culled == 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << culled) - 1;
    if (finite) {
      mask = 0;
      for (std::size_t z = 0; z < culled; ++z) mask |= static_cast<std::uint64_t>(chunk.intersects(reach[z])) << z;
    }
    v4 term[kGroups], nearest[kGroups];
    for (int g = 0; g < kGroups; ++g) term[g] = zero, nearest[g] = infinity;
    const auto consider = [&](std::size_t z) {
      const double* center = frames + kZoneFrameSize * z;
      const double* axis = center + kFrameAxes;  // axis[3 a + b]
      const double* half_extents = center + kFrameHalfExtents;
      const Box3& box = reach[z];
      for (int g = 0; g < kGroups; ++g) {
        // OrientedBox::signedDistance in lanes: q = |R^T (x - c)| - e; outside |max(q, 0)|, inside min(max q, 0).
        const v4 dx = x[0][g] - center[0], dy = x[1][g] - center[1], dz = x[2][g] - center[2];
        v4 q[3];
        for (int a = 0; a < 3; ++a) {
          const v4 local = axis[3 * a] * dx + axis[3 * a + 1] * dy + axis[3 * a + 2] * dz;
          q[a] = (local < zero ? -local : local) - half_extents[a];
        }
        v4 outside2 = zero, largest = q[0];
        for (int a = 0; a < 3; ++a) {
          const v4 beyond = q[a] > zero ? q[a] : zero;
          outside2 += beyond * beyond;
          if (a > 0) largest = q[a] > largest ? q[a] : largest;
        }
        const v4 outside = {std::sqrt(outside2[0]), std::sqrt(outside2[1]), std::sqrt(outside2[2]),
                            std::sqrt(outside2[3])};
        const v4 distance = outside + (largest < zero ? largest : zero);
        const auto held = (x[0][g] >= box.min[0]) & (x[0][g] <= box.max[0]) & (x[1][g] >= box.min[1]) &
                          (x[1][g] <= box.max[1]) & (x[2][g] >= box.min[2]) & (x[2][g] <= box.max[2]);
        if (nearest_only) {
          const v4 candidate = held ? distance : infinity;
          nearest[g] = candidate < nearest[g] ? candidate : nearest[g];
        } else {
          // zoneCost: 1 inside, 1 - d / r_ch between, 0 beyond r_ch; 0 outside the reach.
          const v4 cost = distance <= zero ? one : (distance >= radius ? zero : one - distance / radius);
          term[g] += held ? cost : zero;
        }
      }
    };
    for (std::uint64_t m = mask; m != 0; m &= m - 1) consider(static_cast<std::size_t>(__builtin_ctzll(m)));
    for (std::size_t z = kChunkCulledZones; z < zone_count; ++z) consider(z);
    for (int g = 0; g < kGroups; ++g)
      for (int lane = 0; lane < 4 && first + 4 * g + lane < N; ++lane)
        terms[first + 4 * g + lane] = nearest_only ? zoneCost(nearest[g][lane], zone_radius) : term[g][lane];
  }
}

// The field's part of eq. safety_cost over the samples (Σ and max of sdfCost), the zones' (Σ and max of their
// terms; `zone_terms` may be null), and the shallow collision measure Σ max(0, r - d), four samples at a time.
struct SampleSums {
  double sdf_sum = 0.0, sdf_max = 0.0, zone_sum = 0.0, zone_max = 0.0, shallow = 0.0;
};
ARENA_TARGET_CLONES
SampleSums sampleSums(const double* field_values, const double* zone_terms, int N, double r_min, double r_max,
                      double r) {
  typedef double v4 __attribute__((vector_size(32)));
  const v4 zero = {0.0, 0.0, 0.0, 0.0}, one = zero + 1.0, lo = zero + r_min, hi = zero + r_max, radius = zero + r;
  const double scale = r_min / (r_max - r_min);  // sdfCost's
  v4 sdf_sum = zero, sdf_max = zero, zone_sum = zero, zone_max = zero, shallow = zero;
  int j = 0;
  for (; j + 4 <= N; j += 4) {
    v4 d;
    std::memcpy(&d, field_values + j, sizeof d);
    const v4 f = d <= lo ? one : (d >= hi ? zero : scale * (r_max / d - 1.0));  // sdfCost
    sdf_sum += f;
    sdf_max = sdf_max < f ? f : sdf_max;
    const v4 gap = radius - d;
    shallow += zero < gap ? gap : zero;
    if (zone_terms != nullptr) {
      v4 z;
      std::memcpy(&z, zone_terms + j, sizeof z);
      zone_sum += z;
      zone_max = zone_max < z ? z : zone_max;
    }
  }
  SampleSums sums;
  for (int lane = 0; lane < 4; ++lane) {
    sums.sdf_sum += sdf_sum[lane];
    sums.sdf_max = std::max(sums.sdf_max, sdf_max[lane]);
    sums.zone_sum += zone_sum[lane];
    sums.zone_max = std::max(sums.zone_max, zone_max[lane]);
    sums.shallow += shallow[lane];
  }
  for (; j < N; ++j) {
    const double f = sdfCost(field_values[j], r_min, r_max);
    sums.sdf_sum += f;
    sums.sdf_max = std::max(sums.sdf_max, f);
    sums.shallow += std::max(0.0, r - field_values[j]);
    if (zone_terms != nullptr) {
      sums.zone_sum += zone_terms[j];
      sums.zone_max = std::max(sums.zone_max, zone_terms[j]);
    }
  }
  return sums;
}

// The arcs between consecutive samples that the clearance balls alone do not cover, with certifyArc's first
// test (estimated deviation, CurveArcs<false>): c_i + c_{i+1} >= L + (kArcToChord - 1) L for the chord of
// length L. Writes their indices i into `arcs` and returns their count; four arcs at a time.
ARENA_TARGET_CLONES
int arcsNotCoveredByBalls(const double* const* axes, const double* margins, int N, int* arcs) {
  typedef double v4 __attribute__((vector_size(32)));
  int count = 0, i = 0;
  for (; i + 5 <= N; i += 4) {  // arcs i .. i + 3 need samples up to i + 4
    v4 chord2 = {0.0, 0.0, 0.0, 0.0};
    for (int a = 0; a < 3; ++a) {
      v4 p0, p1;
      std::memcpy(&p0, axes[a] + i, sizeof p0);
      std::memcpy(&p1, axes[a] + i + 1, sizeof p1);
      const v4 d = p1 - p0;
      chord2 += d * d;
    }
    const v4 chord = {std::sqrt(chord2[0]), std::sqrt(chord2[1]), std::sqrt(chord2[2]), std::sqrt(chord2[3])};
    v4 c0, c1;
    std::memcpy(&c0, margins + i, sizeof c0);
    std::memcpy(&c1, margins + i + 1, sizeof c1);
    const auto covered = c0 + c1 >= chord + 2.0 * (0.5 * (detail::kArcToChord - 1.0) * chord);
    for (int lane = 0; lane < 4; ++lane)
      if (!covered[lane]) arcs[count++] = i + lane;
  }
  for (; i + 1 < N; ++i) arcs[count++] = i;  // the last few: certifyArc tests them itself
  return count;
}

// The acceleration search (detail::refineAccelerationMaximum), cloned per instruction set like the tabulation.
ARENA_TARGET_CLONES
double searchAcceleration(detail::SpanPolynomials& curve, const detail::AccelerationRows& rows, double a_max,
                          detail::AccelerationPurpose purpose) {
  return detail::refineAccelerationMaximum(curve, rows, a_max, purpose);
}

/// The maximum acceleration |a| = sqrt(acc2) and its violation max(0, |a| - a_max) / a_max.
inline __attribute__((always_inline)) void setAcceleration(TrajectoryEvaluation& out, double acc2, double a_max) {
  out.max_acceleration = std::sqrt(acc2);
  out.acceleration_violation = std::max(0.0, out.max_acceleration - a_max) / a_max;
}

/// EvaluationDepth::until_infeasible's result at an acceleration violation (|a|² = acc2 > a_max²). Out of line, so
/// that the evaluation's hot path keeps the arc certification inlined.
__attribute__((cold, noinline)) TrajectoryEvaluation stoppedAtAcceleration(double acc2, double a_max) {
  TrajectoryEvaluation out;
  setAcceleration(out, acc2, a_max);
  out.time = out.safety = out.energy = std::numeric_limits<double>::infinity();
  out.complete = false;
  return out;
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
  require(def_.samples >= 2 && def_.samples <= kMaxSamples, "samples", def_.samples,
          "must be between 2 and " + std::to_string(kMaxSamples));
  require(def_.interior_points + 2 <= kMaxControlPoints, "interior_points", def_.interior_points,
          "at most " + std::to_string(kMaxControlPoints - 2) + " (raise node_spacing)");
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
  for (const auto& zone : def_.environment->zones()) {
    zone_reach_.push_back(zone.bounds().expanded(O.zone_radius));
    double frame[kZoneFrameSize];
    for (int a = 0; a < 3; ++a) {
      frame[a] = zone.center[a];
      frame[kFrameHalfExtents + a] = zone.half_extents[a];
      for (int b = 0; b < 3; ++b) frame[kFrameAxes + 3 * a + b] = zone.rotation(b, a);
    }
    zone_frames_.insert(zone_frames_.end(), frame, frame + kZoneFrameSize);
  }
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

TrajectoryEvaluation TrajectoryEvaluator::evaluate(const double* z, EvaluationDepth depth) const {
  const int n = layout_.controlPointCount();
  const int N = def_.samples;
  const int M = table_->size();  // samples and interior knots, sorted
  Scratch s;
  double* H = s.homogeneous;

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
  const double a_max = def_.limits.max_acceleration;
  // With until_infeasible the tabulation stops at the first row above a_max: the violation is then certain
  // (the margin of 1e-9 keeps sqrt(acc2) above a_max after rounding), and its value a lower bound.
  const double stop_above2 = depth == EvaluationDepth::until_infeasible ? a_max * a_max * (1.0 + 1e-9)
                                                                        : std::numeric_limits<double>::infinity();
  const detail::TabulatedRows tabulated{s.acceleration2, s.sigma2, s.g, s.second2,
                                        {s.curve[0], s.curve[1], s.curve[2], s.curve[3]}};
  double max_acc2 = detail::tabulateRows(*table_, H, def_.limits.min_speed, stop_above2, tabulated);
  if (__builtin_expect(max_acc2 > stop_above2, 0)) return stoppedAtAcceleration(max_acc2, a_max);
  gatherSamples(*table_, N, s);

  // Where the rows can miss the maximum (peaks between rows, near-cusps): see refineAccelerationMaximum.
  detail::AccelerationRows rows;
  rows.count = M;
  rows.u = table_->parameters().data();
  rows.acc2 = s.acceleration2;
  rows.sigma2 = s.sigma2;
  rows.g = s.g;
  rows.second2 = s.second2;
  rows.quiet = s.quiet;
  rows.table = table_.get();
  rows.speed_floor = def_.limits.min_speed;
  detail::SpanPolynomials curve(*table_, H, s.span_coefficients, s.span_ready);
  const auto purpose = depth == EvaluationDepth::until_infeasible ? detail::AccelerationPurpose::feasibility
                                                                  : detail::AccelerationPurpose::maximum;
  max_acc2 = std::max(max_acc2, searchAcceleration(curve, rows, a_max, purpose));
  setAcceleration(out, max_acc2, a_max);
  if (depth == EvaluationDepth::until_infeasible && out.acceleration_violation > 0.0)
    return stoppedAtAcceleration(max_acc2, a_max);

  // Time (eq. time_cost) and energy (eq. energy_cost) over the N - 1 segments, with the one time rule.
  const double floor_speed = def_.limits.min_speed;
  if (!def_.energy.speed_dependent) {
    detail::quadricSegmentCosts(s.positions, s.speeds, N, floor_speed, def_.energy.quadric, s.durations, s.energies);
    for (int i = 0; i + 1 < N; ++i) {
      out.time += s.durations[i];
      out.energy += s.energies[i];
    }
  } else {
    for (int i = 0; i + 1 < N; ++i) {
      const Vec3 chord = s.positions[i + 1] - s.positions[i];
      const double length = chord.norm();
      const double dt = segmentDuration(length, s.speeds[i], s.speeds[i + 1], floor_speed);
      out.time += dt;
      out.energy += def_.energy.power(chord, length, 0.5 * (s.speeds[i] + s.speeds[i + 1])) * dt;
    }
  }

  // Safety (eq. safety_cost) and the collision constraint, from the distance field at the samples.
  const Environment& env = *def_.environment;
  const DistanceField& field = env.field();
  const double r = env.robotRadius();
  const double trilinear_error = field.resolution() * (std::sqrt(3.0) / 2.0);
  const auto& zones = env.zones();
  const auto& O = def_.objectives;
  field.distances(s.sample_axes[0], s.sample_axes[1], s.sample_axes[2], N, s.margins);  // the margins below
  const std::size_t zone_count = zones.size();
  const double* axes[3] = {s.sample_axes[0], s.sample_axes[1], s.sample_axes[2]};
  if (zone_count > 0) {
    zoneCosts(zone_frames_.data(), zone_reach_.data(), zone_count, axes, N, O.zone_radius,
              O.zone_aggregation == ZoneAggregation::nearest, s.zone_terms);
  }
  const SampleSums sums = sampleSums(s.margins, zone_count > 0 ? s.zone_terms : nullptr, N, O.sdf_radius_min,
                                     O.sdf_radius_max, r);
  const double shallow = sums.shallow;
  double deep = 0.0;
  // A sample whose field value is below the radius already makes the trajectory infeasible, and the
  // shallow sum measures it: the exact checks are needed only when every sample looks free.
  if (shallow == 0.0) {
    for (int j = 0; j < N; ++j) {
      // Clearance margin c = (lower bound of the exact clearance) - r; exact when the cheap bounds fail.
      const Vec3& x = s.positions[j];
      double c = s.margins[j] - trilinear_error - r;
      if (c < 0.0) {
        c = field.lowerBound(x) - r;
        if (c < 0.0) {
          c = env.exactClearance(x, r + field.resolution()) - r;
          if (c < 0.0) deep += -c;
        }
      }
      s.margins[j] = c;
    }
  }
  out.safety = sdf_weight_ * (sums.sdf_sum / N + sums.sdf_max) + zone_weight_ * (sums.zone_sum / N + sums.zone_max);

  // Arcs between samples: certified by the clearance balls (or, where they graze a voxel, by the capsule
  // around their chord), bisected with exact checks where needed.
  if (deep == 0.0 && shallow == 0.0) {
    const detail::CurveArcs</*Bounded=*/false> arcs(env, curve);
    const auto margin = [&](const Vec3& x, double need) { return detail::clearanceMargin(env, x, need); };
    const int count = arcsNotCoveredByBalls(axes, s.margins, N, s.arcs);
    for (int k = 0; k < count; ++k) {
      const int i = s.arcs[k];
      deep += detail::certifyArc(arcs, margin, table_->parameter(table_->sampleRow(i)), s.positions[i],
                                 s.margins[i], table_->parameter(table_->sampleRow(i + 1)), s.positions[i + 1],
                                 s.margins[i + 1]);
    }
  }
  out.collision_violation = shallow + deep;
  return out;
}

}  // namespace arena
