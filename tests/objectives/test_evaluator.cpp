// The objectives and constraints of one evaluation, against values worked by hand and a dense check.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>
#include <random>
#include <thread>

#include "arena/core/error.hpp"
#include "arena/objectives/dense_check.hpp"
#include "arena/objectives/trajectory_evaluator.hpp"
#include "arena/trajectory/time_parametrisation.hpp"
#include "objectives/segment_costs.hpp"

namespace arena {
namespace {

// A 40 x 20 x 20 m world with a few voxels: a wall patch at x = 20 (y 8..12, z 8..12) and a far voxel.
std::shared_ptr<const Environment> smallWorld(std::vector<OrientedBox> zones = {}, bool wall = true) {
  VoxelMap map;
  map.resolution = 1.0;
  map.occupied.push_back(Index3(39, 19, 0));  // far corner, so that the map is never empty
  if (wall)
    for (int y = 8; y < 12; ++y)
      for (int z = 8; z < 12; ++z) map.occupied.push_back(Index3(20, y, z));
  EnvironmentSettings s;
  s.bounds = {Vec3(0, 0, 0), Vec3(40, 20, 20)};
  s.robot_radius = 0.5;
  s.field_resolution = 0.5;
  s.field_max_distance = 6.0;
  return std::make_shared<const Environment>(map, s, std::move(zones));
}

TrajectoryProblemDefinition straightLine(std::shared_ptr<const Environment> env, double y, double z, int interior) {
  TrajectoryProblemDefinition def;
  def.environment = std::move(env);
  def.start = {Vec3(2, y, z), 2.0};
  def.goal = {Vec3(38, y, z), 2.0};
  def.interior_points = interior;
  def.energy.quadric = QuadricPowerModel::fromAxisPowers({3102, 3000, 3102, 3102, 3475, 3080});
  return def;
}

std::vector<double> collinearDesign(const TrajectoryEvaluator& ev, double speed) {
  const auto& d = ev.definition();
  std::vector<ControlPoint> pts(ev.layout().controlPointCount());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double s = static_cast<double>(i) / (pts.size() - 1);
    pts[i] = {d.start.position + s * (d.goal.position - d.start.position), speed, 1.0};
  }
  return ev.layout().encode(pts);
}

TEST(SdfCost, ContinuousFormAndItsEnds) {
  EXPECT_DOUBLE_EQ(sdfCost(1.0, 1.0, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(sdfCost(5.0, 1.0, 5.0), 0.0);
  EXPECT_NEAR(sdfCost(1.0 + 1e-12, 1.0, 5.0), 1.0, 1e-9);  // continuous at r_min
  EXPECT_NEAR(sdfCost(5.0 - 1e-12, 1.0, 5.0), 0.0, 1e-9);  // continuous at r_max
  EXPECT_DOUBLE_EQ(sdfCost(2.0, 1.0, 5.0), 0.375);          // (1/4)(5/2 - 1)
  EXPECT_DOUBLE_EQ(sdfCost(0.2, 1.0, 5.0), 1.0);
  EXPECT_DOUBLE_EQ(zoneCost(-1.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(zoneCost(0.5, 2.0), 0.75);
  EXPECT_DOUBLE_EQ(zoneCost(2.5, 2.0), 0.0);
}

TEST(Evaluator, StraightLineAtCruiseSpeedByHand) {
  // Along y = 2, z = 16: far from the wall (> 5 m) and the far voxel, so F_sdf = 0 everywhere.
  const TrajectoryEvaluator ev(straightLine(smallWorld({}, true), 2.0, 16.0, 6));
  const auto z = collinearDesign(ev, 2.0);
  const auto e = ev.evaluate(z);
  EXPECT_NEAR(e.time, 36.0 / 2.0, 1e-9);                  // 36 m at 2 m/s
  EXPECT_NEAR(e.energy, 3102.0 * 18.0, 1e-6);             // P(+x) x duration
  EXPECT_NEAR(e.safety, 0.0, 1e-12);
  EXPECT_NEAR(e.max_acceleration, 0.0, 1e-9);
  EXPECT_TRUE(e.feasible());
  EXPECT_EQ(ev.layout().dimension(), 32u);
}

TEST(Evaluator, ZeroEndSpeedsStayFinite) {
  auto def = straightLine(smallWorld(), 2.0, 16.0, 6);
  def.start.speed = 0.0;
  def.goal.speed = 0.0;
  const TrajectoryEvaluator ev(def);
  const auto e = ev.evaluate(collinearDesign(ev, 2.0));
  EXPECT_TRUE(std::isfinite(e.time));
  EXPECT_GT(e.time, 18.0);
  EXPECT_TRUE(std::isfinite(e.energy));
}

TEST(Evaluator, SharpTurnAtAStandingStartIsLimitedAtTheSpeedFloor) {
  // A standing start whose first control point is 5 cm away at a sharp angle to the rest of the path, as an
  // optimiser found on env6: d1 = P1 - P0 = (0.03, 0.04, 0), d2 = P2 - P1 = (4.97, -0.04, 0). With the clamped
  // uniform knots of 8 points (degree 3, interior knots 0.2 apart), P'(0) = 15 d1 and P''(0) = 30 (2.5 d2 - 5 d1),
  // so the curvature at the start is |d1 x d2| / (3 |d1|^3) = 0.2 / 3.75e-4 = 533.3 /m. The curve's own speed
  // reads 0 there (v = 0), but the time rule moves at v_floor = 0.1 m/s: v_floor^2 kappa = 5.33 m/s^2 > a_max.
  auto def = straightLine(smallWorld({}, /*wall=*/false), 10.0, 10.0, 6);
  def.start.speed = 0.0;
  const TrajectoryEvaluator ev(def);
  auto pts = ev.controlPoints(collinearDesign(ev, 1.0).data());
  pts[1].position = pts[0].position + Vec3(0.03, 0.04, 0.0);
  pts[1].speed = 0.1;  // the lower bound of interior speeds
  pts[2].position = pts[0].position + Vec3(5.0, 0.0, 0.0);
  const auto z = ev.layout().encode(pts);
  const double floor = def.limits.min_speed, by_hand = floor * floor * 0.2 / 3.75e-4;
  ASSERT_EQ(floor, 0.1);
  const Trajectory t = ev.trajectory(z.data());
  EXPECT_NEAR(t.state(0.0, floor).acceleration.norm(), by_hand, 1e-9 * by_hand);
  EXPECT_NEAR(t.state(0.0).acceleration.norm(), 0.0, 1e-12);  // the curve's own reading
  const auto e = ev.evaluate(z);
  EXPECT_GE(e.max_acceleration, by_hand * (1 - 1e-9));
  EXPECT_GT(e.acceleration_violation, 0.0);
  const auto dense = denseCheck(t, *def.environment, def.energy, def.limits, 2000);
  EXPECT_GE(dense.max_accel_mps2, by_hand * (1 - 1e-9));
}

TEST(Evaluator, SafetyByHandNearAZone) {
  // One zone: a box around y in [4, 6] along the whole corridor; the line at y = 2, z = 16 passes 1 m from it
  // (F_ch = 1 - 1/2 = 0.5 at every sample), and far from obstacles (F_sdf = 0). k_a = k_b = 0.5:
  // F_safety = 0.5 (0 + 0) + 0.5 (0.5 + 0.5) = 0.5.
  OrientedBox zone;
  zone.center = Vec3(20, 5, 16);
  zone.half_extents = Vec3(30, 2, 2);
  zone.label = "conductor";
  const TrajectoryEvaluator ev(straightLine(smallWorld({zone}), 2.0, 16.0, 6));
  const auto e = ev.evaluate(collinearDesign(ev, 2.0));
  EXPECT_NEAR(e.safety, 0.5 * (0.5 + 0.5), 1e-9);
}

TEST(Evaluator, SafetyByHandNearAnObstacle) {
  // Straight line at y = 10, z = 15.5: the wall's top face is z = 12, so the closest approach is 3.5 m at
  // x in [20, 21], where F_sdf = (1/4)(5/3.5 - 1) = 0.1071. The safety is mean + max of F_sdf of the field at
  // the curve's samples (k_b = 0, so k_a = 1).
  const auto env = smallWorld();
  auto def = straightLine(env, 10.0, 15.5, 6);
  def.objectives.zone_weight = 0.0;
  const TrajectoryEvaluator ev(def);
  const auto z = collinearDesign(ev, 2.0);
  const auto e = ev.evaluate(z);
  const auto samples = ev.trajectory(z.data()).sample(50, def.limits.min_speed);
  double sum = 0, mx = 0;
  for (const auto& x : samples.samples) {
    const double f = sdfCost(env->field().distance(x.position), 1.0, 5.0);
    sum += f;
    mx = std::max(mx, f);
  }
  EXPECT_NEAR(e.safety, sum / 50 + mx, 1e-9);
  EXPECT_GT(mx, 0.09);
  EXPECT_LE(mx, 0.25 * (5.0 / 3.5 - 1.0) + 1e-6);
}

TEST(Evaluator, CollisionThroughTheWall) {
  const TrajectoryEvaluator ev(straightLine(smallWorld(), 10.0, 10.0, 6));
  const auto e = ev.evaluate(collinearDesign(ev, 2.0));
  EXPECT_FALSE(e.feasible());
  EXPECT_GT(e.collision_violation, 0.5);
}

TEST(Evaluator, ThinObstacleBetweenSamplesIsFound) {
  // One voxel [20, 21] x [10, 11] x [10, 11] on a line sampled only 3 times per 36 m: the samples are far
  // from it, so only the certification of the arcs between them can find it.
  VoxelMap map;
  map.occupied = {Index3(20, 10, 10), Index3(39, 19, 0)};
  EnvironmentSettings s;
  s.bounds = {Vec3(0, 0, 0), Vec3(40, 20, 20)};
  s.robot_radius = 0.3;
  s.field_resolution = 1.0;
  auto env = std::make_shared<const Environment>(map, s);
  auto def = straightLine(env, 10.5, 10.5, 3);
  def.samples = 4;  // samples at x = 2, 14, 26, 38
  const TrajectoryEvaluator ev(def);
  const auto e = ev.evaluate(collinearDesign(ev, 2.0));
  EXPECT_FALSE(e.feasible());
  EXPECT_GT(e.collision_violation, 0.0);
  // Just beside it (1 m of clearance) the same sampling is certified free.
  auto beside = def;
  beside.start.position.y() = beside.goal.position.y() = 12.0;
  const TrajectoryEvaluator ev2(beside);
  EXPECT_TRUE(ev2.evaluate(collinearDesign(ev2, 2.0)).feasible());
}

std::vector<double> randomDesign(const TrajectoryEvaluator& ev, std::mt19937_64& rng, double sigma = 1.5) {
  const auto& d = ev.definition();
  std::normal_distribution<double> jitter(0.0, sigma);
  std::uniform_real_distribution<double> speed(0.3, 2.0), weight(0.5, 2.0);
  std::vector<ControlPoint> pts(ev.layout().controlPointCount());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const double s = static_cast<double>(i) / (pts.size() - 1);
    pts[i].position = d.start.position + s * (d.goal.position - d.start.position) + Vec3(0, jitter(rng), jitter(rng));
    pts[i].position = pts[i].position.cwiseMax(Vec3(0, 0, 0)).cwiseMin(Vec3(40, 20, 20));
    pts[i].speed = speed(rng);
    pts[i].weight = weight(rng);
  }
  return ev.layout().encode(pts);
}

TEST(Evaluator, SegmentCostsEqualTheScalarFunctionsBitForBit) {
  // quadricSegmentCosts (vectorised where the CPU allows) against segmentDuration and QuadricPowerModel::power
  // called chord by chord: equal to the last bit, including zero-length chords, speeds under the floor and
  // 57 segments (not a multiple of the vector width).
  const QuadricPowerModel model = QuadricPowerModel::fromAxisPowers({3102, 3000, 3150, 3050, 3475, 3080});
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> coordinate(-20.0, 20.0), speed(0.0, 4.0);
  std::vector<Vec3> positions;
  std::vector<double> speeds;
  for (int k = 0; k < 58; ++k) {
    positions.push_back(k % 9 == 4 ? positions.back() : Vec3(coordinate(rng), coordinate(rng), coordinate(rng)));
    speeds.push_back(k % 7 == 3 ? 0.0 : speed(rng));
  }
  const int N = static_cast<int>(positions.size());
  const double floor_speed = 0.3;
  std::vector<double> durations(N, -1.0), energies(N, -1.0);
  detail::quadricSegmentCosts(positions.data(), speeds.data(), N, floor_speed, model, durations.data(), energies.data());
  int zero_length = 0;
  for (int i = 0; i + 1 < N; ++i) {
    const Vec3 chord = positions[i + 1] - positions[i];
    const double length = chord.norm();
    const double dt = segmentDuration(length, speeds[i], speeds[i + 1], floor_speed);
    EXPECT_EQ(durations[i], dt) << "segment " << i;
    EXPECT_EQ(energies[i], model.power(chord, length) * dt) << "segment " << i;
    zero_length += length == 0.0;
  }
  EXPECT_GT(zero_length, 4);
  EXPECT_EQ(durations[N - 1], -1.0);  // N - 1 segments only
}

TEST(Evaluator, ZoneCostMatchesEveryZoneAtEverySample) {
  // The evaluator skips a zone whose reach (bounds + zone_radius) misses a chunk of samples or a sample;
  // the safety must equal eq. safety_cost with every zone's exact distance at every sample, for both
  // aggregations, with 4 zones and with 90 (past the 64 a chunk's mask culls).
  std::vector<OrientedBox> few = {
      OrientedBox::fromYawPitchRoll("a", Vec3(12, 9, 12), Vec3(6, 1, 1), 0.4, 0.2, 0.0),
      OrientedBox::fromYawPitchRoll("b", Vec3(25, 12, 14), Vec3(1, 5, 1), -0.7, 0.0, 0.3),
      OrientedBox::fromYawPitchRoll("c", Vec3(30, 7, 9), Vec3(2, 2, 2), 1.0, 0.5, 0.5),
      OrientedBox::fromYawPitchRoll("far", Vec3(5, 18, 3), Vec3(1, 1, 1), 0.0, 0.0, 0.0)};
  std::vector<OrientedBox> many = few;
  std::mt19937_64 zone_rng(11);
  std::uniform_real_distribution<double> ux(3.0, 37.0), uy(6.0, 14.0), uz(8.0, 16.0), angle(-1.5, 1.5);
  while (many.size() < 90) {
    many.push_back(OrientedBox::fromYawPitchRoll("z" + std::to_string(many.size()), Vec3(ux(zone_rng), uy(zone_rng), uz(zone_rng)),
                                                 Vec3(0.6, 0.3, 0.4), angle(zone_rng), angle(zone_rng), 0.0));
  }
  for (const auto& zones : {few, many})
  for (const auto aggregation : {ZoneAggregation::nearest, ZoneAggregation::sum}) {
    const auto env = smallWorld(zones, /*wall=*/false);
    auto def = straightLine(env, 10.0, 12.0, 8);
    def.objectives.zone_aggregation = aggregation;
    def.objectives.sdf_weight = 0.0;  // F_safety = mean + max of F_ch
    const TrajectoryEvaluator ev(def);
    std::mt19937_64 rng(7);
    int touched = 0;
    for (int trial = 0; trial < 40; ++trial) {
      const auto z = randomDesign(ev, rng, 2.5);
      const auto samples = ev.trajectory(z.data()).sample(def.samples, def.limits.min_speed);
      double sum = 0, mx = 0;
      for (const auto& x : samples.samples) {
        double f = 0.0, nearest = std::numeric_limits<double>::infinity();
        for (const auto& zone : zones) {
          nearest = std::min(nearest, zone.signedDistance(x.position));
          f += zoneCost(zone.signedDistance(x.position), def.objectives.zone_radius);
        }
        if (aggregation == ZoneAggregation::nearest) f = zoneCost(nearest, def.objectives.zone_radius);
        sum += f;
        mx = std::max(mx, f);
      }
      touched += mx > 0.0;
      EXPECT_NEAR(ev.evaluate(z).safety, sum / def.samples + mx, 1e-9) << "trial " << trial;
    }
    EXPECT_GT(touched, 10);  // most trials come within zone_radius of a zone
  }
}

TEST(DenseCheck, MinimumClearanceIsTheExactMinimumOverItsRows) {
  // min_clearance_m: exact (voxel) clearance minimised over the dense rows, capped at the field's reach
  // (max_distance - sqrt3/2 resolution). Brute force: every uniform row exactly, and a 10x finer scan below it.
  const auto env = smallWorld();
  const TrajectoryEvaluator ev(straightLine(env, 10.0, 14.0, 10));
  const double reach = env->field().maxDistance() - env->field().resolution() * std::sqrt(3.0) / 2.0;
  std::mt19937_64 rng(3);
  int near = 0;
  for (int trial = 0; trial < 12; ++trial) {
    const Trajectory t = ev.trajectory(randomDesign(ev, rng, 2.0).data());
    const auto dense = denseCheck(t, *env, ev.definition().energy, ev.definition().limits, 1000);
    double rows = reach, fine = reach;
    for (int k = 0; k <= 9990; ++k) {
      const double c = std::min(reach, env->exactClearance(t.state(k / 9990.0).position, reach));
      fine = std::min(fine, c);
      if (k % 10 == 0) rows = std::min(rows, c);
    }
    EXPECT_LE(dense.min_clearance_m, rows + 1e-9) << "trial " << trial;  // its rows include these
    EXPECT_GE(dense.min_clearance_m, fine - 0.02) << "trial " << trial;  // and a few knots between them
    near += rows < reach - 1.0;
  }
  EXPECT_GT(near, 6);  // most trials pass within the field's reach of the wall
}

TEST(Evaluator, AccelerationAgreesWithADenseCheckWithin5Percent) {
  const auto env = smallWorld();
  const TrajectoryEvaluator ev(straightLine(env, 3.0, 16.0, 12));
  std::mt19937_64 rng(42);
  int within = 0, above = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const auto z = randomDesign(ev, rng);
    const auto e = ev.evaluate(z);
    const auto dense = denseCheck(ev.trajectory(z.data()), *env, ev.definition().energy, ev.definition().limits, 4000);
    // Within the limit the reported maximum is located precisely; above it, the constraint is violated
    // (the rows' maximum, a lower bound, then measures the violation).
    const double a_max = ev.definition().limits.max_acceleration;
    if (dense.max_accel_mps2 <= a_max) {
      EXPECT_NEAR(e.max_acceleration, dense.max_accel_mps2, 0.05 * dense.max_accel_mps2) << "trial " << trial;
      ++within;
    } else {
      EXPECT_GT(e.max_acceleration, a_max * 0.95) << "trial " << trial;
      if (dense.max_accel_mps2 > 1.05 * a_max) {
        EXPECT_GT(e.acceleration_violation, 0.0) << "trial " << trial;
      }
      ++above;
    }
    // The optimiser's time and the dense duration follow the same rule and converge.
    EXPECT_NEAR(e.time, dense.duration_s, 0.05 * dense.duration_s) << "trial " << trial;
    EXPECT_NEAR(e.energy, dense.energy_J, 0.05 * dense.energy_J) << "trial " << trial;
  }
  EXPECT_GT(within, 20);  // both cases are exercised
  EXPECT_GT(above, 20);
}

// The acceleration maximum against a brute-force scan (20 000 parameters, then a fine search around the
// largest), on curves built to hide peaks between the rows: near-cusps, heavy weights, zero end speeds; with
// the time rule's speed floor, as the limit applies.
double bruteForceMaxAcceleration(const Trajectory& t, double speed_floor) {
  constexpr int kScan = 20000;
  double best = 0.0, best_u = 0.0;
  for (int k = 0; k <= kScan; ++k) {
    const double u = static_cast<double>(k) / kScan, a = t.state(u, speed_floor).acceleration.norm();
    if (a > best) {
      best = a;
      best_u = u;
    }
  }
  for (int k = -200; k <= 200; ++k) {
    const double u = std::clamp(best_u + k * (1.0 / (kScan * 100.0)), 0.0, 1.0);
    best = std::max(best, t.state(u, speed_floor).acceleration.norm());
  }
  return best;
}

// Checks the evaluator and the dense check on one curve against the brute force: a curve over a_max by more
// than 1 % is never feasible, and a curve within it has its maximum located to 1 % (from 0.7 a_max up).
void expectAccelerationFound(const TrajectoryEvaluator& ev, const std::vector<double>& z, const Environment& env,
                             const std::string& what, int* within = nullptr) {
  const Trajectory t = ev.trajectory(z.data());
  const double truth = bruteForceMaxAcceleration(t, ev.definition().limits.min_speed);
  const double a_max = ev.definition().limits.max_acceleration;
  const auto e = ev.evaluate(z);
  const auto quick = ev.evaluate(z.data(), EvaluationDepth::until_infeasible);  // the optimiser's search
  const auto dense = denseCheck(t, env, ev.definition().energy, ev.definition().limits, 2000);
  if (truth > 1.01 * a_max) {
    EXPECT_GT(e.acceleration_violation, 0.0) << what << ": true maximum " << truth << ", evaluator " << e.max_acceleration;
    EXPECT_GT(quick.acceleration_violation, 0.0) << what << ": true maximum " << truth;
    EXPECT_GT(dense.max_accel_mps2, a_max) << what << ": true maximum " << truth;
  } else if (truth <= a_max) {
    // The evaluator locates a maximum precisely where it matters, from 0.7 a_max up; below, it is an
    // estimate. The dense check reports it to 1 % everywhere, and from 0.7 a_max up never below the brute
    // force's (whose 20 000 parameters can fall beside a narrow peak, so it is the lower of the two) by more
    // than rounding: that maximum decides whether a trajectory meets a_max (checkDensely).
    if (truth >= 0.7 * a_max) {
      EXPECT_NEAR(e.max_acceleration, truth, 0.01 * truth) << what;
      EXPECT_GE(dense.max_accel_mps2, truth * (1 - 1e-9)) << what;
    } else {
      EXPECT_LT(e.max_acceleration, 0.75 * a_max) << what;
    }
    EXPECT_NEAR(dense.max_accel_mps2, truth, 0.01 * truth) << what;
    if (truth <= 0.99 * a_max) {
      EXPECT_EQ(quick.acceleration_violation, 0.0) << what << ": true maximum " << truth;
    }
    if (within) ++*within;
  }
}

// A longer run for a change to the search (docs/algorithms.md): ARENA_ACCELERATION_TRIALS=1500
// ARENA_ACCELERATION_LIMIT=1.2 (and 2.2, 3.5) build/tests/test_objectives_evaluator --gtest_filter='*BruteForceScan*'.
double fromEnvironment(const char* name, double otherwise) {
  const char* text = std::getenv(name);
  return text ? std::strtod(text, nullptr) : otherwise;
}

TEST(Evaluator, AccelerationMaximumMatchesABruteForceScan) {
  const auto env = smallWorld({}, /*wall=*/false);
  auto def = straightLine(env, 10.0, 10.0, 12);
  def.start.speed = def.goal.speed = 0.0;
  // 2.2 by default, so that about half the random curves are within it.
  def.limits.max_acceleration = fromEnvironment("ARENA_ACCELERATION_LIMIT", 2.2);
  def.degree = static_cast<int>(fromEnvironment("ARENA_ACCELERATION_DEGREE", 3));
  const int trials = static_cast<int>(fromEnvironment("ARENA_ACCELERATION_TRIALS", 200));
  const TrajectoryEvaluator ev(def);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int within = 0;
  for (int trial = 0; trial < trials; ++trial) {
    auto pts = ev.controlPoints(randomDesign(ev, rng, trial % 2 ? 0.5 : 1.5).data());
    // Every third curve doubles back on itself near a random interior point (a near-cusp), with a heavy
    // weight on it: the narrow spikes that rows 0.01 apart straddle.
    if (trial % 3 == 0) {
      const int i = 1 + static_cast<int>(unit(rng) * (pts.size() - 3));
      pts[i + 1].position = pts[i].position - (0.05 + 0.3 * unit(rng)) * (pts[i].position - pts[i - 1].position);
      pts[i].weight = 2.0;
      pts[i + 1].speed = 0.2 + 0.5 * unit(rng);
    }
    expectAccelerationFound(ev, ev.layout().encode(pts), *env, "trial " + std::to_string(trial), &within);
  }
  EXPECT_GT(within, 10);  // the within-limit case is exercised
}

/// The problem of a curve found in a plan, in an empty world of 1 m voxels over `bounds` (one occupied voxel at
/// its lower corner): start, goal and the number of control points from the curve.
TrajectoryProblemDefinition savedCurveProblem(const std::vector<ControlPoint>& pts, const Box3& bounds, int degree = 3) {
  VoxelMap map;
  map.resolution = 1.0;
  map.occupied.push_back(Index3(static_cast<int>(std::floor(bounds.min.x())), static_cast<int>(std::floor(bounds.min.y())),
                                static_cast<int>(std::floor(bounds.min.z()))));
  EnvironmentSettings settings;
  settings.bounds = bounds;
  settings.robot_radius = 0.5;
  settings.field_resolution = 1.0;
  settings.field_max_distance = 3.0;
  TrajectoryProblemDefinition def;
  def.environment = std::make_shared<const Environment>(map, settings);
  def.degree = degree;
  def.start = {pts.front().position, pts.front().speed};
  def.goal = {pts.back().position, pts.back().speed};
  def.interior_points = static_cast<int>(pts.size()) - 2;
  return def;
}

// Curves the optimiser found on examples/env2 and env6 (seeds 1 and 5, paper defaults) whose acceleration
// peaks the rows of an earlier evaluator missed: a near-cusp 1.3 % before the goal (3.74 m/s² between rows
// at 0.98 and 0.99) and a peak followed by a dip within two rows (2.44 m/s² with the rows rising through it).
// Then three from the 1560-plan optimiser comparison (env2 seed 40, env7 seed 22, env6 seed 10 with pagmo's
// nsga2), missed once the midpoint rows were gone: a curvature peak between a row and a dip (2.38 m/s² between
// rows reading 1.31 and 0.88, both slopes positive), the same after a knot (2.45 under 1.99), and a peak
// 0.006 after a standing start (2.51 m/s² between rows reading 0 and 1.17). And two from real-map plans:
// a narrow peak whose cubic prediction was low (2.34 m/s² predicted 1.49), and a peak and a dip before a knot
// with both end slopes positive (2.28 m/s² under a monotone cubic).
TEST(Evaluator, AccelerationPeaksTheOptimiserOnceHidBetweenRows) {
  const std::vector<std::vector<ControlPoint>> curves = {
      {
        {Vec3(36.100000000000001, 18.699999999999999, 18), 0, 1.0917763624006107},
        {Vec3(35.971843596484632, 18.793795737642991, 17.958807915212475), 0.61748963832792114, 1.131710709916214},
        {Vec3(36.880535894710007, 17.74615165245357, 17.333146288853008), 1.0842483562930314, 0.99640199617302661},
        {Vec3(36.162817711513931, 18.23937707589921, 17.56304749961437), 1.9974048294611533, 0.8967986521864949},
        {Vec3(47.544378226337578, 5.5618163284891571, 10.976021685701054), 1.9999546115941376, 1.0044731269098255},
        {Vec3(51.604023275837108, 0.2581475113819941, 12.992911393154301), 1.9963742821578576, 0.66174069853681028},
        {Vec3(57.697733617035198, -7.6103929629449407, 14.848825342506913), 1.9976880306441054, 1.1243215193388096},
        {Vec3(62.250837446200727, -12.785158403152135, 16.903809068742309), 1.9999391261447854, 1.0316264563695645},
        {Vec3(63.051216671976924, -12.132763969817105, 16.50528950244879), 1.5033412041271521, 0.5020892162312659},
        {Vec3(64.367964351647061, -14.267968772333196, 18.033468289988097), 1.9997694093084482, 1.0567743316584264},
        {Vec3(86.603646108467913, -19.459051614915758, 30.70707055249693), 1.996998299513413, 1.1876591949190451},
        {Vec3(83.656886725287691, -18.452877485407072, 29.133122174321258), 1.3781649949605395, 0.59577466793880662},
        {Vec3(90.187324046936581, -20.464685834458578, 32.651216827462889), 1.9271369588438403, 1.0813826616504636},
        {Vec3(90.716370851278754, -18.214786334067622, 32.149745724852792), 0.41111381497165933, 0.76645425973286363},
        {Vec3(90.599999999999994, -18.699999999999999, 32.399999999999999), 0, 0.87765125616936757},
      },
      {
        {Vec3(6.4000000000000004, 33.600000000000001, 3), 0, 0.50001175345676385},
        {Vec3(5.4147685863037989, 34.238065560249019, 3.1452150171381801), 1.999925003411047, 1.5501429190938145},
        {Vec3(19.152388351172398, 27.958540335137126, 20.887837899009337), 1.9999435671314532, 1.2976108379793125},
        {Vec3(19.536993557184257, 28.06636832007791, 21.494590851879835), 1.1801594265291357, 1.0835919603092359},
        {Vec3(19.909852392621712, 27.397525816516747, 22.284411252003721), 0.51529743760316027, 0.82829826022184738},
        {Vec3(19.743032200886489, 28.805643292757043, 22.657743258929695), 1.219427784307261, 0.99867740739109523},
        {Vec3(22.358058208026677, 28.256235745183439, 23.234007984077355), 0.964902987240428, 0.93075871868400961},
        {Vec3(21.370274866403978, 28.635986985481249, 23.255037837462389), 1.957849595096804, 0.91493452001655096},
        {Vec3(35.62886439661203, 27.269281288353636, 25.256975636552021), 1.9999746698402481, 1.1029795590254692},
        {Vec3(64.702975033106014, 30.540919736431867, 20.688011273492215), 1.9998410004583427, 1.6295917665717248},
        {Vec3(65.28297419803728, 30.394456442994901, 20.568027198969453), 1.2919460112951409, 0.50171643935479759},
        {Vec3(65.767484805790346, 30.415158909131634, 20.410422356497701), 0.94983302952249071, 0.93862604732078148},
        {Vec3(66.099563662251541, 30.21803654741834, 20.108091993605147), 1.1069333009405895, 0.66708989700972077},
        {Vec3(66.820278006988246, 30.870572699603638, 19.961286577121246), 1.7329908124716851, 0.94117892664902125},
        {Vec3(73.924004552318365, 31.760222205378891, 10.675760929022299), 1.8295680998090647, 1.0509164746314772},
        {Vec3(73.599999999999994, 32.200000000000003, 11.1), 0, 0.93501201735148609},
      },
      {
        {Vec3(36.100000000000001, 18.699999999999999, 18), 0, 0.91883301078117896},
        {Vec3(35.914621229684421, 18.999198958765501, 17.210367082453253), 1.9996928073309763, 1.1899513632277405},
        {Vec3(48.760631209603176, 18.099362184409067, 25.441996217888946), 1.4452323411600985, 1.0002169906576011},
        {Vec3(45.417803502148303, 17.68844365210483, 23.211686932517143), 1.9997350155745346, 0.7704362383520138},
        {Vec3(53.064226453172928, 16.650104316931529, 28.775275333123695), 1.9997693591643853, 1.1354233871821604},
        {Vec3(62.99973944032515, 11.629215589231237, 36.179690110718184), 1.9995800345621766, 0.95192958248320692},
        {Vec3(60.900497354493197, 12.685538935435284, 34.444030385066739), 1.8856851074532928, 0.50093685741748517},
        {Vec3(64.846021295925922, 10.721244716269943, 37.49321243100735), 1.999998036332703, 1.1503354765584137},
        {Vec3(73.080903841521874, 0.067172799732868813, 37.600855745813206), 1.9999758099430756, 0.65527013849567273},
        {Vec3(76.813272696813783, -4.1440917841137797, 38.114182768963907), 1.9993644847646062, 1.3191595869156023},
        {Vec3(77.365036987705835, -5.0568030561889383, 37.749668091477268), 1.4653090941054336, 0.58904979064922691},
        {Vec3(77.510214472359579, -4.9864524721448609, 37.94890395062), 1.9978547555674044, 0.73128258919824651},
        {Vec3(81.02338726997867, -10.339690668433485, 34.800221654304103), 1.9999456715583528, 1.117622981074353},
        {Vec3(91.686446885040667, -20.205095455077348, 33.208556524298814), 1.704359523321149, 0.9971470808720182},
        {Vec3(90.599999999999994, -18.699999999999999, 32.399999999999999), 0, 0.87370551996929569},
      },
      {
        {Vec3(8, 47.799999999999997, 3), 0, 0.51273499636291298},
        {Vec3(7.4583910944197127, 46.998947275627614, 3.8842766448472448), 1.9996999548302199, 1.2740098837264378},
        {Vec3(21.347832809500762, 56.132307515264159, 13.433123570221705), 1.9996925714755298, 0.63583899798930632},
        {Vec3(23.959608038462498, 58.5450043743759, 15.554853818199993), 1.9963718900139216, 1.2594456329617487},
        {Vec3(25.721844530527367, 58.550239809898642, 16.159549025261036), 0.80121411697651157, 0.51966861907956652},
        {Vec3(24.86115145890712, 58.639162347282834, 15.746374930561085), 1.990864749535882, 1.0455798645483192},
        {Vec3(37.343379059187463, 58.037408481436451, 19.673970269207935), 1.9988139152503794, 1.2069201748435026},
        {Vec3(37.893854739435234, 58.080068968757452, 20.257991282471473), 1.3960971338498021, 0.5095843877460271},
        {Vec3(38.620587726567791, 58.193626340456255, 20.145653401681724), 1.9985769420523367, 1.0959283927889569},
        {Vec3(57.359660338858042, 51.949681049631607, 30.32324373059631), 1.9996714687048571, 1.209096918254956},
        {Vec3(59.453079465262128, 51.042657229342282, 30.03728135494034), 1.3952825012142338, 0.87110038070072626},
        {Vec3(59.267106837423569, 50.582061604511601, 30.492188507442933), 0.46442492704729538, 0.85155384363545328},
        {Vec3(60.176424185233095, 50.472449473466945, 30.604120591776898), 1.2291497659189858, 0.8734040375799661},
        {Vec3(60.354227478961704, 48.846413602383748, 29.923052924723667), 1.9998999208926178, 1.1850866460947804},
        {Vec3(77.041451098616747, 42.233513608281527, 27.683198407895482), 1.9992873443594152, 1.0504760639924084},
        {Vec3(89.901502358569189, 36.705873962610085, 22.229706661299367), 1.9926080204088839, 0.99766741025355909},
        {Vec3(86.902197501322789, 36.998230940882735, 21.446573587788492), 1.5520898009105673, 0.56745361627593449},
        {Vec3(93.419367736508477, 34.691728579706556, 20.148064194948681), 1.9987519140933661, 1.391588309306677},
        {Vec3(90.444680497312319, 29.96027399173521, 11.99243618938284), 1.0193872495164604, 0.81836520616615072},
        {Vec3(92, 31, 14), 0, 1.0293667461365748},
      },
      {
        {Vec3(6.4000000000000004, 33.600000000000001, 3), 0, 0.61804072482666783},
        {Vec3(6.5004030713246603, 33.737132133822186, 3.2651344358929362), 1.9975491042047779, 1.5170001681079135},
        {Vec3(10.129087286737537, 36.239734874025331, 10.713120750085935), 1.6626727538335393, 0.51189847597056659},
        {Vec3(12.734949048861559, 35.772150981595111, 9.1298697004572062), 1.9795474527808814, 1.270912308789901},
        {Vec3(18.182152743537362, 38.93524362676856, 15.531923500419442), 1.999620990569362, 0.67728247711762612},
        {Vec3(27.194721442948563, 43.036323885318239, 20.47171245480439), 1.9995787761343706, 1.0442534125733152},
        {Vec3(30.090986393164464, 43.460333786782563, 22.361063068854548), 1.9782950840507243, 0.91674459456105761},
        {Vec3(36.793429991094449, 42.579819552933195, 21.682618503897881), 1.9986972342282934, 1.4175629850548506},
        {Vec3(40.945240216879711, 42.664256467042101, 24.101326443342501), 1.9845356124028142, 0.50637134108595683},
        {Vec3(53.543733949116465, 37.711959612479014, 22.848141401281083), 1.9993730453408891, 1.4933021359255658},
        {Vec3(64.167223539920855, 32.875877891844425, 18.155930796265544), 1.9258490811188196, 0.64368172422047742},
        {Vec3(62.776445238574851, 34.577878339762158, 18.907537660170629), 1.9948377750457791, 1.0799284150723469},
        {Vec3(72.567550801739259, 31.859596063205842, 11.981938943386252), 1.9916139424659742, 0.8875520319018273},
        {Vec3(72.443921462196045, 32.321582841153926, 12.475523454379411), 1.2798691195170706, 0.91155690094089625},
        {Vec3(73.646868784361146, 32.135616183907423, 11.267749157072727), 1.4435310341610255, 0.98856923337065383},
        {Vec3(73.599999999999994, 32.200000000000003, 11.1), 0, 0.92032818122815474},
      },
      {
        {Vec3(95.367000000000004, 15.637, 6.3760000000000003), 0, 0.9818984519742735},
        {Vec3(95.141119646999684, 14.841852622461857, 6.4966204697836893), 1.9993847375759735, 1.0604574215587579},
        {Vec3(94.856105261529663, 14.772366031847532, 6.7160048982008203), 1.8732635676568186, 0.5641650718142347},
        {Vec3(90.942839327757937, 5.1193592470187337, 12.592697877180825), 1.9994753188968846, 1.0387729310250917},
        {Vec3(84.183777784910575, -9.0890712556131366, 20.525846549102187), 1.9995680912169471, 1.0673944351425633},
        {Vec3(83.686608225023846, -10.755378615863783, 21.209128985007549), 1.4749874703789234, 0.91955670687782742},
        {Vec3(83.62629441153787, -10.831925444866382, 21.095177149693047), 0.95693583807777383, 0.87191087606748729},
        {Vec3(83.454752797616976, -11.717196310433016, 21.517513030479815), 1.9978474181683961, 1.6159951518735904},
        {Vec3(74.050902565676623, -26.465200484914298, 22.422322623635605), 1.9993506357408537, 1.0919076308588875},
        {Vec3(72.219331635936925, -30.767751228010304, 24.577409232457896), 1.9427264374983069, 0.52633620007975701},
        {Vec3(68.253902819876842, -30.698138783774031, 32.440974145039469), 1.9987044963306504, 1.3875540503378103},
        {Vec3(64.729260889919317, -28.78187206205217, 37.273846259732139), 1.873320231266554, 0.5099561737922147},
        {Vec3(67.490371166216676, -30.722011981049182, 33.993049019076146), 1.9940354754793603, 0.54087687036293985},
        {Vec3(59.119261078543474, -26.964919043316424, 45.183200069321281), 1.9999244742335451, 1.1445210015037965},
        {Vec3(59.366999999999997, -26.573, 44.997), 0, 0.91731220631789379},
      },
      {
        {Vec3(95.367000000000004, 15.637, 6.3760000000000003), 0, 0.91979579730480854},
        {Vec3(95.630868874222514, 15.553085449400216, 6.6905015901206912), 1.8638125381967836, 1.4711319684107513},
        {Vec3(92.655543237538524, 11.021360364589858, 12.133793078291662), 1.0406434961184658, 0.53396908861251691},
        {Vec3(93.180554127377277, 11.726022591659548, 10.747084492758491), 1.7745045008433113, 1.1086905322538778},
        {Vec3(91.529211497830048, 9.1253831758850126, 13.046758486761069), 1.9999835589967749, 1.0635404146767971},
        {Vec3(79.947032917552946, -6.2500994430655608, 19.749741979133297), 1.999878758544732, 0.99705881025001886},
        {Vec3(76.505922209232722, -10.513710146084094, 22.669635638492935), 1.9894462457957081, 1.0435792360125267},
        {Vec3(77.235701362282228, -10.27930141026793, 21.704547711800476), 1.321500770609136, 0.58041844911937346},
        {Vec3(75.151349224499413, -12.964281674195156, 24.741445089359505), 1.9970424208988737, 1.4403473230386947},
        {Vec3(70.403520297690932, -17.579227261579835, 32.588949675882034), 1.7739434109878918, 0.98144844851233204},
        {Vec3(69.980106605839993, -18.134162982831725, 33.106738497553536), 1.3020902530702079, 0.98877945525259825},
        {Vec3(69.747836125804994, -18.133786643519841, 33.154079783668109), 1.6085431590171333, 0.50594609382961253},
        {Vec3(68.806898548595171, -19.975996101924995, 34.031792205111842), 1.9994581788388821, 0.90791674277342072},
        {Vec3(58.495589231383853, -27.236708764998951, 44.788029496701512), 1.9998569953513963, 1.2624289815065131},
        {Vec3(59.366999999999997, -26.573, 44.997), 0, 0.86433532593817042},
      },
  };
  for (std::size_t c = 0; c < curves.size(); ++c) {
    const auto& pts = curves[c];
    const TrajectoryProblemDefinition def = savedCurveProblem(pts, {Vec3(0, -40, 0), Vec3(100, 65, 50)});
    const auto& env = def.environment;
    const TrajectoryEvaluator ev(def);
    expectAccelerationFound(ev, ev.layout().encode(pts), *env, "curve " + std::to_string(c));
    EXPECT_FALSE(ev.evaluate(ev.layout().encode(pts)).feasible());
  }
}

// A degree-5 curve the optimiser found on examples/env4 (soak_random_queries --degree 5 --seed 9195, query 0;
// end speeds 0.55 and 0.57 m/s): a peak of 2.85 m/s² at u = 0.0258, between resolved rows reading 1.52 and 0.70
// (a_max 2.2), an overshoot of 1.9 that the feasibility search's slope threshold (0.7 a_max) let through at
// degree 5. The plan's whole front was then rejected by the dense check. From degree 4 on the feasibility search
// computes slopes from 0.5 a_max, as the maximum search does.
TEST(Evaluator, AccelerationPeakTheOptimiserHidAtDegreeFive) {
  const std::vector<ControlPoint> pts = {
      {Vec3(118.24626752473037, 8.3601084722852903, 36.112888903033038), 0.54915204869596745, 1.0013249253502721},
      {Vec3(117.98459669530148, 8.9984736404760159, 35.592047004658419), 1.999999673597775, 0.98843397801807553},
      {Vec3(115.03442780166172, 7.9252949913890101, 35.406578943810359), 1.9999999999791216, 1.0022554091246851},
      {Vec3(119.30241486039975, 10.321832997790665, 35.342190225315157), 1.9999999942364506, 0.964137637212789},
      {Vec3(99.589508312985018, 9.1695406164633955, 34.339660370650193), 2, 0.76908132137029583},
      {Vec3(92.679735898900859, 12.371765108572284, 32.975298180845371), 1.9999996601945058, 1.9044881361565544},
      {Vec3(88.114427029596925, 12.286942422265565, 32.78181007680778), 2, 1.4357541395079192},
      {Vec3(84.030724095662379, 13.330316831359294, 32.139120125036712), 1.9999999992180937, 1.3740105923239461},
      {Vec3(78.822409056115461, 13.733079278098961, 31.793214838101651), 2, 1.167665935455436},
      {Vec3(74.38874653007494, 14.513334883117412, 31.206760012619778), 2, 1.1000801983367772},
      {Vec3(69.190853642293078, 15.127085124528524, 30.776623284432045), 2, 1.1684123682560101},
      {Vec3(64.280362591965172, 15.835264525000728, 30.213617566867509), 1.9999997897181738, 1.1377434002407634},
      {Vec3(59.822081196755342, 16.439833439906334, 29.787671836317799), 2, 1.1336230511902616},
      {Vec3(54.283697317208315, 17.177378054736117, 29.217404471584931), 1.9999999594300095, 0.9271314887759482},
      {Vec3(49.720192386699175, 17.845523158585955, 28.740423675310357), 1.9999999633077612, 1.0207130689216179},
      {Vec3(43.399013578583272, 18.644829731753291, 28.099992355879042), 1.9999998655010134, 0.94320667230597388},
      {Vec3(40.010462823956992, 19.187120675409634, 27.694263168547415), 1.9999987608496204, 0.92395159153280604},
      {Vec3(35.247933048801208, 19.742089961675365, 27.252328017483993), 1.9999996015427344, 0.98779535502730775},
      {Vec3(29.694235439065061, 20.577354706673216, 26.576884620503812), 1.9999999999989266, 1.1749036833580015},
      {Vec3(24.778434871597987, 21.178552890291932, 26.156277466227845), 1.9999999776956137, 0.95658902489432518},
      {Vec3(20.54780392359298, 21.895223304342309, 25.54485996250488), 2, 0.97962842146330231},
      {Vec3(12.685841736835709, 22.745848391808664, 24.838853448153387), 2, 1.1662863901232017},
      {Vec3(10.862599463982253, 23.423342792232528, 24.39189183076537), 2, 1.0527765340609005},
      {Vec3(-14.999999992323879, 26.340325625523722, 21.900847374455441), 2, 1.4646171957527003},
      {Vec3(-8.7114889363707899, 26.316170409813246, 22.17160556497306), 1.9999999997815838, 0.65522010523106411},
      {Vec3(-12.691994955348326, 26.12030904537751, 22.051744709362733), 1.9999991717472039, 1.1597903717502409},
      {Vec3(-13.414912460661654, 26.486208742151252, 21.813530409627059), 1.9999994427810295, 1.0956592566803089},
      {Vec3(-13.934807027748818, 26.661865813507184, 21.870889976803106), 0.56667149454917531, 1.1152293049665079},
  };
  const TrajectoryProblemDefinition def = savedCurveProblem(pts, {Vec3(-20, 0, 0), Vec3(125, 35, 45)}, 5);
  const auto& env = def.environment;
  const TrajectoryEvaluator ev(def);
  const std::vector<double> z = ev.layout().encode(pts);
  const auto quick = ev.evaluate(z.data(), EvaluationDepth::until_infeasible);
  EXPECT_GT(quick.acceleration_violation, 0.25) << "the optimiser's search: max " << quick.max_acceleration;
  EXPECT_NEAR(ev.evaluate(z).max_acceleration, 2.8545, 1e-3);
  expectAccelerationFound(ev, z, *env, "env4 degree 5");
}

TEST(Evaluator, CertifiedFeasibleMeansDenselyCollisionFree) {
  // Random wiggly curves near the wall: whenever the evaluator certifies one, a dense exact check agrees,
  // and whenever the dense check finds a collision the evaluator saw it too.
  const auto env = smallWorld();
  const TrajectoryEvaluator ev(straightLine(env, 10.0, 13.5, 10));
  std::mt19937_64 rng(7);
  int feasible = 0, infeasible = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const auto z = randomDesign(ev, rng);
    const auto e = ev.evaluate(z);
    const auto dense = denseCheck(ev.trajectory(z.data()), *env, ev.definition().energy, ev.definition().limits, 3000);
    if (e.collision_violation == 0.0) {
      ++feasible;
      EXPECT_TRUE(dense.collision_free) << "trial " << trial;
      EXPECT_GE(dense.min_clearance_m, env->robotRadius()) << "trial " << trial;
    } else {
      ++infeasible;
    }
    if (!dense.collision_free && dense.min_clearance_m < env->robotRadius() - 1e-9) {
      EXPECT_GT(e.collision_violation, 0.0) << "trial " << trial;
    }
  }
  EXPECT_GT(feasible, 10);
  EXPECT_GT(infeasible, 10);
}

TEST(DenseCheck, CertifiesOnlyCurvesFreeAtEveryExactPointWhateverItsRowCount) {
  // The dense check certifies blocks of rows at once where their end balls cover the block; with few rows the
  // blocks are long. Against 20 000 exact clearances per curve, at every row count: a curve certified free
  // has none below the radius, and a curve with one is never certified.
  const auto env = smallWorld();
  const TrajectoryEvaluator ev(straightLine(env, 10.0, 13.5, 10));
  const double r = env->robotRadius();
  std::mt19937_64 rng(5);
  int certified = 0, colliding = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const auto z = randomDesign(ev, rng);
    const Trajectory t = ev.trajectory(z.data());
    double exact = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= 20000; ++k)
      exact = std::min(exact, env->exactClearance(t.state(k / 20000.0).position, r + 1.0));
    for (int rows : {12, 40, 400}) {
      const auto dense = denseCheck(t, *env, ev.definition().energy, ev.definition().limits, rows);
      if (dense.collision_free) {
        EXPECT_GE(exact, r) << "trial " << trial << ", " << rows << " rows";
        ++certified;
      }
      if (exact < r - 1e-9) {
        EXPECT_FALSE(dense.collision_free) << "trial " << trial << ", " << rows << " rows";
        ++colliding;
      }
    }
  }
  EXPECT_GT(certified, 30);  // both cases are exercised
  EXPECT_GT(colliding, 30);
}

