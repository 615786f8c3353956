// runNsga2, nonDominatedRanks and paretoFront: settings validation, the same run on any number of threads (another
// for another seed), observer and deadline, brute-force oracles for the sorting, and constrained problems with
// known fronts.

#include "arena/optimize/nsga2.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "arena/core/error.hpp"
#include "arena/optimize/pagmo_bridge.hpp"
#include "support/test_problems.hpp"

// Counts every allocation of this test executable, to check that a generation allocates nothing.
namespace {
std::atomic<std::size_t> g_allocations{0};
}
// (GCC, inlining these into the standard allocator, takes the malloc/free pair for a new/free mismatch.)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
__attribute__((noinline)) void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
__attribute__((noinline)) void operator delete(void* p) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace {

using arena::ConstraintHandling;
using arena::Individual;
using arena::InvalidInput;
using arena::Nsga2Settings;
using arena::runNsga2;
namespace t = arena::testing;

/// Expects runNsga2 to throw InvalidInput whose message contains `field`.
void expectInvalid(const arena::MultiObjectiveProblem& problem, const Nsga2Settings& settings,
                   const std::string& field, const std::vector<std::vector<double>>& initial = {}) {
  try {
    runNsga2(problem, initial, settings);
    ADD_FAILURE() << "no InvalidInput for " << field;
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

Nsga2Settings small(int population = 20, int generations = 30, std::uint64_t seed = 1) {
  Nsga2Settings settings;
  settings.population = population;
  settings.generations = generations;
  settings.seed = seed;
  return settings;
}

double frontHypervolume(const std::vector<Individual>& population, const std::vector<double>& reference) {
  std::vector<std::vector<double>> points;
  for (const std::size_t i : arena::paretoFront(population)) points.push_back(population[i].objectives);
  return arena::hypervolume(points, reference);
}

std::size_t feasibleCount(const std::vector<Individual>& population) {
  return static_cast<std::size_t>(
      std::count_if(population.begin(), population.end(), [](const Individual& i) { return i.feasible(); }));
}

// ---------------------------------------------------------------------------------------------------------
// Settings

TEST(Nsga2Settings, PopulationFollowsPagmosRule) {
  const t::Zdt zdt(1, 5);
  for (const int population : {-4, 0, 1, 4, 6, 10, 41}) expectInvalid(zdt, small(population, 1), "population");
  for (const int population : {8, 12, 40}) EXPECT_NO_THROW(runNsga2(zdt, {}, small(population, 1)));
}

TEST(Nsga2Settings, OperatorParametersInPagmosRanges) {
  const t::Zdt zdt(1, 5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto with = [](std::function<void(Nsga2Settings&)> change) {
    Nsga2Settings s = small(8, 1);
    change(s);
    return s;
  };
  for (const double v : {-0.1, 1.0, nan}) expectInvalid(zdt, with([&](auto& s) { s.crossover_probability = v; }), "crossover_probability");
  for (const double v : {0.5, 100.5, nan}) expectInvalid(zdt, with([&](auto& s) { s.crossover_distribution = v; }), "crossover_distribution");
  for (const double v : {-0.01, 1.01, nan}) expectInvalid(zdt, with([&](auto& s) { s.mutation_probability = v; }), "mutation_probability");
  for (const double v : {0.99, 101.0, nan}) expectInvalid(zdt, with([&](auto& s) { s.mutation_distribution = v; }), "mutation_distribution");
  expectInvalid(zdt, with([](auto& s) { s.generations = -1; }), "generations");
  expectInvalid(zdt, with([](auto& s) { s.threads = 0; }), "threads");
  for (const double v : {-1.0, nan}) expectInvalid(zdt, with([&](auto& s) { s.time_limit_s = v; }), "time_limit_s");
  // The accepted extremes.
  EXPECT_NO_THROW(runNsga2(zdt, {}, with([](auto& s) {
    s.crossover_probability = 0.0;
    s.crossover_distribution = 1.0;
    s.mutation_probability = 1.0;
    s.mutation_distribution = 100.0;
  })));
}

TEST(Nsga2Settings, InitialIndividualsAndProblemAreChecked) {
  const t::Zdt zdt(1, 3);
  expectInvalid(zdt, small(8, 1), "initial size", std::vector<std::vector<double>>(9, {0.5, 0.5, 0.5}));
  expectInvalid(zdt, small(8, 1), "initial[1] size", {{0.5, 0.5, 0.5}, {0.5, 0.5}});
  expectInvalid(zdt, small(8, 1), "initial[0][2]", {{0.5, 0.5, std::nan("")}});

  struct BadBounds : t::Zdt {
    BadBounds(std::vector<double> lower, std::vector<double> upper) : t::Zdt(1, 3) {
      lower_ = std::move(lower);
      upper_ = std::move(upper);
    }
  };
  expectInvalid(BadBounds({0, 1, 0}, {1, 0.5, 1}), small(8, 1), "problem bounds[1]");
  expectInvalid(BadBounds({0, 0, -INFINITY}, {1, 1, 1}), small(8, 1), "problem bounds[2]");
  expectInvalid(BadBounds({0, 0}, {1, 1, 1}), small(8, 1), "upperBounds size");  // dimension() is 2
}

// ---------------------------------------------------------------------------------------------------------
// Behaviour

TEST(Nsga2, ThreadsDoNotChangeARunAndTheSeedDoes) {
  const t::Tnk tnk;
  const auto a = runNsga2(tnk, {}, small(20, 40, 7));
  Nsga2Settings threaded = small(20, 40, 7);
  threaded.threads = 3;
  const auto c = runNsga2(tnk, {}, threaded);
  const auto d = runNsga2(tnk, {}, small(20, 40, 8));
  ASSERT_EQ(a.population.size(), 20u);
  ASSERT_EQ(c.population.size(), 20u);
  for (std::size_t k = 0; k < a.population.size(); ++k) {
    EXPECT_EQ(a.population[k].x, c.population[k].x);
    EXPECT_EQ(a.population[k].objectives, c.population[k].objectives);
    EXPECT_EQ(a.population[k].violation, c.population[k].violation);
    // TNK's objectives are its variables: what the engine recorded is the problem's value of x.
    EXPECT_EQ(a.population[k].objectives, a.population[k].x);
  }
  EXPECT_EQ(a.evaluations, 20u * 41u);
  EXPECT_EQ(c.evaluations, a.evaluations);
  EXPECT_EQ(a.generations_run, 40);
  bool differs = false;
  for (std::size_t k = 0; k < a.population.size(); ++k) differs |= a.population[k].x != d.population[k].x;
  EXPECT_TRUE(differs);
}

TEST(Nsga2, ManyShortGenerationsOnManyThreadsMatchOneThread) {
  // The evaluation pool's hand-over (spin, then sleep) run thousands of times: any lost or duplicated batch
  // would change the result or hang.
  const t::Zdt zdt(2, 6);
  const auto one = runNsga2(zdt, {}, small(8, 600, 3));
  for (const int threads : {2, 5}) {  // 5 > cores: no spinning, a sleep and a wake-up per batch
    Nsga2Settings settings = small(8, 600, 3);
    settings.threads = threads;
    const auto many = runNsga2(zdt, {}, settings);
    ASSERT_EQ(many.evaluations, one.evaluations);
    for (std::size_t k = 0; k < one.population.size(); ++k)
      EXPECT_EQ(many.population[k].x, one.population[k].x) << threads << " threads";
  }
}

TEST(Nsga2, ObserverSeesEveryGenerationAndCanStop) {
  const t::Zdt zdt(1, 5);
  std::vector<int> seen;
  const auto result = runNsga2(zdt, {}, small(12, 10), [&](int generation, const std::vector<Individual>& pop) {
    seen.push_back(generation);
    EXPECT_EQ(pop.size(), 12u);
    return generation < 3;
  });
  EXPECT_EQ(seen, (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(result.stopped_by_observer);
  EXPECT_FALSE(result.deadline_reached);
  EXPECT_EQ(result.generations_run, 3);
  EXPECT_EQ(result.evaluations, 12u * 4u);

  Nsga2Settings sparse = small(12, 10);
  sparse.observer_every = 3;
  seen.clear();
  runNsga2(zdt, {}, sparse, [&](int generation, const std::vector<Individual>&) {
    seen.push_back(generation);
    return true;
  });
  EXPECT_EQ(seen, (std::vector<int>{3, 6, 9, 10}));
  sparse.observer_every = 0;
  expectInvalid(zdt, sparse, "observer_every");
}

TEST(Nsga2, ImmigrantsReplaceOffspringOnceAndCompeteInTheSelection) {
  // ZDT1 (n = 5) without crossover or mutation: offspring are copies of parents, so nothing new appears except
  // the immigrants. Immigrants at generation 4: the front's two ends (x1 = 0 and x1 = 1, the rest 0; g = 1),
  // which no point dominates and which selection keeps (infinite crowding). The first is given as x1 = -1 and
  // must arrive clipped to the bounds.
  const t::Zdt zdt(1, 5);
  Nsga2Settings settings = small(12, 8);
  settings.crossover_probability = 0.0;
  settings.mutation_probability = 0.0;
  settings.immigration_generation = 4;
  int calls = 0;
  settings.immigration = [&](const std::vector<Individual>& population) {
    ++calls;
    EXPECT_EQ(population.size(), 12u);
    for (const auto& individual : population) EXPECT_EQ(individual.x.size(), 5u);
    return std::vector<std::vector<double>>{{-1, 0, 0, 0, 0}, {1, 0, 0, 0, 0}};
  };
  const std::vector<double> left{0, 0, 0, 0, 0}, right{1, 0, 0, 0, 0};
  std::vector<int> with_both;
  runNsga2(zdt, {}, settings, [&](int generation, const std::vector<Individual>& population) {
    const auto has = [&](const std::vector<double>& x) {
      return std::any_of(population.begin(), population.end(), [&](const Individual& i) { return i.x == x; });
    };
    if (has(left) && has(right)) with_both.push_back(generation);
    for (const auto& individual : population)
      if (individual.x == left) {
        EXPECT_DOUBLE_EQ(individual.objectives[0], 0.0);
        EXPECT_DOUBLE_EQ(individual.objectives[1], 1.0);
      }
    return true;
  });
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(with_both, (std::vector<int>{4, 5, 6, 7, 8}));

  // Past the last generation, or without a function: never called; a negative generation is refused.
  calls = 0;
  settings.immigration_generation = 9;
  runNsga2(zdt, {}, settings);
  EXPECT_EQ(calls, 0);
  settings.immigration_generation = -1;
  expectInvalid(zdt, settings, "immigration_generation");
  settings.immigration_generation = 2;
  settings.immigration = [](const std::vector<Individual>&) { return std::vector<std::vector<double>>{{0.5}}; };
  expectInvalid(zdt, settings, "immigrant[0] size");
}

TEST(Nsga2, GenerationsAllocateNothing) {
  // Every buffer is allocated before the first generation: between the observer's calls for generations 2
  // and 60 the allocation count does not move (one thread and a pool of three; the second with refinement).
  const t::Tnk tnk;
  for (const int threads : {1, 3}) {
    Nsga2Settings settings = small(40, 60);
    settings.threads = threads;
    settings.refinement_offspring = threads == 3 ? 4 : 0;
    std::size_t at_2 = 0, at_60 = 0;
    runNsga2(tnk, {}, settings, [&](int generation, const std::vector<Individual>&) {
      if (generation == 2) at_2 = g_allocations.load();
      if (generation == 60) at_60 = g_allocations.load();
      return true;
    });
    EXPECT_GT(at_2, 0u);
    EXPECT_EQ(at_60, at_2) << threads << " threads";
  }
}

TEST(Nsga2, DeadlineIsCheckedBetweenGenerations) {
  const t::Zdt zdt(1, 5);
  Nsga2Settings settings = small(12, 1000);
  settings.time_limit_s = 1e-12;  // already over once the initial population is evaluated
  const auto result = runNsga2(zdt, {}, settings);
  EXPECT_TRUE(result.deadline_reached);
  EXPECT_EQ(result.generations_run, 0);
  EXPECT_EQ(result.evaluations, 12u);
  EXPECT_EQ(result.population.size(), 12u);
}

TEST(Nsga2, ZeroGenerationsReturnsTheClippedInitialPopulation) {
  const t::Zdt zdt(1, 3);
  const auto result = runNsga2(zdt, {{0.5, -3.0, 2.0}, {0.25, 0.5, 0.75}}, small(8, 0));
  ASSERT_EQ(result.population.size(), 8u);
  // The first front comes first in the population, but the seeds are among the individuals.
  auto has = [&](const std::vector<double>& x) {
    return std::any_of(result.population.begin(), result.population.end(),
                       [&](const Individual& i) { return i.x == x; });
  };
  EXPECT_TRUE(has({0.5, 0.0, 1.0}));
  EXPECT_TRUE(has({0.25, 0.5, 0.75}));
  for (const auto& individual : result.population) {
    for (double v : individual.x) EXPECT_TRUE(v >= 0.0 && v <= 1.0);
    std::vector<double> f(2);
    zdt.evaluate(individual.x.data(), f.data());
    EXPECT_EQ(f, individual.objectives);
  }
}

TEST(Nsga2, WithoutCrossoverAndMutationOnlyInitialIndividualsSurvive) {
  const t::Zdt zdt(1, 4);
  Nsga2Settings settings = small(16, 20);
  settings.crossover_probability = 0.0;
  settings.mutation_probability = 0.0;
  const auto initial = runNsga2(zdt, {}, small(16, 0)).population;
  std::vector<std::vector<double>> seeds;
  for (const auto& i : initial) seeds.push_back(i.x);
  const auto result = runNsga2(zdt, seeds, settings);
  for (const auto& individual : result.population)
    EXPECT_NE(std::find(seeds.begin(), seeds.end(), individual.x), seeds.end());
  // Elitism: the best f1 (= x1) cannot get worse.
  auto best = [](const std::vector<Individual>& pop) {
    double b = INFINITY;
    for (const auto& i : pop) b = std::min(b, i.objectives[0]);
    return b;
  };
  EXPECT_EQ(best(result.population), best(initial));
}

TEST(Nsga2, ChildrenIdenticalToAParentAreNotEvaluatedAgain) {
  // A problem that counts its evaluations and remembers each x's values: a reused child must carry exactly
  // the values its x has, and the calls must be the evaluations minus the reused.
  struct Counting : t::Tnk {
    mutable std::atomic<std::size_t> calls{0};
    double evaluate(const double* x, double* f) const override {
      ++calls;
      return t::Tnk::evaluate(x, f);
    }
  };
  // Without crossover and mutation every child is a parent: only the first population is evaluated.
  {
    Counting problem;
    Nsga2Settings frozen = small(20, 15, 3);
    frozen.crossover_probability = 0.0;
    frozen.mutation_probability = 0.0;
    const auto result = runNsga2(problem, {}, frozen);
    EXPECT_EQ(result.evaluations, 20u * 16u);
    EXPECT_EQ(result.reused, 20u * 15u);
    EXPECT_EQ(problem.calls.load(), 20u);
  }
  // The default operators on 2 variables: many children are copies (a pair is crossed with probability
  // 0.95, then each variable with 1/2, and only where the parents differ; mutation at m = 0.01 is rare), but
  // not most; each individual's values are its own x's.
  for (const int threads : {1, 2}) {
    Counting problem;
    Nsga2Settings settings = small(20, 200, 5);
    settings.threads = threads;
    const auto result = runNsga2(problem, {}, settings);
    EXPECT_EQ(problem.calls.load() + result.reused, result.evaluations) << threads;
    EXPECT_GT(result.reused, 20u * 200u / 100u) << threads;
    EXPECT_LT(result.reused, 20u * 200u / 2u) << threads;
    for (const auto& individual : result.population) {
      double f[2];
      const double violation = t::Tnk().evaluate(individual.x.data(), f);
      EXPECT_EQ(individual.objectives[0], f[0]);
      EXPECT_EQ(individual.objectives[1], f[1]);
      EXPECT_EQ(individual.violation, violation);
    }
  }
}

TEST(Nsga2, ScreenedOffspringLeaveTheRunUnchanged) {
  // evaluateUntilInfeasible answers an infeasible point with values that would win every comparison if
  // they were used (the smallest positive violation, hugely negative objectives). The engine asks for it only
  // once the whole population is feasible, when no infeasible child can survive: the runs are then the
  // same bit for bit with and without screening, from feasible starts (TNK) and from an all-infeasible one
  // (banded ZDT1), under both constraint handlings.
  struct Screened : arena::MultiObjectiveProblem {
    explicit Screened(const arena::MultiObjectiveProblem& inner) : inner_(inner) {}
    std::size_t dimension() const override { return inner_.dimension(); }
    std::size_t objectiveCount() const override { return inner_.objectiveCount(); }
    const std::vector<double>& lowerBounds() const override { return inner_.lowerBounds(); }
    const std::vector<double>& upperBounds() const override { return inner_.upperBounds(); }
    double evaluate(const double* x, double* f) const override { return inner_.evaluate(x, f); }
    double evaluateUntilInfeasible(const double* x, double* f) const override {
      const double violation = inner_.evaluate(x, f);
      if (violation <= 0.0) return violation;
      ++screened;
      for (std::size_t m = 0; m < objectiveCount(); ++m) f[m] = -1e300;
      return std::numeric_limits<double>::denorm_min();
    }
    const arena::MultiObjectiveProblem& inner_;
    mutable std::atomic<std::size_t> screened{0};
  };
  const t::Tnk tnk;
  const t::BandedZdt1 banded;
  for (const arena::MultiObjectiveProblem* inner : {static_cast<const arena::MultiObjectiveProblem*>(&tnk),
                                                    static_cast<const arena::MultiObjectiveProblem*>(&banded)}) {
    for (const auto handling : {ConstraintHandling::constrained_domination, ConstraintHandling::death_penalty}) {
      for (const int threads : {1, 2}) {
        Screened problem(*inner);
        Nsga2Settings settings = small(40, 200, 9);
        settings.constraint_handling = handling;
        settings.threads = threads;
        const auto screened = runNsga2(problem, {}, settings);
        settings.screen_offspring = false;
        const std::size_t before = problem.screened.load();
        const auto plain = runNsga2(problem, {}, settings);
        EXPECT_EQ(problem.screened.load(), before);  // false: never asked
        ASSERT_EQ(screened.population.size(), plain.population.size());
        for (std::size_t k = 0; k < plain.population.size(); ++k) {
          EXPECT_EQ(screened.population[k].x, plain.population[k].x) << k;
          EXPECT_EQ(screened.population[k].objectives, plain.population[k].objectives) << k;
          EXPECT_EQ(screened.population[k].violation, plain.population[k].violation) << k;
        }
        // Screening happened where the population became feasible (both problems, constrained domination).
        if (handling == ConstraintHandling::constrained_domination) {
          EXPECT_GT(before, 10u);
        }
      }
    }
  }
}

TEST(Nsga2, ProblemExceptionsPropagateAndNegativeViolationIsRejected) {
  struct Throwing : t::Zdt {
    Throwing() : t::Zdt(1, 4) {}
    mutable std::atomic<int> calls{0};
    double evaluate(const double* x, double* f) const override {
      if (++calls == 30) throw std::runtime_error("evaluation failed");
      return t::Zdt::evaluate(x, f);
    }
  };
  for (const int threads : {1, 2}) {
    Throwing problem;
    Nsga2Settings settings = small(8, 10);
    settings.threads = threads;
    EXPECT_THROW(runNsga2(problem, {}, settings), std::runtime_error) << threads << " threads";
  }
  struct Negative : t::Zdt {
    Negative() : t::Zdt(1, 4) {}
    double evaluate(const double* x, double* f) const override {
      t::Zdt::evaluate(x, f);
      return x[0] > 0.5 ? -1.0 : 0.0;
    }
  };
  expectInvalid(Negative(), small(8, 2), "violation");
}

TEST(Nsga2, NotANumberCountsAsInfinitelyInfeasible) {
  struct HalfNan : t::Zdt {
    HalfNan() : t::Zdt(1, 4) {}
    double evaluate(const double* x, double* f) const override {
      t::Zdt::evaluate(x, f);
      if (x[1] > 0.5) f[1] = std::nan("");
      return 0.0;
    }
  };
  const auto result = runNsga2(HalfNan(), {}, small(16, 30));
  for (const auto& individual : result.population) {
    if (std::isnan(individual.objectives[1])) {
      EXPECT_EQ(individual.violation, INFINITY);
    } else {
      EXPECT_EQ(individual.violation, 0.0);
    }
  }
  // Selection moves the population away from the NaN half.
  EXPECT_EQ(feasibleCount(result.population), 16u);
}

TEST(Nsga2, OneObjectiveAndFixedVariables) {
  // Minimise (x0 - 0.3)^2 + (x1 - 0.3)^2 + (x2 - 0.3)^2 with x3 fixed by equal bounds at 0.7: NSGA-II with one
  // objective is an elitist GA; the fixed variable never moves.
  struct Sphere : arena::MultiObjectiveProblem {
    std::vector<double> lower{0, 0, 0, 0.7}, upper{1, 1, 1, 0.7};
    std::size_t dimension() const override { return 4; }
    std::size_t objectiveCount() const override { return 1; }
    const std::vector<double>& lowerBounds() const override { return lower; }
    const std::vector<double>& upperBounds() const override { return upper; }
    double evaluate(const double* x, double* f) const override {
      f[0] = (x[0] - 0.3) * (x[0] - 0.3) + (x[1] - 0.3) * (x[1] - 0.3) + (x[2] - 0.3) * (x[2] - 0.3);
      return 0.0;
    }
  };
  const auto result = runNsga2(Sphere(), {}, small(20, 150));
  double best = INFINITY;
  for (const auto& individual : result.population) {
    EXPECT_EQ(individual.x[3], 0.7);
    best = std::min(best, individual.objectives[0]);
  }
  EXPECT_LT(best, 1e-4);
  // One objective: the front is the best individual (and its duplicates are dropped).
  const auto front = arena::paretoFront(result.population);
  ASSERT_EQ(front.size(), 1u);
  EXPECT_EQ(result.population[front[0]].objectives[0], best);
}

// ---------------------------------------------------------------------------------------------------------
// Sorting against brute force

bool dominatesConstrained(const Individual& a, const Individual& b) {
  auto violation = [](const Individual& i) {
    const bool nan = std::isnan(i.violation) ||
                     std::any_of(i.objectives.begin(), i.objectives.end(), [](double v) { return std::isnan(v); });
    return nan ? INFINITY : i.violation;
  };
  const double va = violation(a), vb = violation(b);
  if (va <= 0.0 && vb > 0.0) return true;
  if (va > 0.0 || vb > 0.0) return va > 0.0 && vb > 0.0 && va < vb;
  bool strictly = false;
  for (std::size_t m = 0; m < a.objectives.size(); ++m) {
    if (a.objectives[m] > b.objectives[m]) return false;
    strictly |= a.objectives[m] < b.objectives[m];
  }
  return strictly;
}

std::vector<int> bruteForceRanks(const std::vector<Individual>& pop) {
  std::vector<int> rank(pop.size(), -1);
  for (int front = 0;; ++front) {
    std::vector<std::size_t> current;
    for (std::size_t i = 0; i < pop.size(); ++i) {
      if (rank[i] >= 0) continue;
      bool dominated = false;
      for (std::size_t j = 0; j < pop.size() && !dominated; ++j)
        dominated = rank[j] < 0 && j != i && dominatesConstrained(pop[j], pop[i]);
      if (!dominated) current.push_back(i);
    }
    if (current.empty()) break;
    for (const std::size_t i : current) rank[i] = front;
  }
  return rank;
}

std::vector<Individual> randomPopulation(std::mt19937_64& random, std::size_t count, std::size_t objectives) {
  std::uniform_int_distribution<int> value(0, 3), coin(0, 9), x_value(0, 2);
  std::vector<Individual> pop(count);
  for (auto& individual : pop) {
    individual.x = {static_cast<double>(x_value(random)), static_cast<double>(x_value(random))};
    for (std::size_t m = 0; m < objectives; ++m) individual.objectives.push_back(value(random));
    const int c = coin(random);
    individual.violation = c < 7 ? 0.0 : (c == 7 ? 0.5 : (c == 8 ? 1.0 : 2.0));
    if (coin(random) == 0 && coin(random) < 3) individual.objectives[0] = std::nan("");
  }
  return pop;
}

TEST(NonDominatedRanks, MatchBruteForceWithTiesDuplicatesAndInfeasibles) {
  std::mt19937_64 random(2024);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t objectives = 1 + static_cast<std::size_t>(trial % 4);
    const std::size_t count = 1 + static_cast<std::size_t>(trial % 83);
    const auto pop = randomPopulation(random, count, objectives);
    ASSERT_EQ(arena::nonDominatedRanks(pop), bruteForceRanks(pop)) << "trial " << trial;
  }
}

TEST(NonDominatedRanks, HandWorkedExample) {
  // Minimise (f1, f2): A(1, 4) B(2, 2) C(4, 1) non-dominated; D(3, 3) dominated by B; E(3, 3) duplicate of
  // D; F(5, 5) dominated by D; infeasible G (violation 1) and H (violation 0.5): H before G.
  std::vector<Individual> pop = {{{}, {1, 4}, 0}, {{}, {2, 2}, 0}, {{}, {4, 1}, 0}, {{}, {3, 3}, 0},
                                 {{}, {3, 3}, 0}, {{}, {5, 5}, 0}, {{}, {0, 0}, 1}, {{}, {9, 9}, 0.5}};
  EXPECT_EQ(arena::nonDominatedRanks(pop), (std::vector<int>{0, 0, 0, 1, 1, 2, 4, 3}));
}

std::vector<std::size_t> bruteForceFront(const std::vector<Individual>& pop) {
  auto usable = [](const Individual& i) {
    return i.violation <= 0.0 &&
           std::none_of(i.objectives.begin(), i.objectives.end(), [](double v) { return std::isnan(v); });
  };
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < pop.size(); ++i) {
    if (!usable(pop[i])) continue;
    bool dominated = false;
    for (std::size_t j = 0; j < pop.size(); ++j)
      dominated |= usable(pop[j]) && dominatesConstrained(pop[j], pop[i]);
    bool duplicate = false;
    for (const std::size_t k : front) duplicate |= pop[k].objectives == pop[i].objectives || pop[k].x == pop[i].x;
    if (!dominated && !duplicate) front.push_back(i);
  }
  return front;
}

TEST(ParetoFront, MatchesBruteForce) {
  std::mt19937_64 random(77);
  for (int trial = 0; trial < 300; ++trial) {
    const auto pop = randomPopulation(random, 1 + static_cast<std::size_t>(trial % 61), 2 + trial % 2);
    ASSERT_EQ(arena::paretoFront(pop), bruteForceFront(pop)) << "trial " << trial;
  }
}

TEST(ParetoFront, HandWorkedExample) {
  // Duplicates keep the first; infeasible points never belong to the front even when they dominate.
  std::vector<Individual> pop = {{{0}, {2, 2}, 0}, {{1}, {1, 4}, 0}, {{2}, {2, 2}, 0}, {{3}, {3, 3}, 0},
                                 {{4}, {0, 0}, 0.1}, {{1}, {4, 1}, 0}};
  EXPECT_EQ(arena::paretoFront(pop), (std::vector<std::size_t>{0, 1}));  // x of #5 duplicates #1
  pop[5].x = {5};
  EXPECT_EQ(arena::paretoFront(pop), (std::vector<std::size_t>{0, 1, 5}));
  EXPECT_TRUE(arena::paretoFront({}).empty());
}

// ---------------------------------------------------------------------------------------------------------
// Constrained problems

TEST(ConstrainedNsga2, TnkFrontReachedWithConstrainedDomination) {
  // TNK's front is disconnected; now and then a run (ours and pagmo's alike) loses its first segment
  // (hypervolume 0.42 instead of 0.65: 1 to 2 seeds in 20 during development), hence the median of five seeds.
  const t::Tnk tnk;
  const double truth = t::hypervolume2d(t::tnkFront(200001), {1.2, 1.2});
  EXPECT_NEAR(truth, 0.65506, 1e-4);
  std::vector<double> volumes;
  for (const std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    const auto result = runNsga2(tnk, {}, small(100, 250, seed));
    EXPECT_EQ(feasibleCount(result.population), 100u);
    volumes.push_back(frontHypervolume(result.population, {1.2, 1.2}));
  }
  std::sort(volumes.begin(), volumes.end());
  EXPECT_GT(volumes[2], 0.98 * truth);
}

TEST(ConstrainedNsga2, FromAnInfeasibleCornerOnlyConstrainedDominationFindsFeasiblePoints) {
  // Given a population entirely inside TNK's infeasible unit disc (x in [0, 0.5]^2): constrained domination
  // follows the violation out of it; under the death penalty every individual looks the same and SBX and
  // polynomial mutation (eta_m = 50) do not leave the corner.
  const t::Tnk tnk;
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> corner(0.0, 0.5);
  std::vector<std::vector<double>> initial;
  for (int k = 0; k < 100; ++k) initial.push_back({corner(random), corner(random)});
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    Nsga2Settings settings = small(100, 250, seed);
    EXPECT_EQ(feasibleCount(runNsga2(tnk, initial, settings).population), 100u) << "seed " << seed;
    settings.constraint_handling = ConstraintHandling::death_penalty;
    EXPECT_EQ(feasibleCount(runNsga2(tnk, initial, settings).population), 0u) << "seed " << seed;
  }
}

TEST(ConstrainedNsga2, BandedZdt1FromARandomAllInfeasiblePopulation) {
  // g(x) <= 1.05 is violated by every random individual (g ~ 5.5); the front is ZDT1's.
  const t::BandedZdt1 banded;
  const double truth = 1.21 - 1.0 / 3.0;
  for (const std::uint64_t seed : {1u, 2u}) {
    Nsga2Settings settings = small(100, 250, seed);
    const auto initial = runNsga2(banded, {}, small(100, 0, seed)).population;
    EXPECT_EQ(feasibleCount(initial), 0u);
    const auto constrained = runNsga2(banded, {}, settings).population;
    EXPECT_EQ(feasibleCount(constrained), 100u);
    EXPECT_GT(frontHypervolume(constrained, {1.1, 1.1}), 0.97 * truth) << "seed " << seed;
    settings.constraint_handling = ConstraintHandling::death_penalty;
    const auto penalised = runNsga2(banded, {}, settings).population;
    EXPECT_EQ(feasibleCount(penalised), 0u);
    // The result reports true objectives, not the penalty.
    for (const auto& individual : penalised) EXPECT_LT(individual.objectives[1], 10.0);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------------------------
// Extreme refinement (Nsga2Settings::refinement_offspring)

namespace {

/// ZDT1 that records every x it evaluates, in order (one thread).
struct RecordingZdt : t::Zdt {
  explicit RecordingZdt(std::size_t n) : t::Zdt(1, n) {}
  mutable std::vector<std::vector<double>> evaluated;
  double evaluate(const double* x, double* f) const override {
    evaluated.emplace_back(x, x + dimension());
    return t::Zdt::evaluate(x, f);
  }
};

}  // namespace

TEST(Nsga2Refinement, ChildrenMoveOneGroupOfTheBestMemberInTheRefinedObjective) {
  // Without crossover and mutation every SBX child is a copy of a parent and is not evaluated, so the
  // evaluations of a generation are exactly its refinement children. Each must equal the population's best
  // member in f2 (objective 1) outside one group and lie in the bounds; generations before
  // refinement_generation evaluate nothing.
  RecordingZdt zdt(6);
  Nsga2Settings settings = small(12, 20, 4);
  settings.crossover_probability = 0.0;
  settings.mutation_probability = 0.0;
  settings.refinement_offspring = 3;
  settings.refinement_generation = 5;
  settings.refinement_objectives = {1};
  const std::vector<std::vector<std::size_t>> groups{{0}, {1, 2}, {3, 4, 5}};
  settings.refinement_groups = groups;
  std::vector<std::size_t> marks;        // evaluations recorded when generation g ended (index g - 1)
  std::vector<std::vector<double>> best;  // the best x in f2 of the population after generation g (index g - 1)
  runNsga2(zdt, {}, settings, [&](int generation, const std::vector<Individual>& population) {
    EXPECT_EQ(static_cast<std::size_t>(generation), marks.size() + 1);
    marks.push_back(zdt.evaluated.size());
    const auto it = std::min_element(population.begin(), population.end(), [](const auto& a, const auto& b) {
      return a.objectives[1] < b.objectives[1];
    });
    best.push_back(it->x);
    return true;
  });
  ASSERT_EQ(marks.size(), 20u);
  EXPECT_EQ(marks[0], 12u);  // the first population only
  for (int g = 2; g <= 4; ++g) EXPECT_EQ(marks[g - 1], 12u) << g;
  int moved_groups[3] = {0, 0, 0};
  for (int g = 5; g <= 20; ++g) {
    ASSERT_EQ(marks[g - 1] - marks[g - 2], 3u) << g;
    const std::vector<double>& parent = best[g - 2];
    for (std::size_t e = marks[g - 2]; e < marks[g - 1]; ++e) {
      const std::vector<double>& child = zdt.evaluated[e];
      int groups_changed = 0;
      for (std::size_t k = 0; k < groups.size(); ++k) {
        bool changed = false;
        for (const std::size_t i : groups[k]) changed |= child[i] != parent[i];
        if (changed) ++moved_groups[k];
        groups_changed += changed;
      }
      EXPECT_LE(groups_changed, 1) << "generation " << g;
      for (const double v : child) {
        EXPECT_GE(v, 0.0);
        EXPECT_LE(v, 1.0);
      }
    }
  }
  for (int k = 0; k < 3; ++k) EXPECT_GT(moved_groups[k], 0) << "group " << k << " never drawn";
}

TEST(Nsga2Refinement, ImprovesTheRefinedExtremeAtTheSameEvaluationCount) {
  // ZDT1 (n = 30): the f2 extreme (x1 = 1, the rest 0; f2 = 0) needs all 29 tail variables at 0. With 4 of
  // 40 offspring refining f2 the run's best f2 is far lower than the plain run's, for each seed, at the same
  // evaluation count.
  const t::Zdt zdt(1, 30);
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    Nsga2Settings plain = small(40, 150, seed);
    Nsga2Settings refined = plain;
    refined.refinement_offspring = 4;
    refined.refinement_objectives = {1};
    const auto a = runNsga2(zdt, {}, plain), b = runNsga2(zdt, {}, refined);
    EXPECT_EQ(a.evaluations, b.evaluations);
    const auto bestF2 = [](const std::vector<Individual>& population) {
      double v = INFINITY;
      for (const auto& i : population) v = std::min(v, i.objectives[1]);
      return v;
    };
    EXPECT_LT(bestF2(b.population), 0.5 * bestF2(a.population)) << "seed " << seed;
  }
}

TEST(Nsga2Refinement, ItsOwnRandomStreamLeavesTheRestOfTheRunAsWithout) {
  // Refinement that never starts (refinement_generation past the last generation) gives the plain run bit
  // for bit: its draws come from a stream of its own.
  const t::Tnk tnk;
  Nsga2Settings plain = small(20, 40, 9);
  Nsga2Settings late = plain;
  late.refinement_offspring = 4;
  late.refinement_generation = 41;
  const auto a = runNsga2(tnk, {}, plain), b = runNsga2(tnk, {}, late);
  ASSERT_EQ(a.population.size(), b.population.size());
  for (std::size_t k = 0; k < a.population.size(); ++k) {
    EXPECT_EQ(a.population[k].x, b.population[k].x);
    EXPECT_EQ(a.population[k].objectives, b.population[k].objectives);
  }
  // Started, it changes the run, reproducibly, and the same on two threads.
  late.refinement_generation = 1;
  Nsga2Settings two = late;
  two.threads = 2;
  const auto c = runNsga2(tnk, {}, late), d = runNsga2(tnk, {}, late), e = runNsga2(tnk, {}, two);
  bool differs = false;
  for (std::size_t k = 0; k < a.population.size(); ++k) {
    differs |= a.population[k].x != c.population[k].x;
    EXPECT_EQ(c.population[k].x, d.population[k].x);
    EXPECT_EQ(c.population[k].x, e.population[k].x);
  }
  EXPECT_TRUE(differs);
}

TEST(Nsga2Refinement, SettingsAreChecked) {
  const t::Zdt zdt(1, 5);
  Nsga2Settings s = small(12, 5);
  s.refinement_offspring = -1;
  expectInvalid(zdt, s, "refinement_offspring");
  s.refinement_offspring = 13;
  expectInvalid(zdt, s, "refinement_offspring");
  s.refinement_offspring = 2;
  s.refinement_objectives = {};
  expectInvalid(zdt, s, "refinement_objectives");
  s.refinement_objectives = {2};
  expectInvalid(zdt, s, "refinement_objectives");
  s.refinement_objectives = {0};
  s.refinement_groups = {{0, 5}};
  expectInvalid(zdt, s, "refinement_groups[0]");
  s.refinement_groups = {{}};
  expectInvalid(zdt, s, "refinement_groups[0]");
  s.refinement_groups = {};
  s.refinement_initial_step = 0.0;
  expectInvalid(zdt, s, "refinement_initial_step");
  s.refinement_initial_step = 0.002;
  EXPECT_NO_THROW(runNsga2(zdt, {}, s));
}
