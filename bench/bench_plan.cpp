// The full plan with the paper's defaults on the example (map_test_3, the authors' query), excluding map
// load and distance-field build: seeding, optimisation and the dense check reported separately.
//   build-release/bench/bench_plan [--threads N] [--runs R] [--generations G] [--seed-speed-levels L] [--seed-speed-generation G] [--seed-clearing-rounds R] [--refinement-offspring K] [--lattice-spacing M] [--seed-other-ropes K] [--seed-other-rope-levels L] [SCENARIO.yaml]
// (--seed-speed-levels 0: the paper's initial population; --seed-speed-generation 0: the ladder in the initial
// population, as before the ladder entered late; --seed-clearing-rounds 0: the rope as RRT-Rope makes it, not
// cleared; --refinement-offspring 0: the paper's NSGA-II, no extreme refinement; --lattice-spacing 0: no lattice
// candidate in the seeding; --seed-other-ropes 0: the kept rope alone seeds the population; --seed-other-rope-levels 0: no clearance ladder; all for A/B runs)
// (default: examples/powerline.yaml, the README's main job)
// Prints one line per run and the medians.
#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "arena/io/scenario_io.hpp"
#include "arena/planner/planner.hpp"

using namespace arena;

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

int main(int argc, char** argv) {
  int threads = 1, runs = 7, generations = -1, seed_speed_levels = -1, seed_speed_generation = -1,
      seed_clearing_rounds = -1, refinement_offspring = -1, seed_other_ropes = -1, seed_other_rope_levels = -1;
  double lattice_spacing = -1.0;
  std::string path = std::string(ARENA_SOURCE_DIR) + "/examples/powerline.yaml";
  for (int i = 1; i < argc; ++i) {
    if (argv[i][0] != '-') {
      path = argv[i];
    } else if (i + 1 < argc) {
      if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
      if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
      if (!std::strcmp(argv[i], "--generations")) generations = std::atoi(argv[i + 1]);
      if (!std::strcmp(argv[i], "--seed-speed-levels")) seed_speed_levels = std::atoi(argv[i + 1]);
      if (!std::strcmp(argv[i], "--seed-speed-generation")) seed_speed_generation = std::atoi(argv[i + 1]);
      if (!std::strcmp(argv[i], "--seed-clearing-rounds")) seed_clearing_rounds = std::atoi(argv[i + 1]);
      if (!std::strcmp(argv[i], "--refinement-offspring")) refinement_offspring = std::atoi(argv[i + 1]);
      if (!std::strcmp(argv[i], "--lattice-spacing")) lattice_spacing = std::atof(argv[i + 1]);
      if (!std::strcmp(argv[i], "--seed-other-ropes")) seed_other_ropes = std::atoi(argv[i + 1]);
      if (!std::strcmp(argv[i], "--seed-other-rope-levels")) seed_other_rope_levels = std::atoi(argv[i + 1]);
      ++i;
    }
  }
  // The scenario exactly as `arena plan` plans it (default: the README's main job, the real map with its ten
  // non-insertion zones): map, bounds, radius, vehicle, zones and hyperparameters from the file.
  const Scenario scenario = loadScenario(path);
  const LoadedEnvironment loaded = buildEnvironment(scenario);
  const PlanningProblem problem = planningProblem(scenario, loaded.environment);
  std::printf("%s: %zu zones, %d generations x %d, N = %d, node spacing %.1f m\n", path.c_str(),
              loaded.environment->zones().size(), generations > 0 ? generations : scenario.planner.generations,
              scenario.planner.population,
              scenario.planner.samples, scenario.planner.node_spacing);
  std::vector<double> seeding, optimisation, verification, total, cpu;
  for (int r = 0; r < runs; ++r) {
    PlannerSettings s = scenario.planner;
    s.seed = 1 + r;
    s.threads = threads;
    if (generations > 0) s.generations = generations;
    if (seed_speed_levels >= 0) s.seed_speed_levels = seed_speed_levels;
    if (seed_speed_generation >= 0) s.seed_speed_generation = seed_speed_generation;
    if (seed_clearing_rounds >= 0) s.seed_clearing_rounds = seed_clearing_rounds;
    if (refinement_offspring >= 0) s.refinement_offspring = refinement_offspring;
    if (lattice_spacing >= 0) s.lattice_spacing = lattice_spacing;
    if (seed_other_ropes >= 0) s.seed_other_ropes = seed_other_ropes;
    if (seed_other_rope_levels >= 0) s.seed_other_rope_levels = seed_other_rope_levels;
    const std::clock_t cpu0 = std::clock();
    const PlanResult result = plan(problem, s);
    cpu.push_back(1000.0 * (std::clock() - cpu0) / CLOCKS_PER_SEC);
    seeding.push_back(result.timing.seeding_ms);
    optimisation.push_back(result.timing.optimisation_ms);
    verification.push_back(result.timing.verification_ms);
    total.push_back(result.timing.total_ms);
    std::printf("run %d seed %d: status %s, front %zu, rejected %d, seeding %.1f ms, optimisation %.1f ms, "
                "verification %.1f ms, total %.1f ms (process CPU %.1f ms)\n",
                r, r + 1, toString(result.status), result.pareto.size(), result.rejected_by_dense_check,
                result.timing.seeding_ms, result.timing.optimisation_ms, result.timing.verification_ms,
                result.timing.total_ms, cpu.back());
  }
  std::printf("median over %d runs (threads %d): seeding %.1f ms, optimisation %.1f ms, verification %.1f ms, "
              "total %.1f ms; process CPU %.1f ms (all threads)\n",
              runs, threads, median(seeding), median(optimisation), median(verification), median(total), median(cpu));
  return 0;
}
