// End to end on the real LiDAR map (map_test_3): the authors' query and five more. Every returned trajectory
// is re-checked here independently of the planner's own dense check: positions from the NURBS alone at
// 5000 parameters against the raw voxels (exact distance to the occupied cubes), speed from the curve, and
// acceleration by finite differences over the time rule's timestamps, of the curve's velocity and of the
// positions alone.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "arena/environment/octomap_io.hpp"
#include "arena/optimize/nsga2.hpp"
#include "arena/planner/planner.hpp"

namespace arena {
namespace {

struct MapFixture {
  std::shared_ptr<const Environment> env;
  MapFixture() {
    const VoxelMap map = loadOctomap(std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt");
    EnvironmentSettings s;
    s.bounds = {Vec3(-35, -33, 1), Vec3(129, 72, 55)};
    s.robot_radius = 0.5;
    s.field_resolution = 0.5;
    s.field_max_distance = 6.0;
    env = std::make_shared<const Environment>(map, s);
  }
};

const MapFixture& fixture() {
  static const MapFixture f;
  return f;
}

PlanningProblem problem(const Vec3& start, const Vec3& goal) {
  PlanningProblem p;
  p.environment = fixture().env;
  p.start = {start, 0.0};
  p.goal = {goal, 0.0};
  p.energy.quadric = QuadricPowerModel::fromAxisPowers({3102, 3102, 3102, 3102, 3475, 3080});
  return p;
}

/// The independent check of one trajectory: nothing from the planner but the curve.
void expectDenselyValid(const Trajectory& t, const PlanningProblem& p, const std::string& what) {
  const Environment& env = *p.environment;
  const auto dense = t.sample(5000, p.limits.min_speed);
  double min_clearance = 1e9, max_speed = 0, max_fd_accel = 0;
  for (std::size_t j = 0; j < dense.samples.size(); ++j) {
    const auto& s = dense.samples[j];
    min_clearance = std::min(min_clearance, env.occupancy().distanceToOccupied(s.position, 10.0));
    max_speed = std::max(max_speed, s.speed);
    EXPECT_TRUE(env.bounds().contains(s.position)) << what;
    // Where the speed is below the time rule's floor (min_speed, at a standing start or stop), the
    // timestamps advance at the floor and no longer follow the speed profile, so a difference of the curve's
    // velocities over them is not an acceleration (it reads floor dv/ds instead of v dv/ds: 2.5 m/s² on a
    // curve whose speed rises from rest within 7 mm). The check starts where all three speeds reach it.
    if (j > 0 && j + 1 < dense.samples.size()) {
      const auto& a = dense.samples[j - 1];
      const auto& b = dense.samples[j + 1];
      const bool timed_by_speed = std::min({a.speed, s.speed, b.speed}) >= p.limits.min_speed;
      if (timed_by_speed && b.t - a.t > 1e-9)
        max_fd_accel = std::max(max_fd_accel, ((b.velocity - a.velocity) / (b.t - a.t)).norm());
    }
  }
  // The motion the timestamps describe, from the positions alone (at max(v, v_floor) along the path): its
  // velocity and acceleration by central differences, at every sample, the floor's included.
  const auto& S = dense.samples;
  std::vector<Vec3> position_velocity(S.size(), Vec3::Zero());
  for (std::size_t j = 1; j + 1 < S.size(); ++j)
    position_velocity[j] = (S[j + 1].position - S[j - 1].position) / (S[j + 1].t - S[j - 1].t);
  double max_position_fd_accel = 0;
  for (std::size_t j = 2; j + 2 < S.size(); ++j)
    max_position_fd_accel = std::max(
        max_position_fd_accel, ((position_velocity[j + 1] - position_velocity[j - 1]) / (S[j + 1].t - S[j - 1].t)).norm());
  EXPECT_GE(min_clearance, env.robotRadius()) << what;
  EXPECT_LE(max_speed, p.limits.max_speed * (1 + 1e-9)) << what;
  EXPECT_LE(max_fd_accel, p.limits.max_acceleration * 1.05) << what;
  EXPECT_LE(max_position_fd_accel, p.limits.max_acceleration * 1.05) << what;
}

struct Query {
  const char* name;
  Vec3 start, goal;
};

void PrintTo(const Query& q, std::ostream* os) { *os << q.name; }

class PlannerOnMap : public ::testing::TestWithParam<Query> {};

TEST_P(PlannerOnMap, FeasibleNonDominatedFrontThatPassesAnIndependentDenseCheck) {
  const Query q = GetParam();
  const PlanningProblem p = problem(q.start, q.goal);
  PlannerSettings s;  // the paper's defaults
  s.seed = 7;
  const PlanResult r = plan(p, s);
  ASSERT_EQ(r.status, PlanStatus::ok) << q.name << ": " << r.reason;
  ASSERT_FALSE(r.pareto.empty()) << q.name;
  for (std::size_t i = 0; i < r.pareto.size(); ++i) {
    expectDenselyValid(r.pareto[i].trajectory, p, std::string(q.name) + " #" + std::to_string(i));
    EXPECT_TRUE(r.pareto[i].evaluation.feasible());
    // The planner's own dense check, whose acceleration search locates the peaks: the hard limits hold without
    // a tolerance (checkDensely slows a member found just above a_max).
    EXPECT_LE(r.pareto[i].metrics.max_accel_mps2, p.limits.max_acceleration) << q.name;
    EXPECT_LE(r.pareto[i].metrics.max_speed_mps, p.limits.max_speed * (1 + kLimitRounding)) << q.name;
    for (std::size_t k = 0; k < r.pareto.size(); ++k) {
      if (k == i) continue;
      const auto& a = r.pareto[k].evaluation;
      const auto& b = r.pareto[i].evaluation;
      const bool dominates = a.time <= b.time && a.safety <= b.safety && a.energy <= b.energy &&
                             (a.time < b.time || a.safety < b.safety || a.energy < b.energy);
      EXPECT_FALSE(dominates) << q.name << ": #" << k << " dominates #" << i;
      EXPECT_FALSE(a.time == b.time && a.safety == b.safety && a.energy == b.energy) << "duplicate";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Queries, PlannerOnMap,
    ::testing::Values(Query{"authors", Vec3(95.367, 15.637, 6.376), Vec3(59.367, -26.573, 44.997)},
                      Query{"along_the_line", Vec3(-20, 30, 10), Vec3(120, 40, 20)},
                      Query{"across_the_conductors", Vec3(0, -30, 30), Vec3(0, 60, 30)},
                      Query{"between_the_scaffolds", Vec3(40, 20, 5), Vec3(90, -20, 8)},
                      Query{"around_the_pylon", Vec3(118, 30, 10), Vec3(95, -30, 40)},
                      Query{"high_to_low", Vec3(20, 50, 40), Vec3(-20, -25, 5)}),
    [](const auto& info) { return std::string(info.param.name); });

/// The authors' query planned once (seed 3) for the selection tests.
const PlanResult& authorsFront() {
  static const PlanResult r = [] {
    PlannerSettings s;
    s.seed = 3;
    return plan(problem(Vec3(95.367, 15.637, 6.376), Vec3(59.367, -26.573, 44.997)), s);
  }();
  return r;
}

TEST(PlannerOnMap, PaperVoteFollowsTheRisksWithASafetyLeaningBase) {
  const PlanResult& r = authorsFront();
  ASSERT_GE(r.pareto.size(), 3u);
  // In this query time and energy rise together (the LineDrone's power is nearly the same in every
  // direction), so with equal base coefficients k_T + k_E outweighs k_S for every risk and the fastest
  // always wins. A safety-leaning base, as the paper's flight test (k_S 0.5), lets the risks move the choice.
  const VotingCoefficients base{0.2, 0.5, 0.3};
  const auto pick = [&](MissionRisks risks) {
    return r.pareto[selectTrajectory(r.pareto, risks, base, SelectionMethod::paper).index].evaluation;
  };
  double previous_safety = 1e9, previous_time = 1e9;
  for (double level : {0.0, 0.5, 1.0}) {
    const auto windy = pick({level, 0, 0, 0});
    EXPECT_LE(windy.safety, previous_safety + 1e-12) << "wind " << level;
    previous_safety = windy.safety;
    const auto low_battery = pick({0, 0, 0, level});
    EXPECT_LE(low_battery.time, previous_time + 1e-12) << "battery " << level;
    previous_time = low_battery.time;
  }
  // The two extremes: full wind risk picks a safer, slower trajectory than full battery risk.
  const auto windy = pick({1, 0, 0, 0});
  const auto low_battery = pick({0, 0, 0, 1});
  EXPECT_LE(windy.safety, low_battery.safety);
  EXPECT_LE(low_battery.time, windy.time);
  EXPECT_TRUE(windy.safety < low_battery.safety || low_battery.time < windy.time) << "the risks changed nothing";
}

TEST(PlannerOnMap, ArenaSelectionAnswersEachRiskWithTheDefaultBase) {
  const PlanResult& r = authorsFront();
  ASSERT_GE(r.pareto.size(), 3u);
  const VotingCoefficients base;  // 1/3 each: where the paper's vote keeps the fastest member at every risk
  const auto pick = [&](MissionRisks risks) {
    return r.pareto[selectTrajectory(r.pareto, risks, base, SelectionMethod::arena).index].metrics;
  };
  double front_max_clearance = 0, front_min_duration = 1e9;
  for (const auto& t : r.pareto) {
    front_max_clearance = std::max(front_max_clearance, t.metrics.min_clearance_m);
    front_min_duration = std::min(front_min_duration, t.metrics.duration_s);
  }
  const TrajectoryMetrics calm = pick({});
  for (int risk = 0; risk < 4; ++risk) {
    TrajectoryMetrics previous = calm;
    for (int step = 1; step <= 10; ++step) {
      MissionRisks q;
      (risk == 0 ? q.wind : risk == 1 ? q.communication : risk == 2 ? q.localization : q.battery) = 0.1 * step;
      const TrajectoryMetrics m = pick(q);
      if (risk < 3)
        EXPECT_GE(m.min_clearance_m, previous.min_clearance_m) << "risk " << risk << " level " << 0.1 * step;
      else
        EXPECT_LE(m.duration_s, previous.duration_s) << "battery " << 0.1 * step;
      previous = m;
    }
  }
  // Full wind flies the front's safest member or close to it; full battery risk its fastest or close to it.
  const TrajectoryMetrics windy = pick({1, 0, 0, 0}), low_battery = pick({0, 0, 0, 1});
  EXPECT_GT(windy.min_clearance_m, calm.min_clearance_m + 1.0);
  EXPECT_GE(windy.min_clearance_m, 0.9 * front_max_clearance);
  EXPECT_LT(low_battery.duration_s, calm.duration_s);
  EXPECT_LE(low_battery.duration_s, front_min_duration * 1.001);
}

TEST(PlannerOnMap, TwoThreadsGiveTheFrontOfOne) {
  // The evaluations and the front's dense checks are a plan's only parallel parts, each result in its own slot:
  // the same seed gives the same run on one thread and on two.
  const PlanningProblem p = problem(Vec3(95.367, 15.637, 6.376), Vec3(59.367, -26.573, 44.997));
  PlannerSettings s;
  s.generations = 200;
  s.seed = 11;
  const PlanResult one = plan(p, s);
  s.threads = 2;
  const PlanResult two = plan(p, s);
  ASSERT_FALSE(one.pareto.empty()) << one.reason;
  EXPECT_EQ(two.evaluations, one.evaluations);
  EXPECT_EQ(two.rejected_by_dense_check, one.rejected_by_dense_check);
  ASSERT_EQ(two.pareto.size(), one.pareto.size());
  for (std::size_t i = 0; i < one.pareto.size(); ++i) {
    EXPECT_EQ(two.pareto[i].design, one.pareto[i].design) << i;
    EXPECT_EQ(two.pareto[i].evaluation.time, one.pareto[i].evaluation.time) << i;
    EXPECT_EQ(two.pareto[i].evaluation.safety, one.pareto[i].evaluation.safety) << i;
    EXPECT_EQ(two.pareto[i].evaluation.energy, one.pareto[i].evaluation.energy) << i;
    EXPECT_EQ(two.pareto[i].metrics.min_clearance_m, one.pareto[i].metrics.min_clearance_m) << i;
  }
}

TEST(PlannerOnMap, DeadlineReturnsTheBestFrontSoFarWithAReason) {
  const PlanningProblem p = problem(Vec3(95.367, 15.637, 6.376), Vec3(59.367, -26.573, 44.997));
  PlannerSettings s;
  s.generations = 1000000;
  s.time_limit = 0.3;
  const PlanResult r = plan(p, s);
  EXPECT_EQ(r.status, PlanStatus::time_limit);
  EXPECT_NE(r.reason.find("time limit"), std::string::npos);
  EXPECT_LT(r.generations_run, 1000000);
  EXPECT_FALSE(r.pareto.empty());
}

TEST(PlannerOnMap, UnreachableGoalIsNoPath) {
  // A goal sealed in a box of voxels in a small synthetic map.
  VoxelMap map;
  for (int x = 8; x <= 12; ++x)
    for (int y = 8; y <= 12; ++y)
      for (int z = 8; z <= 12; ++z)
        if (x == 8 || x == 12 || y == 8 || y == 12 || z == 8 || z == 12) map.occupied.push_back(Index3(x, y, z));
  EnvironmentSettings es;
  es.bounds = {Vec3(0, 0, 0), Vec3(20, 20, 20)};
  es.robot_radius = 0.3;
  es.field_resolution = 0.5;  // fine enough for the proof that no path exists (Environment::mayConnect)
  PlanningProblem p;
  p.environment = std::make_shared<const Environment>(map, es);
  p.start = {Vec3(2, 2, 2), 0.0};
  p.goal = {Vec3(10.5, 10.5, 10.5), 0.0};
  p.energy.quadric = QuadricPowerModel::fromAxisPowers({3102, 3102, 3102, 3102, 3475, 3080});
  PlannerSettings s;
  s.seeding_time_limit = 0.2;
  const PlanResult r = plan(p, s);
  EXPECT_EQ(r.status, PlanStatus::no_path);
  EXPECT_NE(r.reason.find("none exists"), std::string::npos) << r.reason;  // proved, not only timed out
  EXPECT_TRUE(r.pareto.empty());
}

}  // namespace
}  // namespace arena
