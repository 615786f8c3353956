#include "arena/environment/zone_detection.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "arena/core/error.hpp"
#include "environment/voxel_key_set.hpp"

namespace arena {

namespace {

using detail::VoxelKeySet;
constexpr double kPi = 3.14159265358979323846;
constexpr double kGroundCell = 2.0;  // m, the columns of the ground estimate

struct Piece {
  std::vector<Index3> voxels;
  Vec3 centroid = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();  // 3D line direction, unit
  Vec3 axis = Vec3::UnitX();       // horizontal unit direction
  Vec3 ends[2];                    // the voxel centres of least and largest s, metres
  double slope = 0.0;              // dz / ds of the line
};

struct Structure {
  std::vector<Index3> voxels;
  double bottom = 0.0, top = 0.0;  // m above the ground
  double ground_z = 0.0;           // m, the lowest ground under it
  bool attached = false;
};

/// Least-squares line through points: centroid and unit direction (largest principal axis).
std::pair<Vec3, Vec3> lineFit(const std::vector<Vec3>& points) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
  for (const Vec3& p : points) c += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(c);
  Vec3 d = solver.eigenvectors().col(2).normalized();
  if (d.x() < 0 || (d.x() == 0 && d.y() < 0)) d = -d;
  return {mean, d};
}

/// The horizontal principal direction of points (unit, z = 0), with x >= 0.
Vec3 horizontalAxis(const std::vector<Vec3>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Vec3& p : points) mean += p.head<2>();
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d c = Eigen::Matrix2d::Zero();
  for (const Vec3& p : points) c += (p.head<2>() - mean) * (p.head<2>() - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(c);
  Eigen::Vector2d d = solver.eigenvectors().col(1).normalized();
  if (d.x() < 0 || (d.x() == 0 && d.y() < 0)) d = -d;
  return Vec3(d.x(), d.y(), 0.0);
}

struct Catenary {
  double a = std::numeric_limits<double>::infinity(), s0 = 0.0, c = 0.0;
  double slope = 0.0, intercept = 0.0;  // for a straight fit (a infinite)
  double rms = 0.0;
  double at(double s) const {
    if (!std::isfinite(a)) return intercept + slope * s;
    return c + a * std::cosh((s - s0) / a);
  }
};

/// z(s) = c + a cosh((s - s0) / a) by Gauss-Newton from the least-squares parabola; a straight line when the
/// parabola does not sag (curvature below 1e-5 / m).
Catenary fitCatenary(const std::vector<double>& s, const std::vector<double>& z) {
  const std::size_t n = s.size();
  Catenary fit;
  Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
  Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
  double s_mean = 0;
  for (double v : s) s_mean += v;
  s_mean /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = s[i] - s_mean;
    const Eigen::Vector3d row(t * t, t, 1.0);
    normal += row * row.transpose();
    rhs += row * z[i];
  }
  const Eigen::Vector3d q = normal.ldlt().solve(rhs);  // z = q0 t^2 + q1 t + q2, t = s - mean
  const auto residual = [&](const Catenary& f) {
    double sum = 0;
    for (std::size_t i = 0; i < n; ++i) sum += (z[i] - f.at(s[i])) * (z[i] - f.at(s[i]));
    return std::sqrt(sum / static_cast<double>(n));
  };
  if (!(q[0] > 1e-5) || !q.allFinite()) {
    // Straight: the least-squares line.
    double st = 0, tt = 0, zm = 0;
    for (std::size_t i = 0; i < n; ++i) zm += z[i];
    zm /= static_cast<double>(n);
    for (std::size_t i = 0; i < n; ++i) {
      st += (s[i] - s_mean) * (z[i] - zm);
      tt += (s[i] - s_mean) * (s[i] - s_mean);
    }
    fit.slope = tt > 0 ? st / tt : 0.0;
    fit.intercept = zm - fit.slope * s_mean;
    fit.rms = residual(fit);
    return fit;
  }
  fit.a = 1.0 / (2.0 * q[0]);
  fit.s0 = s_mean - q[1] / (2.0 * q[0]);
  const double t0 = fit.s0 - s_mean;
  fit.c = q[0] * t0 * t0 + q[1] * t0 + q[2] - fit.a;
  double best = residual(fit);
  for (int iteration = 0; iteration < 20; ++iteration) {
    Eigen::Matrix3d jtj = Eigen::Matrix3d::Zero();
    Eigen::Vector3d jtr = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const double u = (s[i] - fit.s0) / fit.a;
      const double ch = std::cosh(u), sh = std::sinh(u);
      const Eigen::Vector3d j(ch - u * sh, -sh, 1.0);  // d/da, d/ds0, d/dc
      jtj += j * j.transpose();
      jtr += j * (z[i] - fit.at(s[i]));
    }
    const Eigen::Vector3d step = jtj.ldlt().solve(jtr);
    if (!step.allFinite()) break;
    Catenary next = fit;
    next.a += step[0];
    next.s0 += step[1];
    next.c += step[2];
    if (!(next.a > 0)) break;
    const double e = residual(next);
    if (!(e < best)) break;
    const bool converged = best - e < 1e-9;
    fit = next;
    best = e;
    if (converged) break;
  }
  fit.rms = best;
  return fit;
}

