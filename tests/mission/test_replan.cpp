// The planner's additions for replanning in flight (include/arena/planner/planner.hpp): guide paths resampled
// at equal arc length, a start tangent pinned along the current velocity, the warm start and the early stop.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/io/scenario_io.hpp"
#include "arena/mission/mission.hpp"

#include "support/example.hpp"

using namespace arena;

TEST(ResamplePath, EqualArcLengthWithInterpolatedSpeeds) {
  // An L of lengths 3 and 1: 5 points every 1 m.
  const std::vector<ControlPoint> path = {{Vec3(0, 0, 0), 0.0, 1}, {Vec3(3, 0, 0), 1.5, 1}, {Vec3(3, 1, 0), 2.0, 1}};
  const auto r = resamplePath(path, 5);
  ASSERT_EQ(r.size(), 5u);
  const Vec3 expected[] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {3, 1, 0}};
  const double speeds[] = {0.0, 0.5, 1.0, 1.5, 2.0};
  for (int j = 0; j < 5; ++j) {
    EXPECT_LT((r[j].position - expected[j]).norm(), 1e-12) << j;
    EXPECT_NEAR(r[j].speed, speeds[j], 1e-12) << j;
    EXPECT_EQ(r[j].weight, 1.0);
  }
  EXPECT_THROW(resamplePath({}, 4), InvalidInput);
  EXPECT_THROW(resamplePath(path, 1), InvalidInput);
}

namespace {

using Example = arena::test::LoadedExample;

const Example& example() {
  static const std::unique_ptr<Example> e = arena::test::loadExample("examples/powerline.yaml", 150);
  return *e;
}

}  // namespace

TEST(Replan, PinnedStartTangentWarmStartAndEarlyStop) {
  const Example& e = example();
  const PlanResult first = plan(e.problem, e.scenario.planner);
  ASSERT_FALSE(first.pareto.empty()) << first.reason;
  // A mid-flight state on the fastest trajectory.
  const Trajectory& flying = first.pareto.front().trajectory;
  const TrajectorySample state = flying.state(0.3);
  ASSERT_GT(state.speed, 1.0);
  PlanningProblem p = e.problem;
  p.start = {state.position, state.speed};
  p.start_direction = state.velocity;
  PlannerSettings s = e.scenario.planner;
  s.generations = 500;  // progress reported every 500 / 20 = 25 generations: at every check of the early stop
  s.stall_generations = 25;
  s.warm_start = warmStartPaths(first.pareto, 0, p.start, e.scenario.limits.min_speed, 39);
  ASSERT_EQ(s.warm_start.size(), std::min<std::size_t>(first.pareto.size(), 39));
  // The shifted front starts at the current state.
  for (const auto& guide : s.warm_start) EXPECT_LT((guide.front().position - state.position).norm(), 1e-12);
  std::vector<PlanProgress> reports;
  const PlanResult replan = plan(p, s, [&](const PlanProgress& q) { reports.push_back(q); });
  ASSERT_FALSE(replan.pareto.empty()) << replan.reason;
  // The early stop: how soon it comes depends on the run (seeds 1-20 of this replan stop after 75 to 250
  // generations, seed 1 after 100), so the test holds the stop to its rule rather than to a generation count:
  // it stopped before the budget, at a check, at the first check where no objective's best feasible value
  // improved by more than stall_tolerance (relative) on the check before, and not earlier.
  EXPECT_LT(replan.generations_run, s.generations);
  EXPECT_EQ(replan.generations_run % 25, 0);            // at a check
  ASSERT_GE(reports.size(), 2u);
  EXPECT_EQ(reports.back().generation, replan.generations_run);
  for (std::size_t k = 0; k < reports.size(); ++k) {
    EXPECT_EQ(reports[k].generation, 25 * static_cast<int>(k + 1));
    EXPECT_GT(reports[k].feasible, 0);
  }
  for (std::size_t k = 1; k < reports.size(); ++k) {
    const PlanProgress &before = reports[k - 1], &now = reports[k];
    const auto improved = [&](double was, double is) { return is < was - s.stall_tolerance * std::abs(was); };
    const bool any = improved(before.best_time, now.best_time) || improved(before.best_safety, now.best_safety) ||
                     improved(before.best_energy, now.best_energy);
    EXPECT_EQ(any, k + 1 < reports.size()) << "check at generation " << now.generation;
  }
  const double length = 0.5 * s.node_spacing;           // start_tangent_length <= 0: δ_rope / 2
  for (const auto& t : replan.pareto) {
    const auto cps = t.trajectory.controlPoints();
    EXPECT_LT((cps[0].position - state.position).norm(), 1e-12);
    EXPECT_NEAR(cps[0].speed, state.speed, 1e-12);
    EXPECT_LT((cps[1].position - (state.position + length * state.velocity.normalized())).norm(), 1e-9);
    const TrajectorySample s0 = t.trajectory.state(0.0);
    EXPECT_GT(s0.velocity.normalized().dot(state.velocity.normalized()), 1 - 1e-12);
  }
}

TEST(Replan, RejectsBadSettings) {
  const Example& e = example();
  PlannerSettings s = e.scenario.planner;
  s.stall_generations = -1;
  EXPECT_THROW(plan(e.problem, s), InvalidInput);
  s = e.scenario.planner;
  s.stall_tolerance = std::nan("");
  EXPECT_THROW(plan(e.problem, s), InvalidInput);
}