TEST(Evaluator, UntilInfeasibleStopsOnlyAtAnAccelerationViolation) {
  // Random curves, about half above a_max: a curve within a_max gets the complete evaluation bit for bit
  // (collisions included) but for its maximum acceleration below 0.9 a_max; one above it stops with a positive
  // acceleration violation no larger than the complete one (the first row above a_max, or the search's first
  // point above it) and infinite objectives.
  const auto env = smallWorld();
  auto def = straightLine(env, 10.0, 13.5, 10);
  def.limits.max_acceleration = 1.5;
  const TrajectoryEvaluator ev(def);
  std::mt19937_64 rng(11);
  int stopped = 0, stopped_early = 0, complete = 0, colliding = 0, near_limit = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const auto z = randomDesign(ev, rng, trial % 2 ? 0.7 : 1.5);
    const auto full = ev.evaluate(z.data());
    const auto quick = ev.evaluate(z.data(), EvaluationDepth::until_infeasible);
    EXPECT_TRUE(full.complete);
    if (full.acceleration_violation > 0.0) {
      ++stopped;
      EXPECT_FALSE(quick.complete) << trial;
      EXPECT_GT(quick.acceleration_violation, 0.0) << trial;
      EXPECT_LE(quick.acceleration_violation, full.acceleration_violation) << trial;
      EXPECT_GT(quick.max_acceleration, def.limits.max_acceleration) << trial;
      EXPECT_LE(quick.max_acceleration, full.max_acceleration) << trial;
      EXPECT_EQ(quick.collision_violation, 0.0) << trial;
      stopped_early += quick.max_acceleration < full.max_acceleration;
      EXPECT_EQ(quick.time, std::numeric_limits<double>::infinity()) << trial;
      EXPECT_EQ(quick.safety, std::numeric_limits<double>::infinity()) << trial;
      EXPECT_EQ(quick.energy, std::numeric_limits<double>::infinity()) << trial;
    } else {
      ++complete;
      colliding += full.collision_violation > 0.0;
      EXPECT_TRUE(quick.complete) << trial;
      // The feasibility search locates a peak precisely only from 0.9 a_max up: below, its maximum is an
      // estimate no higher than the complete one.
      EXPECT_LE(quick.max_acceleration, full.max_acceleration * (1 + 1e-12)) << trial;
      if (full.max_acceleration >= 0.9 * def.limits.max_acceleration) {
        EXPECT_NEAR(quick.max_acceleration, full.max_acceleration, 0.01 * full.max_acceleration) << trial;
        ++near_limit;
      }
      EXPECT_EQ(quick.acceleration_violation, 0.0) << trial;
      EXPECT_EQ(quick.time, full.time) << trial;
      EXPECT_EQ(quick.safety, full.safety) << trial;
      EXPECT_EQ(quick.energy, full.energy) << trial;
      EXPECT_EQ(quick.collision_violation, full.collision_violation) << trial;
    }
  }
  EXPECT_GT(stopped, 20);
  EXPECT_GT(stopped_early, 10) << "the tabulation never stopped before the maximum row";
  EXPECT_GT(complete, 20);
  EXPECT_GT(colliding, 2);
  EXPECT_GT(near_limit, 5);
}