/// The box of frame `rotation` holding the voxel cubes (centres `cubes`, edge r) and the points, grown by margin.
OrientedBox enclose(const std::string& label, const Eigen::Matrix3d& rotation, const std::vector<Vec3>& cubes, double r,
                    const std::vector<Vec3>& points, double margin) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  Vec3 half_cube;
  for (int k = 0; k < 3; ++k) half_cube[k] = 0.5 * r * rotation.col(k).cwiseAbs().sum();
  for (const Vec3& c : cubes) {
    const Vec3 local = rotation.transpose() * c;
    lo = lo.cwiseMin(local - half_cube);
    hi = hi.cwiseMax(local + half_cube);
  }
  for (const Vec3& p : points) {
    const Vec3 local = rotation.transpose() * p;
    lo = lo.cwiseMin(local);
    hi = hi.cwiseMax(local);
  }
  OrientedBox box;
  box.label = label;
  box.rotation = rotation;
  box.center = rotation * (0.5 * (lo + hi));
  box.half_extents = (0.5 * (hi - lo)).array() + margin;
  return box;
}

Eigen::Matrix3d yawPitch(double yaw, double pitch) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY())).toRotationMatrix();
}

/// Connected components of `members` (a subset of voxels), two voxels joined when within `reach` on every axis.
std::vector<std::vector<Index3>> components(const std::vector<Index3>& members, int reach) {
  VoxelKeySet left;
  for (const Index3& v : members) left.insert(v);
  VoxelKeySet seen;
  std::vector<std::vector<Index3>> out;
  std::vector<Index3> stack;
  for (const Index3& start : members) {
    if (!seen.insert(start)) continue;
    std::vector<Index3> component;
    stack.assign(1, start);
    while (!stack.empty()) {
      const Index3 v = stack.back();
      stack.pop_back();
      component.push_back(v);
      for (int dz = -reach; dz <= reach; ++dz)
        for (int dy = -reach; dy <= reach; ++dy)
          for (int dx = -reach; dx <= reach; ++dx) {
            const Index3 n = v + Index3(dx, dy, dz);
            if (left.contains(n) && seen.insert(n)) stack.push_back(n);
          }
    }
    std::sort(component.begin(), component.end(), [](const Index3& a, const Index3& b) {
      return VoxelKeySet::pack(a) < VoxelKeySet::pack(b);
    });
    out.push_back(std::move(component));
  }
  return out;
}

std::uint64_t columnKey(int i, int j) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
}

}  // namespace

