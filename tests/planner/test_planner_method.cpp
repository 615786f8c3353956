// The planning methods (planner.method): `paper` resolves to the paper's method with every addition off, its
// Gaussian filter draws with the paper's spread, its rope is RRT-Rope as published, and the scenario key reads
// both names and refuses others by name.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/environment/environment.hpp"
#include "arena/init/rope_shortcut.hpp"
#include "arena/io/scenario_io.hpp"
#include "arena/objectives/trajectory_evaluator.hpp"
#include "arena/planner/planner.hpp"
#include "support/error_of.hpp"

namespace arena {
namespace {

TEST(PlannerMethod, NamesRoundTripAndOthersAreRefusedByName) {
  for (PlannerMethod m : {PlannerMethod::arena, PlannerMethod::paper})
    EXPECT_EQ(parsePlannerMethod(plannerMethodName(m)), m);
  EXPECT_EQ(plannerMethodName(PlannerMethod::paper), "paper");
  EXPECT_EQ(test::errorOf([] { parsePlannerMethod("published"); }),
            "planner.method = 'published': expected arena or paper");
}

TEST(ResolvedSettings, ArenaIsTheSettingsAsGiven) {
  PlannerSettings given;
  given.seed_speed_levels = 3;
  given.rrt_attempts = 5;
  const PlannerSettings r = resolvedSettings(given);
  EXPECT_EQ(r.method, PlannerMethod::arena);
  EXPECT_EQ(r.seed_speed_levels, 3);
  EXPECT_EQ(r.rrt_attempts, 5);
  EXPECT_EQ(r.rope_candidates, 2);
  EXPECT_EQ(r.lattice_spacing, 1.5);
  EXPECT_EQ(r.rope, RopeVariant::arena);
  EXPECT_EQ(r.seed_clearing_rounds, 8);
  EXPECT_EQ(r.seed_other_ropes, 1);
  EXPECT_EQ(r.seed_other_rope_levels, 3);
  EXPECT_EQ(r.refinement_offspring, 4);
  EXPECT_EQ(r.constraint_handling, ConstraintHandling::constrained_domination);
}

TEST(ResolvedSettings, PaperHasEveryAdditionOffAndKeepsTheTableIValues) {
  PlannerSettings given;
  given.method = PlannerMethod::paper;
  given.node_spacing = 2.0;  // the benchmarks' δ_rope: a hyperparameter, not an addition
  given.generations = 2500;
  given.population = 200;
  given.position_sigma = std::sqrt(15.0);
  given.seed = 7;
  const PlannerSettings r = resolvedSettings(given);
  EXPECT_EQ(r.method, PlannerMethod::paper);
  // Seeding: one RRT-Connect run, roped as published, no lattice candidate, no clearing, one class.
  EXPECT_EQ(r.rrt_attempts, 1);
  EXPECT_EQ(r.rope_candidates, 1);
  EXPECT_EQ(r.lattice_spacing, 0.0);
  EXPECT_EQ(r.rope, RopeVariant::published);
  EXPECT_EQ(r.seed_clearing_rounds, 0);
  EXPECT_EQ(r.seed_other_ropes, 0);
  EXPECT_EQ(r.seed_other_rope_levels, 0);
  // Population: no speed ladder, neither in it nor immigrating.
  EXPECT_EQ(r.seed_speed_levels, 0);
  EXPECT_EQ(r.seed_speed_generation, 0);
  // NSGA-II: no extreme refinement, the authors' death penalty.
  EXPECT_EQ(r.refinement_offspring, 0);
  EXPECT_EQ(r.constraint_handling, ConstraintHandling::death_penalty);
  // Kept: Table I, the spread, the operators (pagmo's defaults), the seed.
  EXPECT_EQ(r.degree, 3);
  EXPECT_EQ(r.node_spacing, 2.0);
  EXPECT_EQ(r.generations, 2500);
  EXPECT_EQ(r.population, 200);
  EXPECT_EQ(r.samples, 50);
  EXPECT_EQ(r.position_sigma, std::sqrt(15.0));
  EXPECT_EQ(r.crossover_probability, 0.95);
  EXPECT_EQ(r.crossover_distribution, 10.0);
  EXPECT_EQ(r.mutation_probability, 0.01);
  EXPECT_EQ(r.mutation_distribution, 50.0);
  EXPECT_EQ(r.optimizer, Optimizer::nsga2);
  EXPECT_EQ(r.seed, 7u);
  // What the engine gets from it.
  const Nsga2Settings ns = nsga2Settings(r);
  EXPECT_EQ(ns.constraint_handling, ConstraintHandling::death_penalty);
  EXPECT_EQ(ns.refinement_offspring, 0);
  const RopeSettings rope = ropeSettings(r);
  EXPECT_EQ(rope.rrt_attempts, 1);
  EXPECT_EQ(rope.rope_candidates, 1);
  EXPECT_EQ(rope.lattice_spacing, 0.0);
  EXPECT_EQ(rope.rope, RopeVariant::published);
  EXPECT_EQ(resolvedSettings(r).rope, RopeVariant::published);  // resolving twice changes nothing
}

// The paper's Gaussian filter (Sec. IV-B-1): every Gaussian individual is the rope individual plus N(0, σ²) on
// each interior position coordinate and speed, weights 1. A 240 m world with the nodes in its middle keeps
// positions 8 σ from the bounds, so that clipping does not touch the position draws.
struct GaussianCase {
  std::vector<Vec3> nodes;
  TrajectoryEvaluator evaluator;
};
GaussianCase gaussianCase(double max_speed) {
  std::vector<Vec3> nodes;
  for (int i = 0; i < 8; ++i) nodes.emplace_back(100.0 + 5.0 * i, 120.0, 120.0);
  TrajectoryProblemDefinition def;
  VoxelMap map;  // 4 m voxels, one far from the nodes so that the map is not empty
  map.resolution = 4.0;
  map.occupied = {Index3(59, 59, 0)};
  EnvironmentSettings es;
  es.bounds = {Vec3(0, 0, 0), Vec3(240, 240, 240)};
  es.field_resolution = 4.0;
  es.field_max_distance = 12.0;
  def.environment = std::make_shared<const Environment>(map, es);
  def.start = {nodes.front(), 0.0};
  def.goal = {nodes.back(), 0.0};
  def.interior_points = static_cast<int>(nodes.size()) - 2;
  def.limits.max_speed = max_speed;
  def.energy.quadric = QuadricPowerModel::fromAxisPowers({3102, 3000, 3102, 3102, 3475, 3080});
  return {nodes, TrajectoryEvaluator(def)};
}

TEST(PaperGaussianFilter, PositionsDrawWithTheStatedVarianceUnderEitherReading) {
  const GaussianCase c = gaussianCase(2.0);
  const auto& layout = c.evaluator.layout();
  for (const double sigma : {15.0, std::sqrt(15.0)}) {  // σ = 15 m (paper), σ² = 15 m² (the other reading)
    PlannerSettings settings;
    settings.method = PlannerMethod::paper;
    settings.population = 2000;
    settings.position_sigma = sigma;
    settings.seed = 11;
    const auto population = initialPopulation(c.evaluator, c.nodes, resolvedSettings(settings), 1.0);
    ASSERT_EQ(population.size(), 2000u);
    // n = 1999 individuals x 6 interior points x 3 coordinates, deviations from the rope individual.
    double sum = 0.0, squares = 0.0;
    int n = 0;
    for (std::size_t k = 1; k < population.size(); ++k) {
      for (int i = 1; i <= layout.interiorPoints(); ++i) {
        const std::size_t b = layout.interiorIndex(i);
        for (int a = 0; a < 3; ++a) {
          const double d = population[k][b + a] - population[0][b + a];
          sum += d;
          squares += d * d;
          ++n;
        }
        EXPECT_EQ(population[k][b + 4], 1.0);  // weights stay 1
      }
      EXPECT_EQ(population[k][layout.startWeightIndex()], 1.0);
      EXPECT_EQ(population[k][layout.goalWeightIndex()], 1.0);
    }
    ASSERT_EQ(n, 1999 * 6 * 3);
    const double mean = sum / n;
    const double variance = (squares - n * mean * mean) / (n - 1);
    // Four standard errors: σ/√n for the mean, σ² sqrt(2 / (n - 1)) for the variance of normal draws.
    EXPECT_NEAR(mean, 0.0, 4.0 * sigma / std::sqrt(n)) << "sigma " << sigma;
    EXPECT_NEAR(variance, sigma * sigma, 4.0 * sigma * sigma * std::sqrt(2.0 / (n - 1))) << "sigma " << sigma;
  }
}

TEST(PaperGaussianFilter, SpeedsDrawWithHalfTheSpeedLimitAsSigma) {
  // v_max 8 m/s: σ = v_max / 2 = 4 m/s (the paper's reading); the other, σ² = v_max / 2, would be 2 m/s. The
  // bounds [min_speed, v_max] clip draws beyond about one σ of the rope individual's 4 m/s, so the test counts
  // the deviations within σ / 2, which clipping does not move: a fraction erf(1 / (2 √2)) = 0.3829 of normal
  // draws (0.6827 if σ were 2 m/s).
  const GaussianCase c = gaussianCase(8.0);
  const auto& layout = c.evaluator.layout();
  PlannerSettings settings;
  settings.method = PlannerMethod::paper;
  settings.population = 2000;
  settings.seed = 12;
  const auto population = initialPopulation(c.evaluator, c.nodes, resolvedSettings(settings), 4.0);
  int n = 0, central = 0;
  for (std::size_t k = 1; k < population.size(); ++k)
    for (int i = 1; i <= layout.interiorPoints(); ++i) {
      const double d = population[k][layout.interiorIndex(i) + 3] - 4.0;
      central += std::abs(d) < 2.0;
      ++n;
    }
  const double p = std::erf(0.5 / std::sqrt(2.0));
  EXPECT_NEAR(p, 0.3829, 1e-4);
  // Four binomial standard errors.
  EXPECT_NEAR(static_cast<double>(central) / n, p, 4.0 * std::sqrt(p * (1 - p) / n));
}

// Free unless the segment comes closer than `radius` to `center`.
struct Sphere {
  Vec3 center;
  double radius;
  bool operator()(const Vec3& a, const Vec3& b) const {
    const Vec3 ab = b - a;
    const double t = std::clamp((center - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
    return (a + t * ab - center).norm() >= radius;
  }
};

double lengthOf(const std::vector<Vec3>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

TEST(PublishedRope, FreeSpaceGivesTheSameEquidistantNodesAsArenas) {
  const auto free = [](const Vec3&, const Vec3&) { return true; };
  const std::vector<Vec3> path{{0, 0, 0}, {10, 7, 0}, {23, 0, 0}};
  const auto published = ropeShortcut(path, 5.0, free, RopeVariant::published);
  EXPECT_EQ(published, ropeShortcut(path, 5.0, free, RopeVariant::arena));
  ASSERT_EQ(published.size(), 6u);  // 23 m in ceil(23 / 5) = 5 edges of 4.6 m
  for (std::size_t i = 1; i < published.size(); ++i) EXPECT_NEAR((published[i] - published[i - 1]).norm(), 4.6, 1e-12);
}

TEST(PublishedRope, StallsAroundABallWhereArenasRefinementPullsItTaut) {
  // Around a ball of radius 8 m from (-12, 0, 0) to (12, 0, 0), the shortest path is two tangents and an arc:
  // 2 sqrt(80) + 8 (π - 2 acos(2/3)) = 29.565 m. RRT-Rope's passes move nodes only to other nodes of the path
  // subdivided every δ, so the published rope stays about δ off the taut path at the bends; arena's refinement
  // levels bring it within 3 %.
  const Sphere ball{{0, 0, 0}, 8.0};
  const Vec3 a(-12, 0, 0), b(12, 0, 0);
  const double shortest = 2.0 * std::sqrt(80.0) + 8.0 * (M_PI - 2.0 * std::acos(2.0 / 3.0));
  const std::vector<Vec3> detour{a, {-12, 0, 14}, {12, 0, 14}, b};
  const auto published = ropeShortcut(detour, 5.0, ball, RopeVariant::published);
  const auto arena = ropeShortcut(detour, 5.0, ball, RopeVariant::arena);
  EXPECT_EQ(published.front(), a);
  EXPECT_EQ(published.back(), b);
  std::printf("[ figure   ] ball: delta 5 m, published rope %.3f m, arena's %.3f m, shortest %.3f m\n",
              lengthOf(published), lengthOf(arena), shortest);
  EXPECT_LE(lengthOf(arena), 1.03 * shortest);
  EXPECT_GT(lengthOf(published), 1.03 * shortest);
  EXPECT_LT(lengthOf(published), lengthOf(detour));
  // Equidistant: every edge at most δ.
  for (std::size_t i = 1; i < published.size(); ++i) EXPECT_LE((published[i] - published[i - 1]).norm(), 5.0 + 1e-9);
}

TEST(ScenarioKey, PlannerMethodReadsBothNamesAndRefusesOthersByName) {
  const std::string head =
      "map: {file: map.bt}\nstart: {position: [1, 1, 1], speed: 0}\ngoal: {position: [5, 5, 5], speed: 0}\n";
  EXPECT_EQ(parseScenario(head, "s.yaml").planner.method, PlannerMethod::arena);
  EXPECT_EQ(parseScenario(head + "planner: {method: paper}\n", "s.yaml").planner.method, PlannerMethod::paper);
  EXPECT_EQ(parseScenario(head + "planner: {method: arena}\n", "s.yaml").planner.method, PlannerMethod::arena);
  EXPECT_EQ(test::errorOf([&] { parseScenario(head + "planner: {method: pagmo}\n", "s.yaml"); }),
            "s.yaml: planner.method = 'pagmo': expected arena or paper");
}

}  // namespace
}  // namespace arena
