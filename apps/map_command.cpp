// `arena map`: maps from your own scans (docs/maps.md).
//   arena map import CLOUD [CLOUD ...] --resolution R [--crop xmin,ymin,zmin,xmax,ymax,zmax] [--classes 2,14]
//                    [--max-gap M] -o MAP.bt        writes MAP.bt and its sidecar MAP.yaml (offset, CRS, sources)
//   arena map info MAP.bt                           extent, resolution, voxel counts, memory (and the sidecar's)
//   arena map zones MAP.bt [--kinds conductor,pylon,pole] -o zones.yaml   non-insertion zones found in the voxels
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/environment/point_cloud_import.hpp"
#include "arena/environment/zone_detection.hpp"
#include "command_registry.hpp"

namespace {

using namespace arena;

/// "a,b,c,..." as numbers; InvalidInput naming the option otherwise.
std::vector<double> parseNumbers(const std::string& text, const std::string& option, std::size_t count) {
  std::string cleaned = text;
  for (char& c : cleaned)
    if (c == ',') c = ' ';
  std::istringstream in(cleaned);
  std::vector<double> values;
  double v;
  while (in >> v) values.push_back(v);
  bool finite = true;
  for (double x : values) finite = finite && std::isfinite(x);
  if (!in.eof() || values.size() != count || !finite) {
    throw InvalidInput(option + " = '" + text + "': must be " + std::to_string(count) + " numbers separated by commas");
  }
  return values;
}

struct ImportArgs {
  std::vector<std::string> clouds;
  std::string output, crop, classes;
  ImportOptions options;
  bool no_ray_cast = false;
};

void runImport(ImportArgs a) {
  if (!a.crop.empty()) {
    const std::vector<double> v = parseNumbers(a.crop, "--crop", 6);
    a.options.crop = Box3{Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5])};
  }
  if (!a.classes.empty() && a.classes != "all-but-noise") {
    if (a.classes == "all") {
      for (int c = 0; c < 256; ++c) a.options.classes.push_back(c);
    } else {
      std::string cleaned = a.classes;
      for (char& c : cleaned)
        if (c == ',') c = ' ';
      std::istringstream in(cleaned);
      std::string token;
      while (in >> token) {
        std::size_t used = 0;
        int c = -1;
        try {
          c = std::stoi(token, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != token.size() || c < 0 || c > 255) {
          throw InvalidInput("--classes = '" + a.classes + "': '" + token + "' is not a LAS class (0..255)");
        }
        a.options.classes.push_back(c);
      }
    }
  }
  a.options.ray_cast = !a.no_ray_cast;
  const ImportResult result = importPointClouds(a.clouds, a.options);
  saveOctomap(result.map, a.output);
  const std::string sidecar = sidecarPathFor(a.output);
  writeMapSidecar(result, a.options, a.output, sidecar);
  std::printf("%s: %zu occupied voxels of %s m (%zu from %llu points, %zu added by the gap rule in %zu bridges)",
              a.output.c_str(), result.map.occupied.size(), describe(result.map.resolution).c_str(),
              result.voxels_from_points, static_cast<unsigned long long>(result.points_used), result.gaps.added,
              result.gaps.bridges);
  if (!result.map.known_free.empty()) std::printf(", %zu free from %zu rays", result.map.known_free.size(), result.rays);
  std::printf("\n%s: offset [%s, %s, %s]", sidecar.c_str(), describe(result.offset.x()).c_str(),
              describe(result.offset.y()).c_str(), describe(result.offset.z()).c_str());
  if (result.epsg) std::printf(", EPSG %d", *result.epsg);
  else if (!result.crs_wkt.empty()) std::printf(", CRS in WKT");
  std::printf("\n");
}

void runInfo(const std::string& path) {
  const VoxelMap map = loadOctomap(path);
  const Box3 extent = map.occupiedExtent();
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  const Vec3 size = extent.size();
  const double cells = (size.x() / map.resolution) * (size.y() / map.resolution) * (size.z() / map.resolution);
  std::printf("%s: Octomap, resolution %s m, %.2f MB on disk\n", path.c_str(), describe(map.resolution).c_str(),
              ec ? 0.0 : static_cast<double>(bytes) / 1e6);
  std::printf("extent: [%s, %s] x [%s, %s] x [%s, %s] m (%s x %s x %s m)\n", describe(extent.min.x()).c_str(),
              describe(extent.max.x()).c_str(), describe(extent.min.y()).c_str(), describe(extent.max.y()).c_str(),
              describe(extent.min.z()).c_str(), describe(extent.max.z()).c_str(), describe(size.x()).c_str(),
              describe(size.y()).c_str(), describe(size.z()).c_str());
  std::printf("voxels: %zu occupied, %zu known free (%.2f %% of the extent's %.0f voxels occupied)\n",
              map.occupied.size(), map.known_free.size(), 100.0 * static_cast<double>(map.occupied.size()) / cells, cells);
  // What arena holds: the voxel lists (12 bytes a voxel) and the planner's occupancy bitset over the extent.
  std::printf("memory: %.2f MB of voxel lists, %.2f MB of occupancy grid over the extent\n",
              static_cast<double>(map.occupied.size() + map.known_free.size()) * sizeof(Index3) / 1e6, cells / 8.0 / 1e6);
  const std::string sidecar = sidecarPathFor(path);
  if (std::filesystem::exists(sidecar, ec)) {
    const MapSidecar s = readMapSidecar(sidecar);
    std::printf("sidecar %s: offset [%s, %s, %s] (map point = cloud point - offset), %llu points from %zu file(s)",
                sidecar.c_str(), describe(s.offset.x()).c_str(), describe(s.offset.y()).c_str(),
                describe(s.offset.z()).c_str(), static_cast<unsigned long long>(s.points), s.sources.size());
    if (s.epsg) std::printf(", EPSG %d", *s.epsg);
    else if (!s.crs_wkt.empty()) std::printf(", CRS in WKT");
    else std::printf(", no CRS declared");
    std::printf("\n");
  }
}

