// Seeding time on map_test_3 for the authors' query: RRT-Connect and the rope separately, and the whole
// planRopePath. Every iteration uses the next seed (1, 2, 3, ...), so the figures are over seeds.
//
//   bench_seeding --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
//
// Each repetition runs seeds 1..20 (fixed iterations); the median is over repetitions of that mean.
// Manual-time benchmarks (RrtConnect, Rope) report only that part of planRopePath (its own timers).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <string>

#include "arena/environment/environment.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/init/rrt_rope.hpp"

namespace {

const arena::Vec3 kStart(95.367, 15.637, 6.376);
const arena::Vec3 kGoal(59.367, -26.573, 44.997);

const arena::Environment& mapTest3() {
  static const std::unique_ptr<arena::Environment> env = [] {
    const arena::VoxelMap map = arena::loadOctomap(std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt");
    arena::EnvironmentSettings settings;
    settings.bounds = map.occupiedExtent().expanded(5.0);
    settings.bounds.min.z() = 0.5;
    settings.robot_radius = 0.5;
    settings.field_resolution = 1.0;
    return std::make_unique<arena::Environment>(map, settings);
  }();
  return *env;
}

arena::RopeSettings settingsFor(const benchmark::State& state) {
  arena::RopeSettings settings;
  settings.node_spacing = static_cast<double>(state.range(0)) / 10.0;  // δ_rope in decimetres
  settings.rrt_attempts = static_cast<int>(state.range(1));
  settings.rope_candidates = static_cast<int>(state.range(2));
  settings.lattice_spacing = static_cast<double>(state.range(3)) / 10.0;  // dm; 0 = no lattice candidate
  settings.time_limit_s = 10.0;
  return settings;
}

/// Whole seeding: validation, RRT-Connect runs, ropes.
void BM_PlanRopePath(benchmark::State& state) {
  const arena::Environment& env = mapTest3();
  arena::RopeSettings settings = settingsFor(state);
  double length = 0.0, longest = 0.0, nodes = 0.0, rrt = 0.0, rope = 0.0, lattice = 0.0, lattice_kept = 0.0,
         failures = 0.0;
  for (auto _ : state) {
    const arena::RopePath path = arena::planRopePath(env, kStart, kGoal, settings);
    benchmark::DoNotOptimize(path.nodes.data());
    if (path.status != arena::SeedStatus::ok) failures += 1.0;
    length += path.length;
    longest = std::max(longest, path.length);
    nodes += static_cast<double>(path.nodes.size());
    rrt += path.rrt_time_s;
    rope += path.rope_time_s;
    lattice += path.lattice_time_s;
    if (path.source == arena::SeedSource::lattice) lattice_kept += 1.0;
    ++settings.seed;
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["length_m"] = length / n;
  state.counters["max_length_m"] = longest;
  state.counters["nodes"] = nodes / n;
  state.counters["rrt_ms"] = 1e3 * rrt / n;
  state.counters["rope_ms"] = 1e3 * rope / n;
  state.counters["lattice_ms"] = 1e3 * lattice / n;
  state.counters["lattice_kept"] = lattice_kept;
  state.counters["failures"] = failures;
}

/// The RRT-Connect runs and their quick ropes (all attempts), as timed inside planRopePath.
void BM_RrtConnect(benchmark::State& state) {
  const arena::Environment& env = mapTest3();
  arena::RopeSettings settings = settingsFor(state);
  for (auto _ : state) {
    const arena::RopePath path = arena::planRopePath(env, kStart, kGoal, settings);
    state.SetIterationTime(path.rrt_time_s);
    ++settings.seed;
  }
}

/// The ropes alone (one per roped run), as timed inside planRopePath.
void BM_Rope(benchmark::State& state) {
  const arena::Environment& env = mapTest3();
  arena::RopeSettings settings = settingsFor(state);
  for (auto _ : state) {
    const arena::RopePath path = arena::planRopePath(env, kStart, kGoal, settings);
    state.SetIterationTime(path.rope_time_s);
    ++settings.seed;
  }
}

// Args: {δ_rope in dm, RRT-Connect attempts, runs roped, lattice spacing in dm}. δ = 5 m is the paper's default,
// 2 m its benchmark setting; 1 attempt roped without lattice is RRT-Rope as published, 4 attempts each roped,
// 16 screened by their quick rope with the best 2 roped, and the same with the lattice candidate (1.5 m, on this
// 1 m field 2 m), arena's default.
// Fixed iterations: seeds 1..20 in every repetition, whatever the (manual) time per iteration.
#define SEEDING_ARGS \
  Args({50, 1, 1, 0})->Args({50, 4, 4, 0})->Args({50, 16, 2, 0})->Args({50, 16, 2, 15})->Args({20, 1, 1, 0}) \
      ->Args({20, 4, 4, 0})->Args({20, 16, 2, 0})->Args({20, 16, 2, 15})->Iterations(20)->Unit(benchmark::kMillisecond)
BENCHMARK(BM_PlanRopePath)->SEEDING_ARGS;
BENCHMARK(BM_RrtConnect)->SEEDING_ARGS->UseManualTime();
BENCHMARK(BM_Rope)->SEEDING_ARGS->UseManualTime();

}  // namespace

BENCHMARK_MAIN();
