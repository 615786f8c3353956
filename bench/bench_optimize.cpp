// NSGA-II bookkeeping cost: the planner's budget (N_pop = 40, N_gen = 1000, 62 variables, 3 objectives) with
// a trivial fitness, for arena's runNsga2 and pagmo2's nsga2 (through runPagmo and directly).
// Run: bench_optimize --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <vector>

#include <pagmo/algorithm.hpp>
#include <pagmo/algorithms/nsga2.hpp>
#include <pagmo/population.hpp>
#include <pagmo/problem.hpp>

#include "arena/optimize/nsga2.hpp"
#include "arena/optimize/pagmo_bridge.hpp"

namespace {

constexpr std::size_t kVariables = 62;
constexpr int kPopulation = 40;
constexpr int kGenerations = 1000;

/// A trivial 3-objective fitness, O(n): a plane front x0 + x1 + x2' = 2 shifted by the mean of the rest.
inline void trivialFitness(const double* x, double* f) {
  double s = 0.0;
  for (std::size_t i = 3; i < kVariables; ++i) s += x[i];
  s /= static_cast<double>(kVariables - 3);
  f[0] = x[0] + s;
  f[1] = x[1] + s;
  f[2] = (2.0 - x[0] - x[1]) + x[2] + s;
}

class TrivialProblem : public arena::MultiObjectiveProblem {
 public:
  explicit TrivialProblem(double busy_us = 0.0) : lower_(kVariables, 0.0), upper_(kVariables, 1.0), busy_us_(busy_us) {}
  std::size_t dimension() const override { return kVariables; }
  std::size_t objectiveCount() const override { return 3; }
  const std::vector<double>& lowerBounds() const override { return lower_; }
  const std::vector<double>& upperBounds() const override { return upper_; }
  double evaluate(const double* x, double* f) const override {
    trivialFitness(x, f);
    if (busy_us_ > 0.0) {  // stands in for an expensive trajectory evaluation
      const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double, std::micro>(busy_us_);
      while (std::chrono::steady_clock::now() < until) {
      }
    }
    return 0.0;
  }

 private:
  std::vector<double> lower_, upper_;
  double busy_us_;
};

/// The same fitness as a native pagmo problem (no bridge in between).
struct PagmoTrivial {
  pagmo::vector_double fitness(const pagmo::vector_double& x) const {
    pagmo::vector_double f(3);
    trivialFitness(x.data(), f.data());
    return f;
  }
  std::pair<pagmo::vector_double, pagmo::vector_double> get_bounds() const {
    return {pagmo::vector_double(kVariables, 0.0), pagmo::vector_double(kVariables, 1.0)};
  }
  pagmo::vector_double::size_type get_nobj() const { return 3; }
};

void BM_ArenaNsga2(benchmark::State& state) {
  TrivialProblem problem;
  arena::Nsga2Settings settings;
  settings.population = kPopulation;
  settings.generations = kGenerations;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    settings.seed = seed++;
    auto result = arena::runNsga2(problem, {}, settings);
    benchmark::DoNotOptimize(result.population.data());
  }
}
BENCHMARK(BM_ArenaNsga2)->Unit(benchmark::kMillisecond);

void BM_PagmoNsga2ViaBridge(benchmark::State& state) {
  TrivialProblem problem;
  arena::PagmoSettings settings;
  settings.population = kPopulation;
  settings.generations = kGenerations;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    settings.seed = seed++;
    auto result = arena::runPagmo(problem, {}, settings);
    benchmark::DoNotOptimize(result.population.data());
  }
}
BENCHMARK(BM_PagmoNsga2ViaBridge)->Unit(benchmark::kMillisecond);

void BM_PagmoNsga2Direct(benchmark::State& state) {
  unsigned seed = 1;
  for (auto _ : state) {
    pagmo::problem problem{PagmoTrivial{}};
    pagmo::population population{problem, static_cast<pagmo::population::size_type>(kPopulation), seed};
    pagmo::algorithm algorithm{pagmo::nsga2(kGenerations, 0.95, 10.0, 0.01, 50.0, seed)};
    population = algorithm.evolve(population);
    benchmark::DoNotOptimize(population.get_x().data());
    ++seed;
  }
}
BENCHMARK(BM_PagmoNsga2Direct)->Unit(benchmark::kMillisecond);

/// Batch-parallel evaluation: threads (first argument) with a fitness that busy-waits the second argument in
/// microseconds (the authors' evaluation takes about 12 us), 200 generations of 40.
void BM_ArenaNsga2Threads(benchmark::State& state) {
  TrivialProblem problem(static_cast<double>(state.range(1)));
  arena::Nsga2Settings settings;
  settings.population = kPopulation;
  settings.generations = 200;
  settings.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    auto result = arena::runNsga2(problem, {}, settings);
    benchmark::DoNotOptimize(result.population.data());
  }
}
BENCHMARK(BM_ArenaNsga2Threads)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 10})
    ->Args({2, 10})
    ->ArgNames({"threads", "fitness_us"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
