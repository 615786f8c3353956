// The import of a large scan: a generated 1 km power-line corridor (8 spans of 125 m) as a LAS file of some 50
// million LiDAR-like points (3 cm noise, 20 % wire dropouts, at UTM-like coordinates), then `arena map import` on
// it as a separate process, timed, with its peak memory (wait4's ru_maxrss).
//   bench_map_import --arena build/arena [--points 50000000] [--resolution 0.25] [--runs 3] [--work /tmp/dir]
// The LAS file is kept in the work folder and reused when it is there.
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "arena/format/point_cloud.hpp"
#include "arena/scenario/powerline.hpp"
#include "arena/scenario/scene_cloud.hpp"

extern char** environ;

int main(int argc, char** argv) {
  std::string arena, work = "/tmp/arena_bench_map_import";
  double points = 5e7, resolution = 0.25, import_resolution = 0.25;
  int runs = 3;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    if (key == "--arena") arena = argv[i + 1];
    else if (key == "--points") points = std::atof(argv[i + 1]);
    else if (key == "--resolution") import_resolution = std::atof(argv[i + 1]);
    else if (key == "--runs") runs = std::atoi(argv[i + 1]);
    else if (key == "--work") work = argv[i + 1];
    else {
      std::fprintf(stderr, "unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (arena.empty()) {
    std::fprintf(stderr, "usage: bench_map_import --arena PATH/TO/arena [--points N] [--resolution R] [--runs N]\n");
    return 2;
  }
  std::filesystem::create_directories(work);
  const std::string las = work + "/corridor_" + std::to_string(static_cast<long long>(points)) + ".las";
  if (!std::filesystem::exists(las)) {
    arena::scenario::PowerlineOptions o;
    o.common.seed = 2024;
    o.common.resolution = resolution;
    o.spans = 8;
    o.span_length = 125;
    o.pylon_height = 30;
    o.trees = 60;
    o.terrain = 3;
    const auto t0 = std::chrono::steady_clock::now();
    const arena::scenario::Scene scene = arena::scenario::generatePowerline(o);
    std::size_t voxels = 0;
    for (const auto& object : scene.objects) voxels += object.curve.empty() ? object.voxels.size() : 0;
    arena::scenario::ScanNoise noise;
    noise.points_per_voxel = std::max(1, static_cast<int>(std::ceil(points / static_cast<double>(voxels))));
    arena::pointcloud::LasWriter writer(las, {0.001, 0.001, 0.001}, {600000, 5000000, 0});
    arena::scenario::sampleScene(scene, noise, arena::Vec3(612000, 5012000, 120),
                                 [&](const arena::pointcloud::Point& p) { writer.add(p); });
    writer.close();
    std::printf("generated %s: %llu points (%d per surface voxel of %zu), %.1f MB, in %.1f s\n", las.c_str(),
                static_cast<unsigned long long>(writer.count()), noise.points_per_voxel, voxels,
                static_cast<double>(std::filesystem::file_size(las)) / 1e6,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::vector<double> seconds, megabytes;
  const std::string out = work + "/corridor.bt";
  const std::string res = std::to_string(import_resolution);
  for (int run = 0; run < runs; ++run) {
    std::vector<std::string> args = {arena, "map", "import", las, "--resolution", res, "-o", out};
    std::vector<char*> argv_child;
    for (auto& a : args) argv_child.push_back(a.data());
    argv_child.push_back(nullptr);
    const auto t0 = std::chrono::steady_clock::now();
    pid_t pid = 0;
    if (posix_spawn(&pid, arena.c_str(), nullptr, nullptr, argv_child.data(), environ) != 0) {
      std::perror("posix_spawn");
      return 1;
    }
    int status = 0;
    rusage usage{};
    wait4(pid, &status, 0, &usage);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::fprintf(stderr, "arena map import failed (status %d)\n", status);
      return 1;
    }
    seconds.push_back(s);
    megabytes.push_back(static_cast<double>(usage.ru_maxrss) / 1024.0);
    std::printf("run %d: %.2f s, peak %.0f MB\n", run + 1, s, megabytes.back());
  }
  std::sort(seconds.begin(), seconds.end());
  std::sort(megabytes.begin(), megabytes.end());
  std::printf("median of %d: %.2f s, peak memory %.0f MB (import at %s m of %s, %.1f MB)\n", runs,
              seconds[seconds.size() / 2], megabytes[megabytes.size() / 2], res.c_str(), las.c_str(),
              static_cast<double>(std::filesystem::file_size(las)) / 1e6);
  return 0;
}
