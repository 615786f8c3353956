#include "arena/environment/environment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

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
  const double k = std::round(map.resolution / s.field_resolution);
  require(k >= 1.0 && k <= 1024.0 && std::abs(map.resolution / k - s.field_resolution) <= 1e-9, "field_resolution",
          s.field_resolution,
          "must be the map resolution " + describe(map.resolution) + " divided by an integer from 1 to 1024");
  return s;
}

}  // namespace

Environment::Environment(const VoxelMap& map, const EnvironmentSettings& settings, std::vector<OrientedBox> zones)
    : settings_(checked(map, settings, zones)),
      occupancy_(map, gridRegion(settings_), settings_.unknown_space),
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
