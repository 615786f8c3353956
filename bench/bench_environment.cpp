// The environment layer on map_test_3: field build time and memory against DynamicEDT3D, lookup and exact
// clearance costs.
//
//   bench_environment                         Google Benchmark timings (use --benchmark_repetitions=5 for medians)
//   bench_environment --memory_report         also: each build once in a fresh child process, its time, peak RSS
//                                             (VmHWM) and the accuracy of the DynamicEDT3D distances
#include <benchmark/benchmark.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <dynamicEDT3D/dynamicEDTOctomap.h>
#include <octomap/OcTree.h>

#include "arena/environment/environment.hpp"
#include "arena/environment/octomap_io.hpp"

namespace {

using arena::Box3;
using arena::Environment;
using arena::EnvironmentSettings;
using arena::Vec3;
using arena::VoxelMap;

const std::string kMapPath = std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt";
constexpr double kMaxDistance = 6.0;  // the field's reach, >= r_sdf_max = 5 m (paper Table I)

const VoxelMap& map() {
  static const VoxelMap m = arena::loadOctomap(kMapPath);
  return m;
}

/// The scene: bounds = occupied extent; the grid and the field cover it grown by kMaxDistance.
EnvironmentSettings sceneSettings(double resolution) {
  EnvironmentSettings s;
  s.bounds = map().occupiedExtent();
  s.robot_radius = 0.5;
  s.field_resolution = resolution;
  s.field_max_distance = kMaxDistance;
  return s;
}

const Environment& environment() {
  static const Environment env(map(), sceneSettings(0.5));
  return env;
}

/// The octree DynamicEDT3D works on: the file itself at 1 m, or every 1 m voxel split into 8 at 0.5 m.
std::unique_ptr<octomap::OcTree> octree(double resolution) {
  if (resolution == 1.0) {
    auto tree = std::make_unique<octomap::OcTree>(1.0);
    tree->readBinary(kMapPath);
    return tree;
  }
  auto tree = std::make_unique<octomap::OcTree>(resolution);
  const int k = static_cast<int>(std::lround(map().resolution / resolution));
  for (const auto& v : map().occupied)
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j)
        for (int l = 0; l < k; ++l) {
          const Vec3 c = (Vec3(v.x() * k + i, v.y() * k + j, v.z() * k + l).array() + 0.5) * resolution;
          tree->updateNode(octomap::point3d(c.x(), c.y(), c.z()), true, true);
        }
  tree->updateInnerOccupancy();
  return tree;
}

std::unique_ptr<DynamicEDTOctomap> buildDynamicEdt(octomap::OcTree* tree) {
  const Box3 region = map().occupiedExtent().expanded(kMaxDistance);
  auto edt = std::make_unique<DynamicEDTOctomap>(
      static_cast<float>(kMaxDistance), tree,
      octomap::point3d(region.min.x(), region.min.y(), region.min.z()),
      octomap::point3d(region.max.x(), region.max.y(), region.max.z()), false);
  edt->update();
  return edt;
}

/// Points uniform in the bounds, and points within 2 m of an occupied voxel (where clearances are small).
std::vector<Vec3> uniformPoints(std::size_t n, std::uint64_t seed) {
  const Box3 b = map().occupiedExtent();
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Vec3> points(n);
  for (auto& p : points) p = b.min + b.size().cwiseProduct(Vec3(u(rng), u(rng), u(rng)));
  return points;
}
std::vector<Vec3> nearObstaclePoints(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, map().occupied.size() - 1);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<Vec3> points(n);
  for (auto& p : points) p = map().voxelCenter(map().occupied[pick(rng)]) + Vec3(u(rng), u(rng), u(rng));
  return points;
}

// ---------------------------------------------------------------------------------------------------- builds

void BM_LoadOctomap(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(arena::loadOctomap(kMapPath));
}
BENCHMARK(BM_LoadOctomap)->Unit(benchmark::kMillisecond);