std::string DetectedZone::describe() const {
  char text[400];
  if (kind == "conductor") {
    if (std::isfinite(parameter)) {
      std::snprintf(text, sizeof text,
                    "catenary z = %.3f + %.2f cosh((s - %.2f) / %.2f), s m along (%.4f, %.4f) from (%.2f, %.2f); "
                    "%.1f m long, rms %.3f m, %zu voxels",
                    offset, parameter, vertex, parameter, axis.x(), axis.y(), origin.x(), origin.y(), length, rms, voxels);
    } else {
      std::snprintf(text, sizeof text,
                    "straight z = %.3f + %.5f s, s m along (%.4f, %.4f) from (%.2f, %.2f); %.1f m long, rms %.3f m, "
                    "%zu voxels",
                    offset, vertex, axis.x(), axis.y(), origin.x(), origin.y(), length, rms, voxels);
    }
  } else {
    std::snprintf(text, sizeof text, "%s: %.1f m tall, footprint %.1f x %.1f m, %zu voxels", kind.c_str(),
                  2.0 * box.half_extents.z(), 2.0 * box.half_extents.x(), 2.0 * box.half_extents.y(), voxels);
  }
  return text;
}

std::vector<OrientedBox> zoneBoxes(const std::vector<DetectedZone>& zones) {
  std::vector<OrientedBox> boxes;
  for (const DetectedZone& z : zones) boxes.push_back(z.box);
  return boxes;
}

