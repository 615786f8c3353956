// The pagmo bridge: hypervolume against hand-worked values and an independent 2-D sweep, runPagmo for each
// supported algorithm and against pagmo's own nsga2 run directly, pagmo's refusals turned into InvalidInput, and
// the death penalty at the edge.

#include "arena/optimize/pagmo_bridge.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>
#include <pagmo/types.hpp>

#include "arena/core/error.hpp"
#include "support/test_problems.hpp"

namespace {

using arena::hypervolume;
using arena::InvalidInput;
using arena::PagmoSettings;
using arena::runPagmo;
namespace t = arena::testing;

void expectInvalid(const std::function<void()>& call, const std::string& part) {
  try {
    call();
    ADD_FAILURE() << "no InvalidInput containing " << part;
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(Hypervolume, HandWorkedValues) {
  // Two boxes [1,3]x[2,3] and [2,3]x[1,3] of area 2 overlapping on [2,3]^2: 3.
  EXPECT_DOUBLE_EQ(hypervolume({{1, 2}, {2, 1}}, {3, 3}), 3.0);
  // Points not strictly better than the reference in every objective, and non-finite ones, are ignored.
  EXPECT_DOUBLE_EQ(hypervolume({{1, 2}, {2, 1}, {3, 0}, {4, 4}, {0, 3}, {NAN, 0}, {-INFINITY, 0}}, {3, 3}), 3.0);
  // 3-D: boxes 2*2*1 and 1*1*2 overlapping on [1,2]^3: 5.
  EXPECT_DOUBLE_EQ(hypervolume({{0, 0, 1}, {1, 1, 0}}, {2, 2, 2}), 5.0);
  EXPECT_DOUBLE_EQ(hypervolume({{0, 0, 0}}, {1, 2, 3}), 6.0);
  EXPECT_DOUBLE_EQ(hypervolume({{0.5}, {0.2}, {1.5}}, {1.0}), 0.8);
  EXPECT_EQ(hypervolume({}, {1, 1}), 0.0);
  EXPECT_EQ(hypervolume({{2, 2}}, {1, 1}), 0.0);
}

TEST(Hypervolume, MatchesAnIndependentTwoDimensionalSweep) {
  std::mt19937_64 random(8);
  std::uniform_real_distribution<double> value(0.0, 1.2);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<std::vector<double>> points;
    std::vector<std::pair<double, double>> pairs;
    for (int k = 0; k < 1 + trial; ++k) {
      const double a = value(random), b = value(random);
      points.push_back({a, b});
      pairs.emplace_back(a, b);
    }
    EXPECT_NEAR(hypervolume(points, {1.1, 1.1}), t::hypervolume2d(pairs, {1.1, 1.1}), 1e-12) << trial;
  }
}

TEST(Hypervolume, BadInput) {
  expectInvalid([] { hypervolume({{1, 2}, {1, 2, 3}}, {3, 3}); }, "points[1] size");
  expectInvalid([] { hypervolume({{1, 2}}, {3, NAN}); }, "reference[1]");
  expectInvalid([] { hypervolume({{1, 2}}, {}); }, "reference size");
}

TEST(RunPagmo, EveryAlgorithmImprovesZdt1AndReportsTrueObjectives) {
  const t::Zdt zdt(1, 10);
  PagmoSettings start;
  start.population = 20;
  start.generations = 0;
  std::vector<std::vector<double>> front;
  const auto initial = runPagmo(zdt, {}, start);
  for (const auto& i : initial.population) front.push_back(i.objectives);
  const double initial_volume = hypervolume(front, {1.1, 6.0});
  for (const std::string algorithm : {"nsga2", "moead", "nspso", "maco"}) {
    PagmoSettings settings;
    settings.algorithm = algorithm;
    settings.population = 20;
    settings.generations = 60;
    settings.seed = 4;
    const auto result = runPagmo(zdt, {}, settings);
    ASSERT_EQ(result.population.size(), 20u) << algorithm;
    EXPECT_EQ(result.evaluations, 20u * 61u) << algorithm;
    std::vector<std::vector<double>> points;
    for (const auto& individual : result.population) {
      std::vector<double> f(2);
      EXPECT_EQ(zdt.evaluate(individual.x.data(), f.data()), individual.violation);
      EXPECT_EQ(f, individual.objectives);
      for (double v : individual.x) EXPECT_TRUE(v >= 0.0 && v <= 1.0);
      points.push_back(individual.objectives);
    }
    EXPECT_GT(hypervolume(points, {1.1, 6.0}), initial_volume + 0.5) << algorithm;
  }
}

/// ZDT1 with 4 variables as a pagmo problem of its own: the oracle of the bridge's runs.
struct PagmoZdt1 {
  t::Zdt zdt{1, 4};
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    pagmo::vector_double f(2);
    zdt.evaluate(x.data(), f.data());
    return f;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {zdt.lowerBounds(), zdt.upperBounds()};
  }
  pagmo::vector_double::size_type get_nobj() const { return 2; }
};

TEST(RunPagmo, SameRunAsPagmosOwnNsga2AndInitialIndividualsAreUsed) {
  const t::Zdt zdt(1, 4);
  PagmoSettings settings;
  settings.population = 8;
  settings.generations = 0;
  const auto seeded = runPagmo(zdt, {{0.5, 2.0, 0.0, 0.25}}, settings);
  EXPECT_EQ(seeded.population[0].x, (std::vector<double>{0.5, 1.0, 0.0, 0.25}));  // clipped
  // A whole population given (no random individuals): the bridge's run is pagmo's nsga2 run directly from it
  // with the same operators and seed (below 2^32, pagmo's seed as it is).
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<double>> initial(8, std::vector<double>(4));
  for (auto& x : initial)
    for (double& v : x) v = unit(random);
  settings.generations = 20;
  settings.seed = 12345;
  const auto bridged = runPagmo(zdt, initial, settings);
  pagmo::population direct(pagmo::problem(PagmoZdt1{}), 0u, 12345u);
  for (const auto& x : initial) direct.push_back(x);
  direct = pagmo::algorithm(pagmo::nsga2(20u, 0.95, 10.0, 0.01, 50.0, 12345u)).evolve(direct);
  ASSERT_EQ(bridged.population.size(), 8u);
  ASSERT_EQ(direct.get_x().size(), 8u);
  for (std::size_t k = 0; k < 8; ++k) {
    EXPECT_EQ(bridged.population[k].x, direct.get_x()[k]) << k;
    EXPECT_EQ(bridged.population[k].objectives, direct.get_f()[k]) << k;
  }
  EXPECT_EQ(bridged.evaluations, direct.get_problem().get_fevals());
  std::size_t bred = 0;  // final individuals that are none of the initial ones: the run evolved them
  for (const auto& individual : bridged.population)
    bred += std::find(initial.begin(), initial.end(), individual.x) == initial.end();
  EXPECT_GT(bred, 0u);
}

TEST(RunPagmo, DeathPenaltyAtTheEdgeKeepsTrueObjectivesInTheResult) {
  // pagmo's nsga2 sees an infeasible TNK point as (max, max); the result carries TNK's objectives and
  // violation. From a random start nearly all of the final population is feasible.
  const t::Tnk tnk;
  for (const std::string algorithm : {"nsga2", "maco"}) {
    PagmoSettings settings;
    settings.algorithm = algorithm;
    settings.population = 40;
    settings.generations = 60;
    const auto result = runPagmo(tnk, {}, settings);
    std::size_t feasible = 0;
    for (const auto& individual : result.population) {
      EXPECT_EQ(individual.objectives, individual.x);  // TNK: f = x, never the penalty
      feasible += individual.feasible();
    }
    EXPECT_GE(feasible, 30u) << algorithm;
  }
}

TEST(RunPagmo, RefusalsBecomeInvalidInputWithPagmosReason) {
  const t::Zdt zdt(1, 4);
  PagmoSettings settings;
  settings.population = 10;
  settings.generations = 5;
  expectInvalid([&] { runPagmo(zdt, {}, settings); }, "population size must be a multiple of 4");
  settings.population = 12;
  settings.crossover_probability = 1.0;
  expectInvalid([&] { runPagmo(zdt, {}, settings); }, "crossover probability");
  settings.crossover_probability = 0.95;
  settings.algorithm = "simplex";
  expectInvalid([&] { runPagmo(zdt, {}, settings); }, "algorithm = \"simplex\"");
  settings.algorithm = "moead";
  settings.population = 2;  // neighbourhood of 2 needs at least 3 individuals
  expectInvalid([&] { runPagmo(zdt, {}, settings); }, "neighbourhood");
  settings.population = 12;
  settings.generations = -1;
  expectInvalid([&] { runPagmo(zdt, {}, settings); }, "generations");
  settings.generations = 1;
  expectInvalid([&] { runPagmo(zdt, {{0.5}}, settings); }, "initial[0] size");
}

}  // namespace