/// Environment construction: occupancy grid and distance field over the extent grown by 6 m.
void BM_EnvironmentBuild(benchmark::State& state) {
  const double resolution = 1.0 / static_cast<double>(state.range(0));
  const EnvironmentSettings s = sceneSettings(resolution);
  std::size_t bytes = 0;
  std::size_t nodes = 0;
  for (auto _ : state) {
    const Environment env(map(), s);
    bytes = env.field().memoryBytes();
    nodes = static_cast<std::size_t>(env.field().dims().cast<double>().prod());
    benchmark::DoNotOptimize(env.field().node(0, 0, 0));
  }
  state.counters["field_MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["nodes"] = static_cast<double>(nodes);
}
BENCHMARK(BM_EnvironmentBuild)->Arg(1)->Arg(2)->ArgName("nodes_per_m")->Unit(benchmark::kMillisecond);

/// DynamicEDT3D over the same region (construction from the octree, then update()).
void BM_DynamicEdtBuild(benchmark::State& state) {
  const double resolution = 1.0 / static_cast<double>(state.range(0));
  const auto tree = octree(resolution);
  for (auto _ : state) {
    auto edt = buildDynamicEdt(tree.get());
    benchmark::DoNotOptimize(edt->getDistance(octomap::point3d(0, 0, 0)));
  }
}
BENCHMARK(BM_DynamicEdtBuild)->Arg(1)->Arg(2)->ArgName("cells_per_m")->Unit(benchmark::kMillisecond);

// --------------------------------------------------------------------------------------------------- queries

void BM_FieldTrilinear(benchmark::State& state) {
  const auto& field = environment().field();
  const auto points = uniformPoints(4096, 1);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.distance(points[i]));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_FieldTrilinear);

/// Points 0.7 m apart along a random walk in the bounds: the spatially coherent pattern of trajectory samples.
std::vector<Vec3> pathPoints(std::size_t n, std::uint64_t seed) {
  const Box3 b = map().occupiedExtent();
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> points(n);
  Vec3 p = b.min + 0.5 * b.size();
  Vec3 heading(1, 0, 0);
  for (auto& q : points) {
    heading = (heading + 0.3 * Vec3(g(rng), g(rng), 0.3 * g(rng))).normalized();
    p = (p + 0.7 * heading).cwiseMax(b.min).cwiseMin(b.max);
    q = p;
  }
  return points;
}

void BM_FieldTrilinearAlongPath(benchmark::State& state) {
  const auto& field = environment().field();
  const auto points = pathPoints(4096, 6);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.distance(points[i]));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_FieldTrilinearAlongPath);

void BM_FieldLowerBound(benchmark::State& state) {
  const auto& field = environment().field();
  const auto points = uniformPoints(4096, 2);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(field.lowerBound(points[i]));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_FieldLowerBound);

void BM_DynamicEdtLookup(benchmark::State& state) {
  static const auto tree = octree(0.5);
  static const auto edt = buildDynamicEdt(tree.get());
  const auto points = uniformPoints(4096, 1);
  std::size_t i = 0;
  for (auto _ : state) {
    const Vec3& p = points[i];
    benchmark::DoNotOptimize(edt->getDistance(octomap::point3d(p.x(), p.y(), p.z())));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_DynamicEdtLookup);

/// Exact clearance at cap = range(0) / 10 m; range(1) = 0 uniform points, 1 points near obstacles.
void BM_DistanceToOccupied(benchmark::State& state) {
  const auto& grid = environment().occupancy();
  const double cap = static_cast<double>(state.range(0)) / 10.0;
  const auto points = state.range(1) == 0 ? uniformPoints(4096, 3) : nearObstaclePoints(4096, 3);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(grid.distanceToOccupied(points[i], cap));
    i = (i + 1) & 4095;
  }
}
BENCHMARK(BM_DistanceToOccupied)
    ->ArgNames({"cap_dm", "near"})
    ->Args({5, 0})->Args({10, 0})->Args({20, 0})->Args({60, 0})
    ->Args({5, 1})->Args({10, 1})->Args({20, 1})->Args({60, 1});

/// segmentFree on 5 m segments starting anywhere in the bounds (range(0) = 1: starting near obstacles).
void BM_SegmentFree(benchmark::State& state) {
  const Environment& env = environment();
  auto starts = state.range(0) == 0 ? uniformPoints(1024, 4) : nearObstaclePoints(1024, 4);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> ends(starts.size());
  for (std::size_t i = 0; i < starts.size(); ++i) {
    starts[i] = starts[i].cwiseMax(env.bounds().min).cwiseMin(env.bounds().max);
    ends[i] = (starts[i] + 5.0 * Vec3(g(rng), g(rng), g(rng)).normalized())
                  .cwiseMax(env.bounds().min)
                  .cwiseMin(env.bounds().max);
  }
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(env.segmentFree(starts[i], ends[i]));
    i = (i + 1) & 1023;
  }
}
BENCHMARK(BM_SegmentFree)->ArgName("near")->Arg(0)->Arg(1);

// ------------------------------------------------------------------------------------- memory report (fork)

/// VmHWM and VmRSS of this process, in MB.
void readMemory(double& hwm, double& rss) {
  std::ifstream status("/proc/self/status");
  std::string line;
  hwm = rss = -1;
  while (std::getline(status, line)) {
    if (line.rfind("VmHWM:", 0) == 0) hwm = std::stod(line.substr(6)) / 1024.0;
    if (line.rfind("VmRSS:", 0) == 0) rss = std::stod(line.substr(6)) / 1024.0;
  }
}

