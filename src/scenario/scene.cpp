#include "arena/scenario/scene.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

#include "arena/core/error.hpp"
#include "arena/format/csv.hpp"

namespace arena::scenario {

namespace {

constexpr double kPi = 3.14159265358979323846;


/// Metres for messages: to the millimetre, shortest form.
std::string metres(double v) { return formatNumber(std::round(v * 1e3) / 1e3); }

std::string formatPoint(const Vec3& p) { return "(" + metres(p.x()) + ", " + metres(p.y()) + ", " + metres(p.z()) + ")"; }

}  // namespace

double roundTo(double value, double step) {
  const double inverse = std::round(1.0 / step);
  return std::round(value * inverse) / inverse;
}

std::string shellWord(const std::string& word) {
  const bool safe = !word.empty() && word.find_first_not_of(
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789._-+/,=") == std::string::npos;
  if (safe) return word;
  std::string out = "'";
  for (const char c : word) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

std::string kindName(ObjectKind kind) {
  switch (kind) {
    case ObjectKind::ground: return "ground";
    case ObjectKind::pylon: return "pylon";
    case ObjectKind::conductor: return "conductor";
    case ObjectKind::ground_wire: return "ground_wire";
    case ObjectKind::tree: return "tree";
    case ObjectKind::building: return "building";
    case ObjectKind::frame: return "frame";
    case ObjectKind::scaffold: return "scaffold";
    case ObjectKind::crane: return "crane";
    case ObjectKind::hoist_line: return "hoist_line";
    case ObjectKind::fence: return "fence";
    case ObjectKind::material: return "material";
  }
  return "unknown";
}

VoxelMap Scene::map() const {
  VoxelSet all(resolution);
  for (const SceneObject& object : objects) all.merge(object.voxels);
  VoxelMap map;
  map.resolution = resolution;
  map.occupied = all.sorted();
  map.source = name.empty() ? "generated scene" : name;
  return map;
}

int Scene::find(const std::string& label) const {
  for (std::size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].label == label) return static_cast<int>(i);
  }
  return -1;
}

void CommonOptions::validate() const {
  require(std::isfinite(resolution) && resolution >= 0.25 && resolution <= 1.0, "--resolution", resolution,
          "must lie in [0.25, 1] m (the voxel size of a LiDAR map)");
  require(std::isfinite(robot_radius) && robot_radius > 0.0, "--robot-radius", robot_radius, "must be positive (m)");
  require(std::isfinite(clearance) && clearance >= 2.0 * robot_radius, "--clearance", clearance,
          "must be at least twice the robot radius (" + describe(2.0 * robot_radius) + " m)");
  require(std::isfinite(zone_margin) && zone_margin >= 0.0, "--zone-margin", zone_margin, "must be >= 0 (m)");
  if (start) require(start->allFinite(), "--start", formatPoint(*start), "must be finite");
  if (goal) require(goal->allFinite(), "--goal", formatPoint(*goal), "must be finite");
}

double Random::uniform(double lo, double hi) {
  const double u = static_cast<double>(engine_() >> 11) * 0x1.0p-53;  // [0, 1) with 53 random bits
  return lo + (hi - lo) * u;
}

int Random::integer(int lo, int hi) {
  if (hi <= lo) return lo;
  const std::uint64_t range = static_cast<std::uint64_t>(static_cast<std::int64_t>(hi) - lo) + 1;
  // Rejection of the incomplete last block: unbiased and fully specified.
  const std::uint64_t limit = std::numeric_limits<std::uint64_t>::max() - std::numeric_limits<std::uint64_t>::max() % range;
  std::uint64_t x;
  do {
    x = engine_();
  } while (x >= limit);
  return static_cast<int>(lo + static_cast<std::int64_t>(x % range));
}

OrientedBox enclosingZone(const std::string& label, std::vector<SceneObject*> objects, double yaw_deg,
                          double pitch_deg, double margin, int zone_index) {
  require(!objects.empty(), "zone '" + label + "'", 0, "encloses no object");
  require(std::isfinite(margin) && margin >= 0.0, "zone margin", margin, "must be >= 0 (m)");
  OrientedBox box = OrientedBox::fromYawPitchRoll(label, Vec3::Zero(), Vec3::Ones(), yaw_deg * kPi / 180.0,
                                                  pitch_deg * kPi / 180.0, 0.0);
  const Eigen::Matrix3d rt = box.rotation.transpose();
  const double r = objects.front()->voxels.resolution();
  // A cube of centre c spans R^T c +- |R^T| (r/2, r/2, r/2) in the box frame.
  const Vec3 cube_half = rt.cwiseAbs() * Vec3::Constant(0.5 * r);
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (SceneObject* object : objects) {
    require(!object->voxels.empty(), "zone '" + label + "' object '" + object->label + "'", 0, "has no voxel");
    for (const Index3& v : object->voxels.sorted()) {
      const Vec3 q = rt * object->voxels.center(v);
      lo = lo.cwiseMin(q - cube_half);
      hi = hi.cwiseMax(q + cube_half);
    }
    object->zone = zone_index;
  }
  const Vec3 center_world = box.rotation * (0.5 * (lo + hi));
  for (int a = 0; a < 3; ++a) box.center[a] = roundTo(center_world[a], 1e-3);
  const Vec3 c = rt * box.center;
  for (int a = 0; a < 3; ++a) {
    const double half = std::max(hi[a] - c[a], c[a] - lo[a]) + margin;
    box.half_extents[a] = (std::ceil(half * 1e3) + 1.0) / 1e3;
  }
  return box;
}

std::string waypointProblem(const Scene& scene, const OccupancyGrid& grid, const Vec3& p, double min_clearance,
                            double zone_margin) {
  if (!p.allFinite()) return "is not finite";
  const Box3 inner = scene.bounds.expanded(-scene.robot_radius);
  if (!inner.contains(p)) {
    return "lies outside the planning bounds shrunk by the robot radius, [" + formatPoint(inner.min) + ", " +
           formatPoint(inner.max) + "]";
  }
  for (const SceneObject& object : scene.objects) {
    for (const OrientedBox& solid : object.solids) {
      if (solid.signedDistance(p) < scene.robot_radius) {
        return "lies inside " + kindName(object.kind) + " '" + object.label + "'";
      }
    }
  }
  for (const OrientedBox& zone : scene.zones) {
    const double d = zone.signedDistance(p);
    if (d <= 0.0) return "lies inside the non-insertion zone '" + zone.label + "'";
    if (d < zone_margin) {
      return "lies " + metres(d) + " m from the non-insertion zone '" + zone.label + "' (less than " +
             metres(zone_margin) + " m)";
    }
  }
  const double clearance = grid.distanceToOccupied(p, min_clearance);
  if (clearance < min_clearance) {
    return "has " + metres(clearance) + " m of clearance to the nearest occupied voxel, less than " +
           metres(min_clearance) + " m";
  }
  return "";
}

Vec3 placeWaypoint(const Scene& scene, const OccupancyGrid& grid, const Vec3& preferred, double min_clearance,
                   double zone_margin, double search_radius, const std::string& what) {
  constexpr double kStep = 0.5;
  const Vec3 origin(roundTo(preferred.x(), 0.1), roundTo(preferred.y(), 0.1), roundTo(preferred.z(), 0.1));
  // Offsets by weighted distance (vertical counts double), ties broken by the offset itself: a fixed order.
  // Shells of growing radius, so that the usual case (a valid point close by) sorts few offsets.
  double inner = -1.0;
  for (const double radius : {2.0, 5.0, 10.0, search_radius}) {
    if (radius <= inner) continue;
    const int n = static_cast<int>(std::ceil(std::min(radius, search_radius) / kStep));
    const double inner_w = inner < 0.0 ? -1.0 : (inner / kStep) * (inner / kStep);
    std::vector<std::tuple<int, int, int, int>> offsets;  // (weighted squared norm, dz, dy, dx)
    for (int dz = -n / 2; dz <= n / 2; ++dz)
      for (int dy = -n; dy <= n; ++dy)
        for (int dx = -n; dx <= n; ++dx) {
          const int w = dx * dx + dy * dy + 4 * dz * dz;
          if (w <= n * n && w > inner_w) offsets.emplace_back(w, dz, dy, dx);
        }
    std::sort(offsets.begin(), offsets.end());
    for (const auto& [w, dz, dy, dx] : offsets) {
      (void)w;
      Vec3 p = origin + kStep * Vec3(dx, dy, dz);
      for (int a = 0; a < 3; ++a) p[a] = roundTo(p[a], 1e-3);
      if (waypointProblem(scene, grid, p, min_clearance, zone_margin).empty()) return p;
    }
    inner = n * kStep;
    if (radius >= search_radius) break;
  }
  throw InvalidInput(what + ": no point within " + describe(search_radius) + " m of " + formatPoint(origin) +
                     " has " + describe(min_clearance) + " m of clearance outside every zone and solid (" +
                     waypointProblem(scene, grid, origin, min_clearance, zone_margin) + ")");
}

void placeStartAndGoal(Scene& scene, const CommonOptions& options, const Vec3& preferred_start,
                       const Vec3& preferred_goal) {
  const double reach = std::max(options.clearance, 2.0 * options.robot_radius) + 1.0;
  const OccupancyGrid grid(scene.map(), scene.bounds.expanded(reach));
  const auto choose = [&](const std::optional<Vec3>& given, const Vec3& preferred, const std::string& option) {
    if (given) {
      const std::string problem = waypointProblem(scene, grid, *given, 2.0 * options.robot_radius, 0.0);
      if (!problem.empty()) throw InvalidInput(option + " = " + formatPoint(*given) + ": " + problem);
      return *given;
    }
    return placeWaypoint(scene, grid, preferred, options.clearance, options.zone_margin, 25.0,
                         option.substr(2) + " (generated)");
  };
  scene.start = {choose(options.start, preferred_start, "--start"), 0.0};
  scene.goal = {choose(options.goal, preferred_goal, "--goal"), 0.0};
  require((scene.goal.position - scene.start.position).norm() >= 1.0, "--goal", formatPoint(scene.goal.position),
          "lies less than 1 m from the start");
}

ScenarioDocument toScenarioDocument(const Scene& scene, const std::string& map_file,
                                    const std::vector<std::string>& header_comments) {
  ScenarioDocument d;
  d.header_comments = header_comments;
  d.name = scene.name;
  d.description = scene.description;
  d.map_file = map_file;
  d.bounds = scene.bounds;
  d.robot_radius = scene.robot_radius;
  // The schema wants voxel size / k with k a power of two; the finest of those not above 0.5 m (the paper's).
  d.field_resolution = scene.resolution;
  while (d.field_resolution > 0.5 + 1e-12) d.field_resolution *= 0.5;
  d.field_max_distance = 6.0;
  d.start = scene.start;
  d.goal = scene.goal;
  d.zones = scene.zones;
  d.seed = scene.seed;
  return d;
}

}  // namespace arena::scenario
