// The initial population (paper Sec. IV-B-1): the rope individual, the speed ladder (beyond the paper), and
// the component-wise Gaussian filter, checked value by value.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/objectives/trajectory_evaluator.hpp"
#include "arena/planner/planner.hpp"

namespace arena {
namespace {

// A 60 x 20 x 20 m world, one far voxel so that the map is not empty.
std::shared_ptr<const Environment> emptyWorld() {
  VoxelMap map;
  map.resolution = 1.0;
  map.occupied.push_back(Index3(59, 19, 0));
  EnvironmentSettings s;
  s.bounds = {Vec3(0, 0, 0), Vec3(60, 20, 20)};
  s.robot_radius = 0.5;
  s.field_resolution = 1.0;
  s.field_max_distance = 6.0;
  return std::make_shared<const Environment>(map, s);
}

// Nodes every `spacing` m on the line y = 10, z = 10 from x = 2, start and goal at rest.
struct Line {
  std::vector<Vec3> nodes;
  TrajectoryEvaluator evaluator;
};
Line line(int count, double spacing) {
  std::vector<Vec3> nodes;
  for (int i = 0; i < count; ++i) nodes.emplace_back(2.0 + spacing * i, 10.0, 10.0);
  TrajectoryProblemDefinition def;
  def.environment = emptyWorld();
  def.start = {nodes.front(), 0.0};
  def.goal = {nodes.back(), 0.0};
  def.interior_points = count - 2;
  def.energy.quadric = QuadricPowerModel::fromAxisPowers({3102, 3000, 3102, 3102, 3475, 3080});
  return {nodes, TrajectoryEvaluator(def)};
}

// The initial population of N_pop = `size` with a ladder of `levels`, the first individual at 1 m/s.
std::vector<std::vector<double>> populationOf(const Line& l, int size, int levels) {
  PlannerSettings settings;
  settings.population = size;
  settings.seed_speed_levels = levels;
  return initialPopulation(l.evaluator, l.nodes, settings, 1.0);
}

double interiorSpeed(const TrajectoryEvaluator& ev, const std::vector<double>& z, int i) {
  return z[ev.layout().interiorIndex(i) + 3];
}

TEST(InitialPopulation, SpeedLadderFollowsTheRopeIndividualAtItsCruiseSpeeds) {
  // v_max 2, a_max 2.2 (the defaults); nodes 5 m apart, so that the ramp sqrt(a_max s) >= 3.3 m/s never binds.
  const Line l = line(8, 5.0);
  const auto population = populationOf(l, 12, 4);
  ASSERT_EQ(population.size(), 12u);
  // The first individual at 1 m/s; the ladder's 0.5, 1.5 and 2 m/s (its 1 m/s level equals the first and is
  // skipped), all on the rope's nodes with weights 1.
  const double expected[] = {1.0, 0.5, 1.5, 2.0};
  const auto& layout = l.evaluator.layout();
  for (int k = 0; k < 4; ++k) {
    for (int i = 1; i <= layout.interiorPoints(); ++i) {
      EXPECT_DOUBLE_EQ(interiorSpeed(l.evaluator, population[k], i), expected[k]) << "individual " << k;
      const std::size_t b = layout.interiorIndex(i);
      for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(population[k][b + a], l.nodes[i][a]);
      EXPECT_DOUBLE_EQ(population[k][b + 4], 1.0);
    }
    EXPECT_DOUBLE_EQ(population[k][layout.startWeightIndex()], 1.0);
    EXPECT_DOUBLE_EQ(population[k][layout.goalWeightIndex()], 1.0);
  }
  // Then the Gaussian individuals: positions moved off the rope.
  double moved = 0.0;
  for (int i = 1; i <= layout.interiorPoints(); ++i)
    moved += std::abs(population[4][layout.interiorIndex(i) + 1] - 10.0);
  EXPECT_GT(moved, 1.0);
}

TEST(InitialPopulation, LadderOfZeroIsThePapersPopulation) {
  const Line l = line(8, 5.0);
  const auto a = populationOf(l, 12, 0);
  const auto b = populationOf(l, 12, 4);
  ASSERT_EQ(a.size(), 12u);
  // The Gaussian draws come in the same order: the ladder's three individuals push the last three out.
  EXPECT_EQ(a[0], b[0]);
  for (std::size_t k = 1; k + 3 < a.size(); ++k) EXPECT_EQ(a[k], b[k + 3]) << k;
}

TEST(InitialPopulation, LadderRampsUpFromTheStartAndDownToTheGoalAtHalfTheAccelerationLimit) {
  // Nodes 0.5 m apart over 10 m: the 2 m/s level is capped by v = sqrt(v0² + a_max s) near both ends
  // (v0 = 0, a_max = 2.2: 1.049 m/s at the first interior node, 2 m/s from s = 4/2.2 = 1.82 m on).
  const Line l = line(21, 0.5);
  const auto population = populationOf(l, 8, 1);
  const auto& z = population[1];
  const int last = l.evaluator.layout().interiorPoints();  // 19, node 19 is 0.5 m before the goal
  EXPECT_NEAR(interiorSpeed(l.evaluator, z, 1), std::sqrt(2.2 * 0.5), 1e-12);
  EXPECT_NEAR(interiorSpeed(l.evaluator, z, 2), std::sqrt(2.2 * 1.0), 1e-12);
  EXPECT_NEAR(interiorSpeed(l.evaluator, z, 3), std::sqrt(2.2 * 1.5), 1e-12);
  EXPECT_DOUBLE_EQ(interiorSpeed(l.evaluator, z, 4), 2.0);
  EXPECT_DOUBLE_EQ(interiorSpeed(l.evaluator, z, 10), 2.0);
  EXPECT_NEAR(interiorSpeed(l.evaluator, z, last), std::sqrt(2.2 * 0.5), 1e-12);
  EXPECT_NEAR(interiorSpeed(l.evaluator, z, last - 1), std::sqrt(2.2 * 1.0), 1e-12);
}

TEST(InitialPopulation, LadderFitsInASmallPopulation) {
  const Line l = line(8, 5.0);
  const auto population = populationOf(l, 2, 4);
  ASSERT_EQ(population.size(), 2u);
  EXPECT_DOUBLE_EQ(interiorSpeed(l.evaluator, population[1], 1), 0.5);
}

TEST(InitialPopulation, NegativeLadderIsRefusedByThePlanner) {
  PlanningProblem problem;
  PlannerSettings settings;
  settings.seed_speed_levels = -1;
  try {
    plan(problem, settings);
    FAIL() << "expected InvalidInput";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("planner.seed_speed_levels"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace arena