struct Outcome {
  double ms = 0.0;      ///< the wall time that matters, measured by the work itself
  double cpu_ms = 0.0;  ///< the CPU time (user + system) of the same part
  std::string extra;   ///< anything else worth printing
};

/// Runs `work` once in a fresh child process and prints its time and the child's peak resident set (VmHWM read
/// right after the work; a forked child starts from the parent's resident set, printed as "at start").
template <typename Work>
void inChild(const std::string& name, Work work) {
  int fds[2];
  if (pipe(fds) != 0) return;
  std::fflush(stdout);
  const pid_t pid = fork();
  if (pid == 0) {
    close(fds[0]);
    double hwm0, rss0;
    readMemory(hwm0, rss0);
    const Outcome outcome = work();
    double hwm, rss;
    readMemory(hwm, rss);
    char line[600];
    const int n = std::snprintf(line, sizeof line,
                                "%-28s %7.1f ms wall %7.1f ms CPU  peak RSS %6.1f MB (at start %4.1f MB)  %s\n",
                                name.c_str(), outcome.ms, outcome.cpu_ms, hwm, rss0, outcome.extra.c_str());
    if (write(fds[1], line, static_cast<std::size_t>(n)) != n) _exit(1);
    _exit(0);
  }
  close(fds[1]);
  char buffer[600];
  ssize_t n;
  while ((n = read(fds[0], buffer, sizeof buffer)) > 0) std::fwrite(buffer, 1, static_cast<std::size_t>(n), stdout);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double cpuMs() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return (u.ru_utime.tv_sec + u.ru_stime.tv_sec) * 1e3 + (u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e3;
}

void memoryReport() {
  std::printf("map_test_3, region = occupied extent grown by %.0f m; each line is one run in a fresh process\n",
              kMaxDistance);
  for (double resolution : {1.0, 0.5}) {
    const std::string r = resolution == 1.0 ? "1 m" : "0.5 m";
    inChild("arena Environment " + r, [&] {
      const VoxelMap& m = map();  // loaded before the clock starts
      const double c0 = cpuMs();
      const auto t0 = std::chrono::steady_clock::now();
      const Environment env(m, sceneSettings(resolution));
      Outcome o;
      o.ms = msSince(t0);
      o.cpu_ms = cpuMs() - c0;
      char extra[160];
      std::snprintf(extra, sizeof extra, "grid + field; field %.1f MB, %d x %d x %d nodes",
                    env.field().memoryBytes() / 1e6, env.field().dims().x(), env.field().dims().y(),
                    env.field().dims().z());
      o.extra = extra;
      return o;
    });
    inChild("DynamicEDT3D " + r, [&] {
      const auto t0 = std::chrono::steady_clock::now();
      const auto tree = octree(resolution);
      const double tree_ms = msSince(t0);
      const double c1 = cpuMs();
      const auto t1 = std::chrono::steady_clock::now();
      const auto edt = buildDynamicEdt(tree.get());
      Outcome o;
      o.ms = msSince(t1);
      o.cpu_ms = cpuMs() - c1;
      char extra[160];
      std::snprintf(extra, sizeof extra, "constructor + update(); the %s octree (%.0f ms to make) not timed",
                    r.c_str(), tree_ms);
      o.extra = extra;
      return o;
    });
  }
  // Accuracy of DynamicEDT3D at 0.5 m against the exact clearance (the arena grid, itself checked by tests).
  inChild("DynamicEDT3D 0.5 m accuracy", [&] {
    const auto tree = octree(0.5);
    const auto edt = buildDynamicEdt(tree.get());
    const Environment& env = environment();
    double worst_over = 0.0;
    double worst_under = 0.0;
    double worst_field = 0.0;
    int n = 0;
    for (const Vec3& p : nearObstaclePoints(20000, 9)) {
      const double exact = env.exactClearance(p, kMaxDistance);
      if (exact <= 0.0 || exact >= kMaxDistance - 1.0) continue;
      const double d = edt->getDistance(octomap::point3d(p.x(), p.y(), p.z()));
      worst_over = std::max(worst_over, d - exact);
      worst_under = std::max(worst_under, exact - d);
      worst_field = std::max(worst_field, std::abs(env.field().distance(p) - exact));
      ++n;
    }
    Outcome o;
    char extra[200];
    std::snprintf(extra, sizeof extra,
                  "%d free points within 5 m: DynamicEDT3D up to %.3f m above / %.3f m below exact; arena 0.5 m "
                  "trilinear |error| up to %.3f m",
                  n, worst_over, worst_under, worst_field);
    o.extra = extra;
    return o;
  });
}

}  // namespace

int main(int argc, char** argv) {
  bool report = false;
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--memory_report") == 0) {
      report = true;
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  if (report) memoryReport();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
