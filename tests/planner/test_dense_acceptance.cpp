// checkDensely: the acceptance of every returned trajectory, and the slowing of one that the dense check finds
// just above a_max.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "arena/planner/planner.hpp"
#include "support/voxel_world.hpp"

namespace arena {
namespace {

struct Curved {
  PlanningProblem problem;
  PlannerSettings settings;
  std::unique_ptr<TrajectoryEvaluator> evaluator;
  std::vector<double> design;
  TrajectoryMetrics metrics;  ///< denseCheck of `design` with the problem's limits
};

/// An S-shaped curve through an empty 60 x 20 x 20 m world, from `end_speed` (rest by default) to it, its interior
/// speeds between 1.2 and 2 m/s (so that both the tangential and the normal acceleration matter).
Curved curved(double end_speed = 0.0) {
  Curved c;
  c.problem.environment = test::voxelWorld({Vec3(0, 0, 0), Vec3(60, 20, 20)}, {Index3(59, 19, 0)}, 0.5);
  c.problem.start = {Vec3(5, 10, 10), end_speed};
  c.problem.goal = {Vec3(55, 10, 10), end_speed};
  c.problem.energy.quadric = QuadricPowerModel::fromAxisPowers({3102, 3102, 3102, 3102, 3475, 3080});
  const std::vector<Vec3> nodes = {Vec3(5, 10, 10),  Vec3(12, 14, 10), Vec3(20, 6, 11), Vec3(28, 14, 10),
                                   Vec3(36, 6, 9),   Vec3(44, 14, 10), Vec3(55, 10, 10)};
  c.evaluator = std::make_unique<TrajectoryEvaluator>(trajectoryProblemDefinition(c.problem, c.settings, nodes));
  std::vector<ControlPoint> points;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const bool end = i == 0 || i + 1 == nodes.size();
    points.push_back({nodes[i], end ? end_speed : 1.2 + 0.8 * static_cast<double>(i % 2), 1.0 + 0.1 * static_cast<double>(i)});
  }
  c.design = c.evaluator->layout().encode(points);
  c.metrics = denseCheck(c.evaluator->trajectory(c.design.data()), *c.problem.environment, c.problem.energy,
                         c.problem.limits, 2000);
  return c;
}

/// The problem's limits with a_max the curve's dense maximum divided by `excess`.
VehicleLimits limitsBelow(const Curved& c, double excess) {
  VehicleLimits limits = c.problem.limits;
  limits.max_acceleration = c.metrics.max_accel_mps2 / excess;
  return limits;
}

TEST(CheckDensely, LeavesATrajectoryWithinTheLimitsUntouched) {
  const Curved c = curved();
  ASSERT_TRUE(c.metrics.collision_free && c.metrics.within_bounds);
  ASSERT_GT(c.metrics.max_accel_mps2, 0.2);
  const VehicleLimits limits = limitsBelow(c, 1.0 / 1.001);  // a_max 0.1 % above the curve's maximum
  const DenselyChecked checked =
      checkDensely(*c.evaluator, c.design, *c.problem.environment, c.problem.energy, limits, 2000);
  EXPECT_TRUE(checked.passes);
  EXPECT_FALSE(checked.slowed);
  EXPECT_EQ(checked.design, c.design);
  EXPECT_EQ(checked.metrics.max_accel_mps2, c.metrics.max_accel_mps2);
  EXPECT_EQ(checked.metrics.duration_s, c.metrics.duration_s);
}

// 0.5 % above a_max: the interior speeds are scaled by one factor, (1 - 1e-7) sqrt(a_max / max|a|), and the
// maximum falls by its square, to just under a_max. Positions and weights stay, so the path and its clearance do;
// the motion takes at most 1 / factor as long.
TEST(CheckDensely, SlowsATrajectoryJustAboveTheAccelerationLimitToMeetIt) {
  const Curved c = curved();
  const VehicleLimits limits = limitsBelow(c, 1.005);
  const DenselyChecked checked =
      checkDensely(*c.evaluator, c.design, *c.problem.environment, c.problem.energy, limits, 2000);
  ASSERT_TRUE(checked.passes);
  EXPECT_TRUE(checked.slowed);
  EXPECT_LE(checked.metrics.max_accel_mps2, limits.max_acceleration);
  EXPECT_GT(checked.metrics.max_accel_mps2, limits.max_acceleration * (1 - 1e-6));
  const double factor = (1 - 1e-7) * std::sqrt(1 / 1.005);
  const DesignVectorLayout& layout = c.evaluator->layout();
  for (int i = 1; i <= layout.interiorPoints(); ++i) {
    const std::size_t x = layout.interiorIndex(i);
    for (std::size_t k : {x, x + 1, x + 2, x + 4}) EXPECT_EQ(checked.design[k], c.design[k]) << "point " << i;
    EXPECT_NEAR(checked.design[x + 3], c.design[x + 3] * factor, 1e-12) << "point " << i;
  }
  EXPECT_EQ(checked.design[layout.startWeightIndex()], c.design[layout.startWeightIndex()]);
  EXPECT_EQ(checked.design[layout.goalWeightIndex()], c.design[layout.goalWeightIndex()]);
  EXPECT_NEAR(checked.metrics.length_m, c.metrics.length_m, 1e-12);
  EXPECT_EQ(checked.metrics.min_clearance_m, c.metrics.min_clearance_m);
  EXPECT_NEAR(checked.metrics.max_speed_mps, c.metrics.max_speed_mps * factor, 1e-12);
  // The time rule's floor (min_speed) times the stretches next to the ends where v < min_speed; they do not
  // scale, the rest takes 1 / factor as long.
  EXPECT_GT(checked.metrics.duration_s, c.metrics.duration_s);
  EXPECT_LE(checked.metrics.duration_s, c.metrics.duration_s / factor * (1 + 1e-12));
  // What the planner returns for it: the optimiser's objectives of the slowed design.
  const TrajectoryEvaluation before = c.evaluator->evaluate(c.design), after = c.evaluator->evaluate(checked.design);
  EXPECT_GT(after.time, before.time);
  EXPECT_LE(after.time, before.time / factor * (1 + 1e-12));
  EXPECT_EQ(after.safety, before.safety);
}

// With moving ends (fixed speeds, not decision variables) the scaling is not exact near them, so the check decides,
// within three rounds. The end speeds stay.
TEST(CheckDensely, SlowsAMemberWithMovingEndsAndKeepsTheirSpeeds) {
  const Curved c = curved(1.5);
  ASSERT_TRUE(c.metrics.collision_free && c.metrics.within_bounds);
  const VehicleLimits limits = limitsBelow(c, 1.005);
  const DenselyChecked checked =
      checkDensely(*c.evaluator, c.design, *c.problem.environment, c.problem.energy, limits, 2000);
  EXPECT_TRUE(checked.slowed);
  EXPECT_TRUE(checked.passes) << checked.metrics.max_accel_mps2 << " against " << limits.max_acceleration;
  EXPECT_EQ(checked.passes, meetsLimits(checked.metrics, limits));
  const Trajectory t = c.evaluator->trajectory(checked.design.data());
  EXPECT_EQ(t.controlPoints().front().speed, 1.5);
  EXPECT_EQ(t.controlPoints().back().speed, 1.5);
}

// More than 1 % above a_max is a gap of the optimiser's acceleration search, not rounding: rejected as it is.
// So is a trajectory that breaks another limit as well.
TEST(CheckDensely, RejectsWhatSlowingShouldNotRepair) {
  const Curved c = curved();
  const DenselyChecked far_above = checkDensely(*c.evaluator, c.design, *c.problem.environment, c.problem.energy,
                                                limitsBelow(c, 1.0 + 1.5 * kAccelerationSlowingRange), 2000);
  EXPECT_FALSE(far_above.passes);
  EXPECT_FALSE(far_above.slowed);
  EXPECT_EQ(far_above.design, c.design);

  VehicleLimits too_fast = limitsBelow(c, 1.005);
  too_fast.max_speed = 0.5 * c.metrics.max_speed_mps;
  const DenselyChecked speeding =
      checkDensely(*c.evaluator, c.design, *c.problem.environment, c.problem.energy, too_fast, 2000);
  EXPECT_FALSE(speeding.passes);
  EXPECT_FALSE(speeding.slowed);
  EXPECT_EQ(speeding.design, c.design);
}

TEST(PlanRejections, CountsEachLimitAFailedCheckBreaks) {
  const VehicleLimits limits;
  TrajectoryMetrics m;
  m.collision_free = false;
  m.within_bounds = true;
  m.max_speed_mps = limits.max_speed * (1 + 1e-6);
  m.max_accel_mps2 = limits.max_acceleration * 1.02;
  PlanResult::Rejections why;
  why.count(m, limits);
  m.collision_free = true;
  m.within_bounds = false;
  m.max_speed_mps = limits.max_speed;
  m.max_accel_mps2 = limits.max_acceleration * 1.5;
  why.count(m, limits);
  EXPECT_EQ(why.collision, 1);
  EXPECT_EQ(why.bounds, 1);
  EXPECT_EQ(why.speed, 1);
  EXPECT_EQ(why.acceleration, 2);
  EXPECT_EQ(why.worst_acceleration, limits.max_acceleration * 1.5);
  // Speed to rounding, acceleration exactly.
  EXPECT_TRUE(meetsLimits({0, 0, 0, 1, 1, limits.max_speed * (1 + 1e-10), limits.max_acceleration, true, true}, limits));
  EXPECT_FALSE(meetsLimits({0, 0, 0, 1, 1, limits.max_speed * (1 + 1e-8), limits.max_acceleration, true, true}, limits));
  EXPECT_FALSE(meetsLimits({0, 0, 0, 1, 1, limits.max_speed, limits.max_acceleration * (1 + 1e-12), true, true}, limits));
  EXPECT_FALSE(meetsLimits({0, 0, 0, 1, 1, limits.max_speed, limits.max_acceleration, false, true}, limits));
  EXPECT_FALSE(meetsLimits({0, 0, 0, 1, 1, limits.max_speed, limits.max_acceleration, true, false}, limits));
}

}  // namespace
}  // namespace arena