struct ZonesArgs {
  std::string map, kinds = "conductor,pylon,pole", output;
};

void runZones(const ZonesArgs& a) {
  ZoneDetectionOptions options;
  options.conductors = options.pylons = options.poles = false;
  std::string cleaned = a.kinds;
  for (char& c : cleaned)
    if (c == ',') c = ' ';
  std::istringstream in(cleaned);
  std::string kind;
  while (in >> kind) {
    if (kind == "conductor") options.conductors = true;
    else if (kind == "pylon") options.pylons = true;
    else if (kind == "pole") options.poles = true;
    else throw InvalidInput("--kinds = '" + a.kinds + "': '" + kind + "' is not conductor, pylon or pole");
  }
  const VoxelMap map = loadOctomap(a.map);
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<DetectedZone> zones = detectZones(map, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::size_t counts[3] = {0, 0, 0};
  for (const DetectedZone& z : zones) ++counts[z.kind == "conductor" ? 0 : z.kind == "pylon" ? 1 : 2];
  const std::string text = zonesYaml(
      zones, {"Non-insertion zones found in " + a.map + " by `arena map zones` (docs/maps.md, \"Zones found "
              "automatically\"): " + std::to_string(counts[0]) + " conductors, " + std::to_string(counts[1]) +
              " pylons, " + std::to_string(counts[2]) + " poles.",
              "Each conductor's comment is its fitted catenary; merge the list into a scenario's zones, or write "
              "`zones: auto` there."});
  std::ofstream out(a.output, std::ios::trunc);
  if (!out) throw InvalidInput("-o = '" + a.output + "': cannot be opened for writing");
  out << text;
  if (!out) throw InvalidInput("-o = '" + a.output + "': writing failed");
  std::printf("%s: %zu conductors, %zu pylons, %zu poles (%.2f s)\n", a.output.c_str(), counts[0], counts[1],
              counts[2], seconds);
}

const arena::cli::RegisterCommand registered("map", [](CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("map", "Maps from point clouds: import a scan, describe a map, find its zones");
  cmd->require_subcommand(1);

  auto args = std::make_shared<ImportArgs>();
  CLI::App* import = cmd->add_subcommand(
      "import", "Voxelise LAS/PLY/PCD/XYZ point clouds into an Octomap in a local frame, with a sidecar MAP.yaml");
  import->add_option("clouds", args->clouds, "Point cloud files (.las, .ply, .pcd, .xyz/.csv/.txt)")->required();
  import->add_option("--resolution", args->options.resolution, "Voxel edge, m")->required()->check(cli::kPositive);
  import->add_option("--crop", args->crop, "Keep the points in xmin,ymin,zmin,xmax,ymax,zmax (cloud coordinates)");
  import->add_option("--classes", args->classes,
                     "LAS classes kept, e.g. 1,2,14; 'all'; default: all but noise (7 and 18)");
  import->add_option("--max-gap", args->options.gap_rule.max_gap,
                     "Longest gap along a thin structure that is closed, m (0: none)")
      ->check(cli::kNonNegative)
      ->capture_default_str();
  import->add_flag("--no-ray-cast", args->no_ray_cast, "Do not mark free space along rays from sensor origins");
  import->add_option("-o,--output", args->output, "The Octomap to write (MAP.bt; the sidecar is MAP.yaml)")->required();
  import->callback([args] { runImport(*args); });

  auto map_file = std::make_shared<std::string>();
  CLI::App* info = cmd->add_subcommand("info", "Extent, resolution, voxel counts and memory of an Octomap");
  info->add_option("map", *map_file, "MAP.bt")->required();
  info->callback([map_file] { runInfo(*map_file); });

  auto zones = std::make_shared<ZonesArgs>();
  CLI::App* detect = cmd->add_subcommand(
      "zones", "Non-insertion zones found in an unlabelled map: conductors (with their catenaries), pylons, poles");
  detect->add_option("map", zones->map, "MAP.bt")->required();
  detect->add_option("--kinds", zones->kinds, "Which kinds: conductor,pylon,pole")->capture_default_str();
  detect->add_option("-o,--output", zones->output, "zones.yaml (a scenario's zones: list)")->required();
  detect->callback([zones] { runZones(*zones); });
});

}  // namespace
