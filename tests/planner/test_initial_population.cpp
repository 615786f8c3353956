// The initial population (paper Sec. IV-B-1): the rope individual, the speed ladder (beyond the paper), and
// the component-wise Gaussian filter, checked value by value; the ladder of any individual and its late entry
// as immigrants.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <memory>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/objectives/trajectory_evaluator.hpp"
#include "arena/planner/planner.hpp"
#include "support/planner_refusal.hpp"
#include "support/voxel_world.hpp"

namespace arena {
namespace {

// A 60 x 20 x 20 m world, one far voxel so that the map is not empty, and `extra` voxels.
std::shared_ptr<const Environment> world(std::vector<Index3> extra = {}) {
  std::vector<Index3> occupied = {Index3(59, 19, 0)};
  occupied.insert(occupied.end(), extra.begin(), extra.end());
  return test::voxelWorld({Vec3(0, 0, 0), Vec3(60, 20, 20)}, std::move(occupied), 1.0);
}

// Nodes every `spacing` m on the line y = 10, z = 10 from x = 2, start and goal at rest.
struct Line {
  std::vector<Vec3> nodes;
  TrajectoryEvaluator evaluator;
};
// With `blocked`, the voxel [19, 20] x [9, 10] x [9, 10] across the line.
Line line(int count, double spacing, bool blocked = false, std::vector<Index3> extra = {}) {
  std::vector<Vec3> nodes;
  for (int i = 0; i < count; ++i) nodes.emplace_back(2.0 + spacing * i, 10.0, 10.0);
  if (blocked) extra.push_back(Index3(19, 9, 9));
  TrajectoryProblemDefinition def;
  def.environment = world(std::move(extra));
  def.start = {nodes.front(), 0.0};
  def.goal = {nodes.back(), 0.0};
  def.interior_points = count - 2;
  def.energy.quadric = QuadricPowerModel::fromAxisPowers({3102, 3000, 3102, 3102, 3475, 3080});
  return {nodes, TrajectoryEvaluator(def)};
}

// The initial population of N_pop = `size` with a ladder of `levels` in it (seed_speed_generation 0), the first
// individual at 1 m/s.
std::vector<std::vector<double>> populationOf(const Line& l, int size, int levels) {
  PlannerSettings settings;
  settings.population = size;
  settings.seed_speed_levels = levels;
  settings.seed_speed_generation = 0;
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

using test::expectRefused;

TEST(InitialPopulation, BadLadderSettingsAreRefusedByThePlanner) {
  PlannerSettings settings;
  settings.seed_speed_levels = -1;
  expectRefused(settings, "planner.seed_speed_levels");
  settings = PlannerSettings{};
  settings.seed_speed_generation = -1;
  expectRefused(settings, "planner.seed_speed_generation");
}

TEST(InitialPopulation, LateLadderLeavesThePapersPopulation) {
  const Line l = line(8, 5.0);
  PlannerSettings late;
  late.population = 12;
  late.seed_speed_generation = 10;
  EXPECT_EQ(initialPopulation(l.evaluator, l.nodes, late, 1.0), populationOf(l, 12, 0));
  // Without generations it can only be in the initial population.
  late.generations = 0;
  EXPECT_EQ(initialPopulation(l.evaluator, l.nodes, late, 1.0), populationOf(l, 12, 4));
}

TEST(InitialPopulation, LadderOfAnInfeasibleRopeIsInTheInitialPopulation) {
  // The line crosses a voxel: the rope individual (and every copy of its path) collides.
  const Line l = line(8, 5.0, /*blocked=*/true);
  const auto paper = populationOf(l, 12, 0);
  ASSERT_FALSE(l.evaluator.evaluate(paper.front()).feasible());
  PlannerSettings late;
  late.population = 12;
  late.seed_speed_generation = 10;
  EXPECT_EQ(initialPopulation(l.evaluator, l.nodes, late, 1.0), populationOf(l, 12, 4));
  Nsga2Settings ns;
  setSpeedLadderImmigration(ns, l.evaluator, paper.front(), late);
  EXPECT_EQ(ns.immigration_generation, 0);
  EXPECT_FALSE(static_cast<bool>(ns.immigration));
}

// The control points' positions and weights of z at the ladder's cruise speeds: the ramp follows z's control
// polygon, whatever z is.
TEST(SpeedLadder, KeepsAnIndividualsPathAndWeightsAndRampsAlongItsPolygon) {
  const Line l = line(8, 5.0);
  const auto& layout = l.evaluator.layout();
  std::vector<double> z = populationOf(l, 12, 0)[6];  // a Gaussian individual
  for (int i = 1; i <= layout.interiorPoints(); ++i) z[layout.interiorIndex(i) + 4] = 1.25;
  PlannerSettings settings;
  settings.seed_speed_levels = 4;
  const auto ladder = speedLadder(l.evaluator, z, settings);
  ASSERT_EQ(ladder.size(), 4u);  // z's speeds are random: no level equals it
  const auto points = l.evaluator.controlPoints(z.data());
  std::vector<double> along(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i) along[i] = along[i - 1] + (points[i].position - points[i - 1].position).norm();
  for (int level = 1; level <= 4; ++level) {
    const auto& copy = ladder[static_cast<std::size_t>(level - 1)];
    for (int i = 1; i <= layout.interiorPoints(); ++i) {
      const std::size_t b = layout.interiorIndex(i);
      for (int a = 0; a < 3; ++a) EXPECT_DOUBLE_EQ(copy[b + a], z[b + a]);
      EXPECT_DOUBLE_EQ(copy[b + 4], 1.25);
      // v_max 2, a_max 2.2, start and goal at rest.
      const double expected = std::min({2.0 * level / 4, std::sqrt(2.2 * along[i]), std::sqrt(2.2 * (along.back() - along[i]))});
      EXPECT_NEAR(copy[b + 3], expected, 1e-12) << "level " << level << " node " << i;
    }
    EXPECT_DOUBLE_EQ(copy[layout.startWeightIndex()], z[layout.startWeightIndex()]);
  }
}

TEST(SpeedLadder, ImmigratesOnTheShortestFeasibleMemberOrOnTheRopeIndividual) {
  const Line l = line(8, 5.0);
  const auto& layout = l.evaluator.layout();
  const auto paper = populationOf(l, 12, 0);
  const std::vector<double>& rope = paper[0];
  PlannerSettings settings;
  settings.seed_speed_generation = 7;
  Nsga2Settings ns;
  setSpeedLadderImmigration(ns, l.evaluator, rope, settings, /*other_class_seeded=*/true);
  EXPECT_EQ(ns.immigration_generation, 7);
  ASSERT_TRUE(static_cast<bool>(ns.immigration));
  // `bent`: the rope with one node 1 m off the line (feasible); paper[5]: a Gaussian individual (feasible, long).
  std::vector<double> bent = rope;
  bent[layout.interiorIndex(3) + 1] += 1.0;
  const auto positionsOf = [&](const std::vector<double>& z) {
    std::vector<double> p;
    for (int i = 1; i <= layout.interiorPoints(); ++i)
      for (int a = 0; a < 3; ++a) p.push_back(z[layout.interiorIndex(i) + a]);
    return p;
  };
  // Another class seeded and the rope individual lost from the population: its ladder, not that of the
  // shortest member left (bent).
  std::vector<Individual> population = {{paper[5], {0, 0, 0}, 0.0}, {bent, {0, 0, 0}, 0.0}};
  auto immigrants = ns.immigration(population);
  ASSERT_EQ(immigrants.size(), 3u);  // 0.5, 1.5, 2 m/s: the 1 m/s level equals the rope individual's speeds
  for (const auto& z : immigrants) EXPECT_EQ(positionsOf(z), positionsOf(rope));
  // The population's only class: the shortest feasible member's (bent), the rope individual no candidate.
  Nsga2Settings one_class;
  setSpeedLadderImmigration(one_class, l.evaluator, rope, settings);
  immigrants = one_class.immigration(population);
  ASSERT_EQ(immigrants.size(), 3u);
  for (const auto& z : immigrants) EXPECT_EQ(positionsOf(z), positionsOf(bent));
  // A feasible member shorter than the rope individual: its ladder. Here the rope individual is bent and
  // the straight path, feasible, is in the population.
  Nsga2Settings from_bent;
  setSpeedLadderImmigration(from_bent, l.evaluator, bent, settings, /*other_class_seeded=*/true);
  ASSERT_TRUE(static_cast<bool>(from_bent.immigration));
  population = {{paper[5], {0, 0, 0}, 0.0}, {rope, {0, 0, 0}, 0.0}};
  immigrants = from_bent.immigration(population);
  ASSERT_EQ(immigrants.size(), 3u);
  for (const auto& z : immigrants) EXPECT_EQ(positionsOf(z), positionsOf(rope));
  // The straight path infeasible, the Gaussian one longer than the rope individual: the rope individual's.
  population = {{paper[5], {0, 0, 0}, 0.0}, {rope, {0, 0, 0}, 1.0}};
  immigrants = from_bent.immigration(population);
  ASSERT_EQ(immigrants.size(), 3u);
  for (const auto& z : immigrants) EXPECT_EQ(positionsOf(z), positionsOf(bent));
  // None feasible: the rope individual's.
  for (auto& individual : population) individual.violation = 1.0;
  immigrants = from_bent.immigration(population);
  ASSERT_EQ(immigrants.size(), 3u);
  for (const auto& z : immigrants) EXPECT_EQ(positionsOf(z), positionsOf(bent));
  // A short run: at its last generation.
  settings.generations = 5;
  Nsga2Settings short_run;
  setSpeedLadderImmigration(short_run, l.evaluator, rope, settings);
  EXPECT_EQ(short_run.immigration_generation, 5);
  // No ladder, or the ladder in the initial population: no immigration.
  settings.generations = 1000;
  for (auto [levels, generation] : {std::pair{0, 7}, std::pair{4, 0}}) {
    Nsga2Settings none;
    settings.seed_speed_levels = levels;
    settings.seed_speed_generation = generation;
    setSpeedLadderImmigration(none, l.evaluator, rope, settings);
    EXPECT_EQ(none.immigration_generation, 0);
    EXPECT_FALSE(static_cast<bool>(none.immigration));
  }
}

TEST(SeedOtherRopes, ResampledRopesReplaceTheLastGaussianIndividualsBeforeTheWarmStarts) {
  const Line l = line(8, 5.0);  // x = 2 .. 37 on y = z = 10; 6 interior control points
  const auto& layout = l.evaluator.layout();
  const std::vector<double>& lower = l.evaluator.lowerBounds();
  const std::vector<double>& upper = l.evaluator.upperBounds();
  const std::vector<std::vector<double>> before = populationOf(l, 12, 0);
  // Doglegs of two equal legs in the free world (nothing to clear): the first 2 m from the kept line (within
  // σ = 5 m: left out), the others 6 m. Three nodes become eight by splitting the longest edge (the first of
  // equals) five times: the nodes at 0, 1/8, ..., 6/8 of the length and the goal, the corner at 4/8.
  const std::vector<std::vector<Vec3>> ropes = {{Vec3(2, 10, 10), Vec3(19.5, 12, 10), Vec3(37, 10, 10)},
                                                {Vec3(2, 10, 10), Vec3(19.5, 16, 10), Vec3(37, 10, 10)},
                                                {Vec3(2, 10, 10), Vec3(19.5, 4, 10), Vec3(37, 10, 10)}};
  PlannerSettings settings;
  settings.seed_other_ropes = 2;
  settings.position_sigma = 5.0;
  std::vector<std::vector<double>> population = before;
  EXPECT_EQ(seedOtherRopes(l.evaluator, l.nodes, ropes, settings, 1.5, lower, upper, 1, population), 2);
  for (std::size_t k = 0; k < population.size(); ++k) {
    if (k == 10 || k == 9) continue;
    EXPECT_EQ(population[k], before[k]) << "individual " << k;
  }
  for (int r = 0; r < 2; ++r) {
    const std::vector<double>& z = population[static_cast<std::size_t>(10 - r)];
    const Vec3 corner = ropes[static_cast<std::size_t>(r + 1)][1];
    for (int i = 1; i <= layout.interiorPoints(); ++i) {
      const std::size_t b = layout.interiorIndex(i);
      // Interior control point i at arc fraction i / 8: on the first leg up to the corner (i = 4).
      const double f = static_cast<double>(i) / 8.0;
      const Vec3 expected = f <= 0.5 ? Vec3(Vec3(2, 10, 10) + 2.0 * f * (corner - Vec3(2, 10, 10)))
                                     : Vec3(corner + (2.0 * f - 1.0) * (Vec3(37, 10, 10) - corner));
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(z[b + a], expected[a], 1e-9) << "rope " << r << ", point " << i;
      EXPECT_EQ(z[b + 3], 1.5);
      EXPECT_EQ(z[b + 4], 1.0);
    }
  }

  // More nodes than control points: the ones on a straight stretch go first, the corner stays.
  {
    std::vector<Vec3> dense{Vec3(2, 10, 10)};
    for (int k = 1; k <= 4; ++k) dense.push_back(Vec3(2, 10, 10) + 0.2 * k * (Vec3(19.5, 16, 10) - Vec3(2, 10, 10)));
    dense.push_back(Vec3(19.5, 16, 10));
    for (int k = 1; k <= 3; ++k) dense.push_back(Vec3(19.5, 16, 10) + 0.25 * k * (Vec3(37, 10, 10) - Vec3(19.5, 16, 10)));
    dense.push_back(Vec3(37, 10, 10));  // 10 nodes, the corner the sixth
    population = before;
    EXPECT_EQ(seedOtherRopes(l.evaluator, l.nodes, {dense}, settings, 1.5, lower, upper, 0, population), 1);
    bool corner = false;
    for (int i = 1; i <= layout.interiorPoints(); ++i) {
      const std::size_t b = layout.interiorIndex(i);
      const Vec3 p(population[11][b], population[11][b + 1], population[11][b + 2]);
      corner = corner || (p - Vec3(19.5, 16, 10)).norm() < 1e-12;
      const double off_first = (p - Vec3(2, 10, 10)).cross(Vec3(17.5, 6, 0)).norm() / Vec3(17.5, 6, 0).norm();
      const double off_second = (p - Vec3(37, 10, 10)).cross(Vec3(17.5, -6, 0)).norm() / Vec3(17.5, -6, 0).norm();
      EXPECT_LT(std::min(off_first, off_second), 1e-9) << "point " << i << " is off the dogleg";
    }
    EXPECT_TRUE(corner);
  }

  // Nothing farther than σ = 7 m: none placed.
  settings.position_sigma = 7.0;
  population = before;
  EXPECT_EQ(seedOtherRopes(l.evaluator, l.nodes, ropes, settings, 1.5, lower, upper, 0, population), 0);
  EXPECT_EQ(population, before);
  settings.position_sigma = 5.0;
  // One rope at most, none, and never more than half the population with the warm start's.
  settings.seed_other_ropes = 1;
  population = before;
  EXPECT_EQ(seedOtherRopes(l.evaluator, l.nodes, ropes, settings, 1.5, lower, upper, 0, population), 1);
  EXPECT_NE(population[11], before[11]);
  EXPECT_EQ(population[10], before[10]);
  settings.seed_other_ropes = 0;
  population = before;
  EXPECT_EQ(seedOtherRopes(l.evaluator, l.nodes, ropes, settings, 1.5, lower, upper, 0, population), 0);
  EXPECT_EQ(population, before);
  settings.seed_other_ropes = 2;
  EXPECT_EQ(seedOtherRopes(l.evaluator, l.nodes, ropes, settings, 1.5, lower, upper, 5, population), 1);
  EXPECT_NE(population[6], before[6]);
  EXPECT_EQ(seedOtherRopes(l.evaluator, l.nodes, ropes, settings, 1.5, lower, upper, 6, population), 0);
}

TEST(SeedOtherRopes, EachRopeIsFollowedByItsClearanceLadder) {
  // The voxels [19, 20] x [17, 18] x [9, 11] 1 m beyond the far rope's corner (19.5, 16, 10); its other nodes
  // are more than 4.5 m from it, so the rungs at r + k (r = 0.5 m, step 1 m) move the corner alone.
  const Line l = line(8, 5.0, false, {Index3(19, 17, 9), Index3(19, 17, 10)});
  const auto& layout = l.evaluator.layout();
  const DistanceField& field = l.evaluator.definition().environment->field();
  const std::vector<double>& lower = l.evaluator.lowerBounds();
  const std::vector<double>& upper = l.evaluator.upperBounds();
  const std::vector<std::vector<double>> before = populationOf(l, 12, 0);
  const std::vector<Vec3> far = {Vec3(2, 10, 10), Vec3(19.5, 16, 10), Vec3(37, 10, 10)};
  PlannerSettings settings;
  settings.position_sigma = 5.0;
  ASSERT_EQ(settings.seed_other_rope_levels, 3);
  ASSERT_EQ(settings.seed_other_rope_step, 1.0);
  settings.seed_clearing_rounds = 0;  // the rope as it is, corner 1 m from the voxel
  std::vector<std::vector<double>> population = before;
  EXPECT_EQ(seedOtherRopes(l.evaluator, l.nodes, {far}, settings, 1.5, lower, upper, 0, population), 1);
  for (std::size_t k = 0; k < 8; ++k) EXPECT_EQ(population[k], before[k]) << "individual " << k;
  const auto pointOf = [&](const std::vector<double>& z, int i) {
    const std::size_t b = layout.interiorIndex(i);
    return Vec3(z[b], z[b + 1], z[b + 2]);
  };
  const int corner = 4;  // interior control point 4 is node 4 of 0 .. 7: the corner
  EXPECT_NEAR((pointOf(population[11], corner) - far[1]).norm(), 0.0, 1e-12);
  for (int rung = 1; rung <= 3; ++rung) {
    const std::vector<double>& z = population[static_cast<std::size_t>(11 - rung)];
    const Vec3 moved = pointOf(z, corner);
    // Pushed straight away from the voxel (the gradient is along −y here) to the rung's clearance.
    EXPECT_NEAR(field.distance(moved), 0.5 + rung, 0.05) << "rung " << rung;
    EXPECT_NEAR(moved.x(), 19.5, 1e-6);
    EXPECT_NEAR(moved.z(), 10.0, 1e-6);
    EXPECT_NEAR(moved.y(), 16.5 - rung, 1e-6);
    for (int i = 1; i <= layout.interiorPoints(); ++i) {
      const std::size_t b = layout.interiorIndex(i);
      if (i != corner) {
        for (int a = 0; a < 3; ++a) EXPECT_EQ(z[b + a], population[11][b + a]) << "rung " << rung << ", point " << i;
      }
      EXPECT_EQ(z[b + 3], 1.5);
      EXPECT_EQ(z[b + 4], 1.0);
    }
  }
  // A rung that moves nothing is skipped: at step 0.25 the rungs at 0.75 and 1 m leave the corner (1 m) as it is.
  settings.seed_other_rope_step = 0.25;
  population = before;
  EXPECT_EQ(seedOtherRopes(l.evaluator, l.nodes, {far}, settings, 1.5, lower, upper, 0, population), 1);
  EXPECT_NEAR(field.distance(pointOf(population[10], corner)), 1.25, 0.05);
  EXPECT_EQ(population[9], before[9]);
  settings.seed_other_rope_step = 1.0;
  // No ladder; and the half-population cap counts the rungs: 6 slots, the warm start's 4 leave 2.
  settings.seed_other_rope_levels = 0;
  population = before;
  EXPECT_EQ(seedOtherRopes(l.evaluator, l.nodes, {far}, settings, 1.5, lower, upper, 0, population), 1);
  EXPECT_EQ(population[10], before[10]);
  settings.seed_other_rope_levels = 3;
  population = before;
  EXPECT_EQ(seedOtherRopes(l.evaluator, l.nodes, {far}, settings, 1.5, lower, upper, 4, population), 1);
  EXPECT_NE(population[7], before[7]);
  EXPECT_NE(population[6], before[6]);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(population[k], before[k]) << "individual " << k;
  for (std::size_t k = 8; k < 12; ++k) EXPECT_EQ(population[k], before[k]) << "individual " << k;
}

TEST(SeedOtherRopes, BadSeedingSettingsAreRefusedByThePlanner) {
  PlannerSettings settings;
  settings.seed_other_ropes = -1;
  test::expectRefused(settings, "planner.seed_other_ropes");
  settings = PlannerSettings{};
  settings.seed_other_rope_levels = -1;
  test::expectRefused(settings, "planner.seed_other_rope_levels");
  for (double step : {0.0, -1.0, std::nan("")}) {
    settings = PlannerSettings{};
    settings.seed_other_rope_step = step;
    test::expectRefused(settings, "planner.seed_other_rope_step");
  }
  for (double spacing : {-1.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    settings = PlannerSettings{};
    settings.lattice_spacing = spacing;
    test::expectRefused(settings, "planner.lattice_spacing");
  }
}

}  // namespace
}  // namespace arena
