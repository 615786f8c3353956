#include "arena/environment/environment.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <vector>

#include "arena/core/error.hpp"

namespace arena {

namespace {

/// Clearances within this of the robot radius count as collisions; sphere tracing never steps less than this.
constexpr double kContactTolerance = 1e-4;
/// Sphere-tracing steps below this fraction of the lookahead are replaced by an exact check of the next
/// lookahead (Environment::segmentFree).
constexpr double kGrazingFraction = 0.25;

void validateSettings(const EnvironmentSettings& s) {
  require(std::isfinite(s.robot_radius) && s.robot_radius > 0.0, "robot_radius", s.robot_radius, "must be positive");
  require(std::isfinite(s.field_resolution) && s.field_resolution > 0.0, "field_resolution", s.field_resolution,
          "must be positive");
  require(std::isfinite(s.field_max_distance) && s.field_max_distance > 0.0, "field_max_distance",
          s.field_max_distance, "must be positive");
  require(s.threads >= 1, "threads", s.threads, "must be at least 1");
  if (!s.bounds.min.allFinite() || !s.bounds.max.allFinite() || !s.bounds.valid()) {
    throw InvalidInput("bounds = " + toString(s.bounds) + ": must be finite with min < max on every axis");
  }
}

/// The region of the grid and of the field: the bounds grown by the field's reach (and at least by the robot
/// radius, so that every cube that can touch the robot inside the bounds is in the grid).
Box3 gridRegion(const EnvironmentSettings& s) {
  return s.bounds.expanded(std::max(s.field_max_distance, s.robot_radius));
}

/// Everything checked before any grid is built: the settings, the field resolution against the map, the zones.
const EnvironmentSettings& checked(const VoxelMap& map, const EnvironmentSettings& s,
                                   const std::vector<OrientedBox>& zones) {
  validateSettings(s);
  require(std::isfinite(map.resolution) && map.resolution > 0.0,
          map.source.empty() ? std::string("map resolution") : "map '" + map.source + "' resolution", map.resolution,
          "must be positive");
  for (std::size_t i = 0; i < zones.size(); ++i) zones[i].validate("zones[" + std::to_string(i) + "]");
  require(voxelFraction(map.resolution, s.field_resolution) > 0, "field_resolution", s.field_resolution,
          "must be the map resolution " + describe(map.resolution) + " divided by an integer from 1 to 1024");
  // Before the occupancy grid, whose region it grows: a huge reach would otherwise fail there, unnamed.
  const double reach_limit = DistanceField::kMaxNodesToMaxDistance * s.field_resolution;
  require(s.field_max_distance <= reach_limit, "field_max_distance", s.field_max_distance,
          "must be at most " + describe(DistanceField::kMaxNodesToMaxDistance) + " field nodes (" +
              describe(reach_limit) + " m at field_resolution " + describe(s.field_resolution) + " m)");
  return s;
}

/// The occupancy grid over gridRegion(s); its errors say which settings grew the region.
OccupancyGrid gridOver(const VoxelMap& map, const EnvironmentSettings& s) {
  try {
    return OccupancyGrid(map, gridRegion(s), s.unknown_space);
  } catch (const InvalidInput& e) {
    throw InvalidInput(std::string(e.what()) + " (bounds grown by max(field_max_distance, robot_radius) = " +
                       describe(std::max(s.field_max_distance, s.robot_radius)) + " m)");
  }
}

}  // namespace

Environment::Environment(const VoxelMap& map, const EnvironmentSettings& settings, std::vector<OrientedBox> zones)
    : settings_(checked(map, settings, zones)),
      occupancy_(gridOver(map, settings_)),
      field_(occupancy_, gridRegion(settings_), settings_.field_resolution, settings_.field_max_distance,
             settings_.threads),
      zones_(std::move(zones)) {}

bool Environment::pointFree(const Vec3& p) const {
  return settings_.bounds.contains(p) && occupancy_.sphereFree(p, settings_.robot_radius);
}

bool Environment::segmentFree(const Vec3& a, const Vec3& b) const {
  // The bounds are convex: the segment is inside iff both ends are.
  if (!settings_.bounds.contains(a) || !settings_.bounds.contains(b)) return false;
  const double radius = settings_.robot_radius;
  const Vec3 delta = b - a;
  const double length = delta.norm();
  // Sphere tracing: at p with clearance c > radius, every point within c - radius of p keeps a clearance of at
  // least radius (the distance is 1-Lipschitz), so the trace may jump that far; no part of [a, b] is skipped.
  // The field's lower bound (rigorous) gives long jumps for free; the exact clearance decides near obstacles.
  // Where the segment grazes an obstacle the jumps shrink to the gap (a rope pulled tight around a corner
  // grazes it: one env7 seeding spent 1.6-2.0 s there); then the next `lookahead` of the segment is checked at once
  // by its exact distance to the voxels.
  const double lookahead = std::max(radius, occupancy_.voxelSize());
  const double need = radius + kContactTolerance;
  double s = 0.0;  // arc length from a
  while (true) {
    const Vec3 p = length > 0.0 ? Vec3(a + delta * (s / length)) : a;
    const double remaining = length - s;
    double step = field_.lowerBound(p) - radius;
    if (step < kContactTolerance) {
      const double cap = radius + std::min(lookahead, remaining) + 2.0 * kContactTolerance;
      const double clearance = occupancy_.distanceToOccupied(p, cap);
      if (clearance < need) return false;
      step = clearance - radius;
      if (step < kGrazingFraction * lookahead && step < remaining) {
        step = std::min(lookahead, remaining);
        const Vec3 q = a + delta * ((s + step) / length);
        if (occupancy_.segmentDistanceToOccupied(p, q, need) < need) return false;
      }
    }
    if (step >= remaining) return true;
    s += step;
  }
}

bool Environment::mayConnect(const Vec3& a, const Vec3& b) const {
  const double h = field_.resolution();
  const Index3 dims = field_.dims();
  const Vec3 origin = field_.region().min;
  const auto cellOf = [&](const Vec3& p) {
    Index3 c;
    for (int k = 0; k < 3; ++k)
      c[k] = std::clamp(static_cast<int>(std::lround((p[k] - origin[k]) / h)), 0, dims[k] - 1);
    return c;
  };
  // The node range whose cubes meet the bounds.
  const Box3& B = settings_.bounds;
  Index3 lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::clamp(static_cast<int>(std::ceil((B.min[k] - origin[k]) / h - 0.5)), 0, dims[k] - 1);
    hi[k] = std::clamp(static_cast<int>(std::floor((B.max[k] - origin[k]) / h + 0.5)), 0, dims[k] - 1);
  }
  // A cube may hold a free point when d(n) + (√3/2) h reaches the radius (less a margin for the field's float
  // values).
  const double need = settings_.robot_radius - 0.5 * std::sqrt(3.0) * h - 1e-5;
  const std::size_t nx = dims.x(), ny = dims.y(), count = nx * ny * static_cast<std::size_t>(dims.z());
  if (count > std::numeric_limits<std::uint32_t>::max()) return true;
  const auto index = [&](const Index3& c) { return (static_cast<std::size_t>(c.z()) * ny + c.y()) * nx + c.x(); };
  // open[i]: node i's cube meets the bounds, may hold a free point and has not been reached yet.
  std::vector<unsigned char> open(count, 0);
  for (int z = lo.z(); z <= hi.z(); ++z)
    for (int y = lo.y(); y <= hi.y(); ++y)
      for (int x = lo.x(); x <= hi.x(); ++x) open[index(Index3(x, y, z))] = field_.node(x, y, z) >= need;
  const std::size_t from = index(cellOf(a)), to = index(cellOf(b));
  if (!open[from] || !open[to]) return true;  // an end is not free: nothing to prove here
  // Breadth-first over linear node indices (4 bytes each in the queue).
  std::vector<std::uint32_t> queue{static_cast<std::uint32_t>(from)};
  open[from] = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t i = queue[head];
    if (i == to) return true;
    const Index3 c(static_cast<int>(i % nx), static_cast<int>((i / nx) % ny), static_cast<int>(i / (nx * ny)));
    const Index3 n0 = (c - Index3(1, 1, 1)).cwiseMax(lo), n1 = (c + Index3(1, 1, 1)).cwiseMin(hi);
    for (int z = n0.z(); z <= n1.z(); ++z)
      for (int y = n0.y(); y <= n1.y(); ++y) {
        const std::size_t row = (static_cast<std::size_t>(z) * ny + y) * nx;
        for (int x = n0.x(); x <= n1.x(); ++x) {
          if (!open[row + x]) continue;
          open[row + x] = 0;
          queue.push_back(static_cast<std::uint32_t>(row + x));
        }
      }
  }
  return false;
}

double Environment::nearestZoneDistance(const Vec3& p, int* zone_index) const {
  double best = std::numeric_limits<double>::infinity();
  int index = -1;
  for (std::size_t i = 0; i < zones_.size(); ++i) {
    const double d = zones_[i].signedDistance(p);
    if (d < best) {
      best = d;
      index = static_cast<int>(i);
    }
  }
  if (zone_index) *zone_index = index;
  return best;
}

}  // namespace arena
