// The objectives and constraints of one evaluation, against values worked by hand and a dense check.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

#include "arena/core/error.hpp"
#include "arena/objectives/dense_check.hpp"
#include "arena/objectives/trajectory_evaluator.hpp"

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

std::vector<double> randomDesign(const TrajectoryEvaluator& ev, std::mt19937_64& rng) {
  const auto& d = ev.definition();
  std::normal_distribution<double> jitter(0.0, 1.5);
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
