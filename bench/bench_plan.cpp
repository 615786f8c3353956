// The full plan with the paper's defaults on the example (map_test_3, the authors' query), excluding map
// load and distance-field build: seeding, optimisation and the dense check reported separately.
//   build-release/bench/bench_plan [--threads N] [--runs R] [--generations G]
// Prints one line per run and the medians.
#include <algorithm>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "arena/environment/octomap_io.hpp"
#include "arena/planner/planner.hpp"

using namespace arena;

static double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : (v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]));
}

int main(int argc, char** argv) {
  int threads = 1, runs = 7, generations = 1000;
  for (int i = 1; i + 1 < argc; ++i) {
    if (!std::strcmp(argv[i], "--threads")) threads = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--runs")) runs = std::atoi(argv[i + 1]);
    if (!std::strcmp(argv[i], "--generations")) generations = std::atoi(argv[i + 1]);
  }
  const VoxelMap map = loadOctomap(std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt");
  EnvironmentSettings es;
  es.bounds = {Vec3(-30, -30, 1), Vec3(125, 70, 55)};
  es.robot_radius = 0.5;
  es.field_resolution = 0.5;
  es.field_max_distance = 6.0;
  PlanningProblem problem;
  problem.environment = std::make_shared<const Environment>(map, es);
  problem.start = {Vec3(95.367, 15.637, 6.376), 0.0};
  problem.goal = {Vec3(59.367, -26.573, 44.997), 0.0};
  problem.energy.quadric = QuadricPowerModel::fromAxisPowers({3102, 3102, 3102, 3102, 3475, 3080});
  std::vector<double> seeding, optimisation, verification, total, cpu;
  for (int r = 0; r < runs; ++r) {
    PlannerSettings s;
    s.seed = 1 + r;
    s.threads = threads;
    s.generations = generations;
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
