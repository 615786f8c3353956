// One full evaluation (decode, NURBS, all objectives and constraints) on map_test_3, 12 interior control
// points, N = 50: the target is <= 3 µs median on one core.
//   build-release/bench/bench_evaluation --benchmark_repetitions=10 --benchmark_report_aggregates_only=true
//   valgrind --tool=callgrind --toggle-collect='*TrajectoryEvaluator::evaluate*' build-release/bench/bench_evaluation --each-design-once
//   (instructions per evaluation: the total over 64)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <random>
#include <string>

#include "arena/environment/environment.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/objectives/trajectory_evaluator.hpp"

namespace {

using namespace arena;

struct Fixture {
  std::shared_ptr<const Environment> env;
  std::unique_ptr<TrajectoryEvaluator> evaluator;
  std::vector<std::vector<double>> designs;
  Fixture() {
    const VoxelMap map = loadOctomap(std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt");
    EnvironmentSettings s;
    s.bounds = {Vec3(-30, -30, 1), Vec3(125, 70, 55)};
    s.robot_radius = 0.5;
    s.field_resolution = 0.5;
    s.field_max_distance = 6.0;
    env = std::make_shared<const Environment>(map, s);
    TrajectoryProblemDefinition def;
    def.environment = env;
    def.start = {Vec3(95.367, 15.637, 6.376), 0.0};
    def.goal = {Vec3(59.367, -26.573, 44.997), 0.0};
    def.interior_points = 12;
    def.samples = 50;
    def.energy.quadric = QuadricPowerModel::fromAxisPowers({3102, 3102, 3102, 3102, 3475, 3080});
    evaluator = std::make_unique<TrajectoryEvaluator>(def);
    // Designs around a path that climbs first, then crosses (a typical feasible shape), with noise.
    std::mt19937_64 rng(1);
    std::normal_distribution<double> noise(0.0, 0.5);
    std::uniform_real_distribution<double> speed(0.5, 2.0);
    for (int k = 0; k < 64; ++k) {
      std::vector<ControlPoint> pts(14);
      for (int i = 0; i < 14; ++i) {
        const double s = i / 13.0;
        const Vec3 climb(95.367, 15.637, 6.376 + 45 * std::min(1.0, 2 * s));
        const Vec3 cross = def.goal.position;
        const Vec3 p = s < 0.5 ? climb : climb + (2 * s - 1) * (cross - climb);
        pts[i] = {p + Vec3(noise(rng), noise(rng), noise(rng)), speed(rng), 1.0};
      }
      designs.push_back(evaluator->layout().encode(pts));
    }
  }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

void BM_FullEvaluation(benchmark::State& state) {
  auto& f = fixture();
  std::size_t i = 0, feasible = 0;
  for (auto _ : state) {
    const auto e = f.evaluator->evaluate(f.designs[i++ % f.designs.size()]);
    feasible += e.feasible();
    benchmark::DoNotOptimize(e);
  }
  state.counters["feasible_fraction"] = static_cast<double>(feasible) / state.iterations();
}
BENCHMARK(BM_FullEvaluation);

}  // namespace

// `--each-design-once`: evaluate the 64 designs once each and exit, for a load-independent instruction count
// (valgrind --tool=callgrind --toggle-collect='*TrajectoryEvaluator::evaluate*' ... : total / 64).
int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]) == "--each-design-once") {
      double checksum = 0.0;
      for (const auto& z : fixture().designs) {
        const auto e = fixture().evaluator->evaluate(z);
        checksum += e.time + e.safety + e.energy + e.max_acceleration + e.collision_violation;
      }
      std::printf("%zu evaluations, checksum %.12g\n", fixture().designs.size(), checksum);
      return 0;
    }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