TEST(Evaluator, ThreadSafeAndDeterministic) {
  const auto env = smallWorld();
  const TrajectoryEvaluator ev(straightLine(env, 10.0, 13.5, 10));
  std::mt19937_64 rng(3);
  std::vector<std::vector<double>> designs;
  for (int i = 0; i < 64; ++i) designs.push_back(randomDesign(ev, rng));
  std::vector<TrajectoryEvaluation> a(designs.size()), b(designs.size());
  for (std::size_t i = 0; i < designs.size(); ++i) a[i] = ev.evaluate(designs[i]);
  std::thread t1([&] { for (std::size_t i = 0; i < designs.size(); i += 2) b[i] = ev.evaluate(designs[i]); });
  std::thread t2([&] { for (std::size_t i = 1; i < designs.size(); i += 2) b[i] = ev.evaluate(designs[i]); });
  t1.join();
  t2.join();
  for (std::size_t i = 0; i < designs.size(); ++i) {
    EXPECT_EQ(a[i].time, b[i].time);
    EXPECT_EQ(a[i].safety, b[i].safety);
    EXPECT_EQ(a[i].energy, b[i].energy);
    EXPECT_EQ(a[i].collision_violation, b[i].collision_violation);
  }
}

TEST(Evaluator, RejectsBadDefinitions) {
  const auto env = smallWorld();
  auto expectThrowNaming = [](TrajectoryProblemDefinition def, const std::string& field) {
    try {
      TrajectoryEvaluator ev(def);
      FAIL() << "accepted a bad " << field;
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  auto def = straightLine(env, 2.0, 16.0, 6);
  auto bad = def;
  bad.start.position.x() = -5;
  expectThrowNaming(bad, "start.position");
  bad = def;
  bad.goal.position = Vec3(20.5, 10.5, 10.5);  // inside the wall
  expectThrowNaming(bad, "goal.position");
  bad = def;
  bad.start.speed = 3.0;
  expectThrowNaming(bad, "start.speed");
  bad = def;
  bad.degree = 6;
  expectThrowNaming(bad, "degree");
  bad = def;
  bad.interior_points = 1;  // 3 control points, degree 3
  expectThrowNaming(bad, "degree");
  bad = def;
  bad.objectives.sdf_radius_max = 0.5;
  expectThrowNaming(bad, "sdf_radius_max");
  bad = def;
  bad.limits.max_acceleration = std::nan("");
  expectThrowNaming(bad, "max_acceleration");
}

}  // namespace
}  // namespace arena