std::vector<DetectedZone> detectZones(const VoxelMap& map, const ZoneDetectionOptions& o) {
  const double r = map.resolution;
  require(std::isfinite(r) && r > 0, "map resolution", r, "must be a positive number of metres");
  if (map.occupied.empty()) throw InvalidInput("map '" + map.source + "': no occupied voxel, so no zone to detect");
  VoxelKeySet all;
  for (const Index3& v : map.occupied) {
    if (!VoxelKeySet::inRange(v)) throw InvalidInput("map '" + map.source + "': a voxel index outside [-2^20, 2^20)");
    all.insert(v);
  }
  const std::vector<Index3> voxels = all.sorted();
  const auto centre = [&](const Index3& v) -> Vec3 { return (v.cast<double>().array() + 0.5) * r; };

  // (1) The ground: the lowest voxel per column of kGroundCell metres, then the minimum over 3 x 3 columns.
  const double cell = std::max(kGroundCell, r);
  const auto columnOf = [&](const Index3& v) {
    return std::make_pair(static_cast<int>(std::floor(v.x() * r / cell)), static_cast<int>(std::floor(v.y() * r / cell)));
  };
  std::unordered_map<std::uint64_t, int> lowest;
  for (const Index3& v : voxels) {
    const auto [i, j] = columnOf(v);
    auto [it, fresh] = lowest.emplace(columnKey(i, j), v.z());
    if (!fresh) it->second = std::min(it->second, v.z());
  }
  std::unordered_map<std::uint64_t, int> ground;
  for (const auto& [key, z] : lowest) {
    const int i = static_cast<int>(static_cast<std::int32_t>(key >> 32)), j = static_cast<int>(static_cast<std::int32_t>(key & 0xffffffffU));
    int g = z;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        if (const auto it = lowest.find(columnKey(i + di, j + dj)); it != lowest.end()) g = std::min(g, it->second);
    ground.emplace(key, g);
  }
  const auto groundZ = [&](const Index3& v) {
    const auto [i, j] = columnOf(v);
    return ground.at(columnKey(i, j));
  };
  const auto heightOf = [&](const Index3& v) { return (v.z() - groundZ(v)) * r; };

  std::vector<Index3> above;
  VoxelKeySet above_set;
  for (const Index3& v : voxels) {
    if (heightOf(v) >= o.min_height) {
      above.push_back(v);
      above_set.insert(v);
    }
  }

  // (2) Wire voxels.
  // The neighbourhood: 1 m, and at least 4 voxels, so that a coarse map's wire (often a bundle two or three voxels
  // across) still reads as a line.
  const int reach = std::max(4, static_cast<int>(std::ceil(1.0 / r - 1e-9)));
  const double reach2 = static_cast<double>(reach) * reach;
  const double max_dz = std::sin(o.max_conductor_slope_deg * kPi / 180.0);
  std::vector<Index3> wire;
  VoxelKeySet wire_set;
  std::vector<Vec3> neighbours;
  for (const Index3& v : above) {
    int adjacent = 0;
    for (int dz = -1; dz <= 1 && adjacent <= o.max_neighbours; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if ((dx | dy | dz) != 0 && all.contains(v + Index3(dx, dy, dz))) ++adjacent;
    if (adjacent > o.max_neighbours) continue;
    neighbours.clear();
    for (int dz = -reach; dz <= reach; ++dz)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx)
          if (dx * dx + dy * dy + dz * dz <= reach2 && above_set.contains(v + Index3(dx, dy, dz))) neighbours.emplace_back(dx, dy, dz);
    if (neighbours.size() < 3) continue;
    const auto [mean, d] = lineFit(neighbours);
    Eigen::Matrix3d c = Eigen::Matrix3d::Zero();
    for (const Vec3& n : neighbours) c += (n - mean) * (n - mean).transpose();
    const Vec3 l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(c, Eigen::EigenvaluesOnly).eigenvalues();
    if (!(l[2] > 0) || (l[2] - l[1]) / l[2] < 0.75 || std::abs(d.z()) > max_dz) continue;
    wire.push_back(v);
    wire_set.insert(v);
  }

  // (4) Tall structures, from the other voxels above the ground.
  std::vector<Index3> rest;
  for (const Index3& v : above)
    if (!wire_set.contains(v)) rest.push_back(v);
  std::vector<Structure> structures;
  std::unordered_map<std::uint64_t, int> structure_of;
  for (std::vector<Index3>& component : components(rest, 1)) {
    Structure s;
    s.bottom = std::numeric_limits<double>::infinity();
    s.top = -s.bottom;
    s.ground_z = s.bottom;
    for (const Index3& v : component) {
      const double h = heightOf(v);
      s.bottom = std::min(s.bottom, h);
      s.top = std::max(s.top, h + r);
      s.ground_z = std::min(s.ground_z, groundZ(v) * r);
    }
    if (s.top < o.min_structure_height || s.bottom > o.min_height + 1.0) continue;
    s.voxels = std::move(component);
    for (const Index3& v : s.voxels) structure_of.emplace(VoxelKeySet::pack(v), static_cast<int>(structures.size()));
    structures.push_back(std::move(s));
  }
  const int near = std::max(1, static_cast<int>(std::ceil(1.0 / r)));
  /// The tall structure within `radius` voxels of voxel v, -1 for none.
  const auto structureNear = [&](const Index3& v, int radius) {
    for (int dz = -radius; dz <= radius; ++dz)
      for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx)
          if (const auto it = structure_of.find(VoxelKeySet::pack(v + Index3(dx, dy, dz))); it != structure_of.end())
            return it->second;
    return -1;
  };

  // (3) Pieces of wire, merged across gaps.
  std::vector<Piece> pieces;
  for (std::vector<Index3>& component : components(wire, 2)) {
    if (component.size() < 3) continue;
    Piece p;
    std::vector<Vec3> points;
    for (const Index3& v : component) points.push_back(centre(v));
    std::tie(p.centroid, p.direction) = lineFit(points);
    p.axis = horizontalAxis(points);
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const Vec3& q : points) {
      const double s = (q - p.centroid).dot(p.axis);
      if (s < lo) lo = s, p.ends[0] = q;
      if (s > hi) hi = s, p.ends[1] = q;
    }
    const double h = std::hypot(p.direction.x(), p.direction.y());
    p.slope = h > 1e-9 ? p.direction.z() / h * (p.direction.head<2>().dot(p.axis.head<2>()) >= 0 ? 1 : -1) : 0.0;
    p.voxels = std::move(component);
    pieces.push_back(std::move(p));
  }
  std::vector<int> parent(pieces.size());
  std::iota(parent.begin(), parent.end(), 0);
  const auto root = [&](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double cos_merge = std::cos(10.0 * kPi / 180.0);
  const auto gapBlocked = [&](const Vec3& a, const Vec3& b) {
    const int steps = static_cast<int>(std::ceil((b - a).norm() / r));
    for (int k = 0; k <= steps; ++k) {
      const Vec3 p = a + (b - a) * (steps ? static_cast<double>(k) / steps : 0.0);
      const Index3 v((p / r).array().floor().cast<int>());
      if (structureNear(v, near) >= 0) return true;
    }
    return false;
  };
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    for (std::size_t j = i + 1; j < pieces.size(); ++j) {
      const Piece& A = pieces[i];
      const Piece& B = pieces[j];
      if (std::abs(A.axis.dot(B.axis)) < cos_merge) continue;
      // A's end towards B and B's end towards A, along A's axis.
      const double sb = (B.centroid - A.centroid).dot(A.axis);
      const Vec3 a = sb >= 0 ? A.ends[1] : A.ends[0];
      const bool b_forward = (A.centroid - B.centroid).dot(B.axis) >= 0;
      const Vec3 b = b_forward ? B.ends[1] : B.ends[0];
      const Vec3 gap = b - a;
      const double along = gap.head<2>().dot(A.axis.head<2>()) * (sb >= 0 ? 1 : -1);
      if (along < -1.0 || gap.head<2>().norm() > o.merge_gap) continue;
      const Eigen::Vector2d normal(-A.axis.y(), A.axis.x());
      const double lateral_b = std::abs((b - A.centroid).head<2>().dot(normal));
      const double lateral_a = std::abs((a - B.centroid).head<2>().dot(Eigen::Vector2d(-B.axis.y(), B.axis.x())));
      if (lateral_a > o.merge_lateral || lateral_b > o.merge_lateral) continue;
      const double predicted = a.z() + A.slope * gap.head<2>().dot(A.axis.head<2>());
      if (std::abs(b.z() - predicted) > 1.5 + 0.1 * gap.head<2>().norm()) continue;
      if (gapBlocked(a, b)) continue;
      parent[root(static_cast<int>(j))] = root(static_cast<int>(i));
    }
  }

  // (5) Conductors.
  std::vector<DetectedZone> zones;
  std::vector<std::vector<std::size_t>> groups(pieces.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) groups[static_cast<std::size_t>(root(static_cast<int>(i)))].push_back(i);
  int conductor_count = 0;
  std::vector<std::array<Vec3, 4>> candidate_ends;
  std::vector<DetectedZone> candidates;
  VoxelKeySet tube_set;
  for (const std::vector<std::size_t>& group : groups) {
    if (group.empty()) continue;
    std::vector<Vec3> points;
    for (const std::size_t i : group)
      for (const Index3& v : pieces[i].voxels) points.push_back(centre(v));
    const Vec3 axis = horizontalAxis(points);
    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    std::vector<double> s(points.size()), z(points.size());
    double lo = std::numeric_limits<double>::infinity(), hi = -lo, lateral = 0;
    const Vec3 normal(-axis.y(), axis.x(), 0.0);
    for (std::size_t k = 0; k < points.size(); ++k) {
      s[k] = (points[k] - mean).dot(axis);
      z[k] = points[k].z();
      lo = std::min(lo, s[k]);
      hi = std::max(hi, s[k]);
      lateral += (points[k] - mean).dot(normal);
    }
    lateral /= static_cast<double>(points.size());
    if (hi - lo < o.min_conductor_length) continue;
    // A conductor hangs in free air: away from its ends, what lies within a metre of it is its own voxels. A
    // lattice member (a crane's jib, a scaffold's ledger) has braces and neighbours all along.
    {
      VoxelKeySet own;
      for (const std::size_t i : group)
        for (const Index3& v : pieces[i].voxels) own.insert(v);
      VoxelKeySet clutter;
      const int tube = std::max(2, static_cast<int>(std::ceil(1.0 / r - 1e-9)));
      for (const std::size_t i : group)
        for (const Index3& v : pieces[i].voxels) {
          const double along = (centre(v) - mean).dot(axis);
          if (along - lo < 3.0 || hi - along < 3.0) continue;
          for (int dz = -tube; dz <= tube; ++dz)
            for (int dy = -tube; dy <= tube; ++dy)
              for (int dx = -tube; dx <= tube; ++dx) {
                const Index3 n = v + Index3(dx, dy, dz);
                if (above_set.contains(n) && !own.contains(n)) clutter.insert(n);
              }
        }
      if (static_cast<double>(clutter.size()) > o.max_clutter * static_cast<double>(points.size())) continue;
    }
    // s from the conductor's first voxel.
    for (double& v : s) v -= lo;
    const Vec3 origin = Vec3(mean.x(), mean.y(), 0.0) + axis * lo + normal * lateral;
    const Catenary fit = fitCatenary(s, z);
    const double length = hi - lo;
    const auto curvePoint = [&](double t) { return Vec3(origin.x() + axis.x() * t, origin.y() + axis.y() * t, fit.at(t)); };
    // The chord over the prolonged span sets the pitch; the prolonged ends are held by the box.
    const double t0 = -o.end_extension, t1 = length + o.end_extension;
    const Vec3 a = curvePoint(t0), b = curvePoint(t1);
    const double yaw = std::atan2(axis.y(), axis.x());
    const double pitch = -std::atan2(b.z() - a.z(), t1 - t0);
    std::vector<Vec3> extension;
    for (double t = t0; t <= 0.0; t += 0.25) extension.push_back(curvePoint(t));
    for (double t = length; t <= t1 + 1e-9; t += 0.25) extension.push_back(curvePoint(t));
    DetectedZone zone;
    zone.kind = "conductor";
    zone.box = enclose("conductor-" + std::to_string(++conductor_count), yawPitch(yaw, pitch), points, r, extension,
                       o.margin);
    zone.yaw_deg = yaw * 180.0 / kPi;
    zone.pitch_deg = pitch * 180.0 / kPi;
    zone.voxels = points.size();
    zone.origin = origin;
    zone.axis = axis;
    zone.parameter = fit.a;
    zone.vertex = std::isfinite(fit.a) ? fit.s0 : fit.slope;
    zone.offset = std::isfinite(fit.a) ? fit.c : fit.intercept;
    zone.rms = fit.rms;
    zone.length = length;
    candidate_ends.push_back({curvePoint(0.0), curvePoint(length), a, b});
    // Its tube: the voxels within 0.75 m of the fitted curve over its length, left out of the structures.
    const double tube_radius = 0.75;
    const int tube = static_cast<int>(std::ceil(tube_radius / r));
    for (double t = 0.0; t <= length; t += 0.5 * r) {
      const Vec3 p = curvePoint(t);
      const Index3 c((p / r).array().floor().cast<int>());
      for (int dz = -tube; dz <= tube; ++dz)
        for (int dy = -tube; dy <= tube; ++dy)
          for (int dx = -tube; dx <= tube; ++dx) {
            const Index3 v = c + Index3(dx, dy, dz);
            if (above_set.contains(v) && (centre(v) - p).norm() <= tube_radius + 0.5 * r) tube_set.insert(v);
          }
    }
    candidates.push_back(std::move(zone));
  }

  // Pylons and poles: the tall structures, found again without the conductors' tubes, that a conductor's end
  // comes within attach_distance of.
  std::vector<Index3> solid;
  for (const Index3& v : rest)
    if (!tube_set.contains(v)) solid.push_back(v);
  structures.clear();
  structure_of.clear();
  for (std::vector<Index3>& component : components(solid, 1)) {
    Structure st;
    st.bottom = std::numeric_limits<double>::infinity();
    st.top = -st.bottom;
    st.ground_z = st.bottom;
    for (const Index3& v : component) {
      const double h = heightOf(v);
      st.bottom = std::min(st.bottom, h);
      st.top = std::max(st.top, h + r);
      st.ground_z = std::min(st.ground_z, groundZ(v) * r);
    }
    if (st.top < o.min_structure_height || st.bottom > o.min_height + 1.0) continue;
    st.voxels = std::move(component);
    for (const Index3& v : st.voxels) structure_of.emplace(VoxelKeySet::pack(v), static_cast<int>(structures.size()));
    structures.push_back(std::move(st));
  }
  // A structure conductors can attach to stands tall and narrow: at least twice as tall as the narrower side of
  // its lower third's footprint (a pylon's body, a pole). A conductor is one that ends within attach_distance of such a
  // structure; the structures a conductor ends at are the pylons and poles.
  std::vector<bool> narrow(structures.size(), false);
  std::vector<OrientedBox> structure_box(structures.size());
  std::vector<double> structure_yaw(structures.size(), 0.0);
  for (std::size_t k = 0; k < structures.size(); ++k) {
    const Structure& st = structures[k];
    std::vector<Vec3> points;
    for (const Index3& v : st.voxels) points.push_back(centre(v));
    const Vec3 axis = horizontalAxis(points);
    structure_yaw[k] = std::atan2(axis.y(), axis.x());
    Vec3 mean = Vec3::Zero();
    for (const Vec3& p : points) mean += p;
    mean /= static_cast<double>(points.size());
    const std::vector<Vec3> foot = {Vec3(mean.x(), mean.y(), st.ground_z)};  // down to the ground under it
    structure_box[k] = enclose("", yawPitch(structure_yaw[k], 0.0), points, r, foot, o.margin);
    // The footprint of its lower third (the legs and the body, without the arms and what hangs from them).
    std::vector<Vec3> lower;
    for (const Index3& v : st.voxels)
      if (heightOf(v) <= st.top / 3.0) lower.push_back(centre(v));
    if (lower.size() < 3) continue;
    const Vec3 lower_axis = horizontalAxis(lower);
    const OrientedBox body = enclose("", yawPitch(std::atan2(lower_axis.y(), lower_axis.x()), 0.0), lower, r, {}, 0.0);
    narrow[k] = st.top >= 2.0 * 2.0 * body.half_extents.head<2>().minCoeff();
  }
  const int attach = static_cast<int>(std::ceil(o.attach_distance / r));
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    // The structure at each end (the ends at s = 0 and s = length, and their prolongations): a span runs between
    // two structures, or from one to the edge of the map; both ends at the same structure is a part of it (a
    // crane's pendant, a brace), not a conductor.
    int at[2] = {-1, -1};
    for (int side = 0; side < 2; ++side) {
      for (const Vec3& end : {candidate_ends[c][side], candidate_ends[c][2 + side]}) {
        const int id = structureNear(Index3((end / r).array().floor().cast<int>()), attach);
        if (id >= 0 && narrow[static_cast<std::size_t>(id)] && at[side] < 0) at[side] = id;
      }
    }
    if ((at[0] < 0 && at[1] < 0) || at[0] == at[1]) continue;
    for (const int id : at)
      if (id >= 0) structures[static_cast<std::size_t>(id)].attached = true;
    if (o.conductors) zones.push_back(std::move(candidates[c]));
  }
  for (std::size_t c = 0, n = 0; c < zones.size(); ++c) zones[c].box.label = "conductor-" + std::to_string(++n);
  int pylon_count = 0, pole_count = 0;
  for (std::size_t k = 0; k < structures.size(); ++k) {
    const Structure& st = structures[k];
    if (!st.attached) continue;
    OrientedBox box = structure_box[k];
    const double width = 2.0 * (box.half_extents.head<2>().maxCoeff() - o.margin);
    const bool pole = width <= o.pole_width;
    if (pole ? !o.poles : !o.pylons) continue;
    DetectedZone zone;
    zone.kind = pole ? "pole" : "pylon";
    box.label = zone.kind + "-" + std::to_string(pole ? ++pole_count : ++pylon_count);
    zone.box = box;
    zone.yaw_deg = structure_yaw[k] * 180.0 / kPi;
    zone.voxels = st.voxels.size();
    zones.push_back(std::move(zone));
  }
  return zones;
}

std::string zonesYaml(const std::vector<DetectedZone>& zones, const std::vector<std::string>& header) {
  std::string out;
  for (const std::string& line : header) out += "# " + line + "\n";
  out += "zones:\n";
  char text[512];
  for (const DetectedZone& z : zones) {
    out += "  - label: \"" + z.box.label + "\"          # " + z.describe() + "\n";
    std::snprintf(text, sizeof text,
                  "    center: [%.3f, %.3f, %.3f]\n    half_extents: [%.3f, %.3f, %.3f]\n"
                  "    yaw_pitch_roll_deg: [%.4f, %.4f, 0]\n",
                  z.box.center.x(), z.box.center.y(), z.box.center.z(), z.box.half_extents.x() + 5e-4,
                  z.box.half_extents.y() + 5e-4, z.box.half_extents.z() + 5e-4, z.yaw_deg, z.pitch_deg);
    out += text;
  }
  return out;
}

}  // namespace arena
