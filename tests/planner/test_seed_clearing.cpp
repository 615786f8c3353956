// clearSeedPath (beyond the paper): a rope pulled tight over an obstacle controls a NURBS that cuts its corner
// into the obstacle; the pushed nodes give a rope individual that the evaluator certifies and that an
// independent dense check (exact distances to the voxels at 5000 points of the curve) finds free.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/init/rrt_rope.hpp"
#include "arena/planner/planner.hpp"
#include "support/example.hpp"
#include "support/voxel_world.hpp"

namespace arena {
namespace {

// A 60 x 20 x 20 m world of 1 m voxels with a wall x in [29, 31], z in [0, 12] across it, unless `open`.
std::shared_ptr<const Environment> wallWorld(bool open = false) {
  std::vector<Index3> occupied = {Index3(59, 19, 0)};
  if (!open)
    for (int x = 29; x < 31; ++x)
      for (int y = 0; y < 20; ++y)
        for (int z = 0; z < 12; ++z) occupied.push_back(Index3(x, y, z));
  return test::voxelWorld({Vec3(0, 0, 0), Vec3(60, 20, 20)}, std::move(occupied), 0.5);
}

struct Seeded {
  PlanningProblem problem;
  PlannerSettings settings;
  std::vector<Vec3> nodes;
  std::unique_ptr<TrajectoryEvaluator> evaluator;
};

Seeded seeded(std::shared_ptr<const Environment> env, const Vec3& start, const Vec3& goal) {
  Seeded s;
  s.problem.environment = std::move(env);
  s.problem.start = {start, 0.0};
  s.problem.goal = {goal, 0.0};
  s.problem.energy.quadric = QuadricPowerModel::fromAxisPowers({3102, 3102, 3102, 3102, 3475, 3080});
  const RopePath rope = planRopePath(*s.problem.environment, start, goal, ropeSettings(s.settings));
  EXPECT_EQ(rope.status, SeedStatus::ok) << rope.reason;
  s.nodes = rope.nodes;
  s.evaluator = std::make_unique<TrajectoryEvaluator>(trajectoryProblemDefinition(s.problem, s.settings, s.nodes));
  return s;
}

/// The rope individual of `nodes` as plan() builds it (min speed, weights 1).
Trajectory ropeCurve(const Seeded& s, const std::vector<Vec3>& nodes) {
  std::vector<ControlPoint> points;
  for (const Vec3& p : nodes) points.push_back({p, s.problem.limits.min_speed, 1.0});
  return Trajectory::fromControlPoints(s.settings.degree, points);
}

double collision(const Seeded& s, const std::vector<Vec3>& nodes) {
  return s.evaluator->evaluate(s.evaluator->layout().encode(ropeCurve(s, nodes).controlPoints())).collision_violation;
}

/// The smallest exact clearance of the curve at 5000 parameters: nothing from the evaluator.
double denseClearance(const Seeded& s, const std::vector<Vec3>& nodes) {
  const Trajectory t = ropeCurve(s, nodes);
  const auto dense = t.sample(5000, s.problem.limits.min_speed);
  double smallest = 1e9;
  for (const auto& sample : dense.samples)
    smallest = std::min(smallest, s.problem.environment->exactClearance(sample.position, 10.0));
  return smallest;
}

TEST(ClearSeedPath, PushesARopeOverAWallUntilItsCurveIsFree) {
  Seeded s = seeded(wallWorld(), Vec3(10, 10, 8), Vec3(50, 10, 8));
  // The rope runs over the wall's top edges at the robot radius, and the curve cuts them.
  ASSERT_GT(collision(s, s.nodes), 0.0) << "the rope's curve was free: the test shows nothing";
  ASSERT_LT(denseClearance(s, s.nodes), 0.5);
  const std::vector<Vec3> rope = s.nodes;
  const SeedClearing c =
      clearSeedPath(*s.evaluator, s.nodes, s.settings, s.evaluator->lowerBounds(), s.evaluator->upperBounds());
  EXPECT_TRUE(c.collision_free);
  EXPECT_GE(c.rounds, 1);
  EXPECT_LE(c.rounds, s.settings.seed_clearing_rounds);
  EXPECT_EQ(collision(s, s.nodes), 0.0);
  EXPECT_GE(denseClearance(s, s.nodes), 0.5);
  // The ends stay, and no node moves farther than the last round's target asks.
  EXPECT_EQ(s.nodes.front(), rope.front());
  EXPECT_EQ(s.nodes.back(), rope.back());
  double largest = 0.0;
  for (std::size_t i = 0; i < rope.size(); ++i) largest = std::max(largest, (s.nodes[i] - rope[i]).norm());
  EXPECT_DOUBLE_EQ(c.max_shift, largest);
  EXPECT_GT(c.max_shift, 0.0);
  EXPECT_LE(c.max_shift, c.rounds * s.settings.seed_clearing_step + 0.5);
}

TEST(ClearSeedPath, ZeroRoundsIsThePapersRopeAndAFreeRopeIsLeftAlone) {
  Seeded s = seeded(wallWorld(), Vec3(10, 10, 8), Vec3(50, 10, 8));
  const std::vector<Vec3> rope = s.nodes;
  s.settings.seed_clearing_rounds = 0;
  const SeedClearing none =
      clearSeedPath(*s.evaluator, s.nodes, s.settings, s.evaluator->lowerBounds(), s.evaluator->upperBounds());
  EXPECT_EQ(s.nodes, rope);
  EXPECT_EQ(none.rounds, 0);
  EXPECT_FALSE(none.collision_free);

  Seeded free = seeded(wallWorld(/*open=*/true), Vec3(10, 10, 8), Vec3(50, 10, 8));
  const std::vector<Vec3> straight = free.nodes;
  const SeedClearing c = clearSeedPath(*free.evaluator, free.nodes, free.settings, free.evaluator->lowerBounds(),
                                       free.evaluator->upperBounds());
  EXPECT_EQ(free.nodes, straight);
  EXPECT_EQ(c.rounds, 0);
  EXPECT_EQ(c.max_shift, 0.0);
  EXPECT_TRUE(c.collision_free);
}

TEST(ClearSeedPath, RefusesBadSettingsNamingTheField) {
  Seeded s = seeded(wallWorld(), Vec3(10, 10, 8), Vec3(50, 10, 8));
  const auto message = [&](PlannerSettings settings) -> std::string {
    try {
      plan(s.problem, settings);
    } catch (const InvalidInput& e) {
      return e.what();
    }
    return "no exception";
  };
  PlannerSettings bad;
  bad.seed_clearing_rounds = -1;
  EXPECT_NE(message(bad).find("planner.seed_clearing_rounds"), std::string::npos) << message(bad);
  bad = PlannerSettings();
  bad.seed_clearing_step = 0.0;
  EXPECT_NE(message(bad).find("planner.seed_clearing_step"), std::string::npos) << message(bad);
  std::vector<Vec3> short_path = {s.nodes.front(), s.nodes.back()};
  EXPECT_THROW(clearSeedPath(*s.evaluator, short_path, s.settings, s.evaluator->lowerBounds(),
                             s.evaluator->upperBounds()),
               InvalidInput);
}

// On the real map the example's rope individual, as RRT-Rope makes it, collides for seeds 2, 3 and 4 (a
// violation of 2 to 6 mm); clearing gives each of these plans a free one to start from.
TEST(ClearSeedPath, ClearsTheExamplesRopesOnTheRealMap) {
  const auto x = test::loadExample("examples/powerline.yaml", 1);
  for (std::uint64_t seed : {2, 3, 4}) {
    Seeded s;
    s.problem = x->problem;
    s.settings = x->scenario.planner;
    s.settings.seed = seed;
    const RopePath rope = planRopePath(*s.problem.environment, s.problem.start.position, s.problem.goal.position,
                                       ropeSettings(s.settings));
    ASSERT_EQ(rope.status, SeedStatus::ok);
    s.nodes = rope.nodes;
    s.evaluator = std::make_unique<TrajectoryEvaluator>(trajectoryProblemDefinition(s.problem, s.settings, s.nodes));
    ASSERT_GT(collision(s, s.nodes), 0.0) << "seed " << seed << ": the rope was free already";
    const SeedClearing c =
        clearSeedPath(*s.evaluator, s.nodes, s.settings, s.evaluator->lowerBounds(), s.evaluator->upperBounds());
    EXPECT_TRUE(c.collision_free) << "seed " << seed;
    EXPECT_GE(denseClearance(s, s.nodes), s.problem.environment->robotRadius()) << "seed " << seed;
  }
}

}  // namespace
}  // namespace arena
