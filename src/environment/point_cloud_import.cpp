#include "arena/environment/point_cloud_import.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <unordered_map>

#include <Eigen/Eigenvalues>
#include <yaml-cpp/yaml.h>

#include "arena/core/error.hpp"
#include "environment/voxel_key_set.hpp"

namespace arena {

namespace {

using detail::VoxelKeySet;

constexpr int kOctomapHalfKeys = 32768;  // Octomap keys: [-32768, 32767] voxels about the origin

/// The fewest voxels that make a whole number of metres (1 when no count up to 1000 does).
int wholeMetreStep(double resolution) {
  for (int m = 1; m <= 1000; ++m) {
    const double metres = m * resolution;
    if (std::abs(metres - std::round(metres)) <= 1e-9 * std::max(1.0, metres) && std::round(metres) >= 1.0) return m;
  }
  return 1;
}

std::int64_t floorDiv(std::int64_t a, std::int64_t b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

bool sameCrs(const pointcloud::CloudInfo& a, const std::string& wkt, const std::optional<int>& epsg) {
  if (a.epsg && epsg) return *a.epsg == *epsg;
  if (!a.crs_wkt.empty() && !wkt.empty()) return a.crs_wkt == wkt;
  return true;  // one side declares nothing comparable
}

std::string describeCrs(const pointcloud::CloudInfo& info) {
  if (info.epsg) return "EPSG " + std::to_string(*info.epsg);
  if (!info.crs_wkt.empty()) return "WKT '" + info.crs_wkt.substr(0, 60) + "...'";
  return "none";
}

}  // namespace

// --- the gap rule -------------------------------------------------------------------------------------------

GapClosing closeThinGaps(std::vector<Index3>& voxels, double resolution, const GapRule& rule) {
  require(std::isfinite(resolution) && resolution > 0, "resolution", resolution, "must be a positive number of metres");
  require(std::isfinite(rule.max_gap) && rule.max_gap >= 0, "gap rule max_gap", rule.max_gap, "must be >= 0 m");
  GapClosing result;
  VoxelKeySet set;
  for (const Index3& v : voxels) {
    if (!VoxelKeySet::inRange(v)) throw InvalidInput("voxel index outside [-2^20, 2^20): " + describe(v.cast<double>()));
    set.insert(v);
  }
  if (rule.max_gap <= 0 || voxels.empty()) {
    voxels = set.sorted();
    return result;
  }
  std::vector<Index3> sorted = set.sorted();
  const int reach = std::max(2, static_cast<int>(std::ceil(rule.neighbourhood / resolution - 1e-9)));
  const double reach2 = static_cast<double>(reach) * reach;

  // Thin voxels and their directions (unit, in index space, which is isotropic).
  std::unordered_map<std::uint64_t, Vec3> direction;
  struct End {
    Index3 voxel;
    Vec3 heading;
  };
  std::vector<End> ends;
  std::vector<Vec3> neighbours;
  for (const Index3& v : sorted) {
    int adjacent = 0;
    for (int dz = -1; dz <= 1 && adjacent <= rule.max_neighbours; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if ((dx | dy | dz) != 0 && set.contains(v + Index3(dx, dy, dz))) ++adjacent;
    if (adjacent > rule.max_neighbours) continue;
    neighbours.clear();
    for (int dz = -reach; dz <= reach; ++dz)
      for (int dy = -reach; dy <= reach; ++dy)
        for (int dx = -reach; dx <= reach; ++dx) {
          if (dx * dx + dy * dy + dz * dz > reach2) continue;
          if (set.contains(v + Index3(dx, dy, dz))) neighbours.emplace_back(dx, dy, dz);
        }
    if (neighbours.size() < 4) continue;
    Vec3 mean = Vec3::Zero();
    for (const Vec3& n : neighbours) mean += n;
    mean /= static_cast<double>(neighbours.size());
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
    for (const Vec3& n : neighbours) covariance += (n - mean) * (n - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
    const Vec3 l = solver.eigenvalues();  // ascending
    if (!(l[2] > 0) || (l[2] - l[1]) / l[2] < rule.min_linearity) continue;
    const Vec3 d = solver.eigenvectors().col(2).normalized();
    direction.emplace(VoxelKeySet::pack(v), d);
    ++result.thin_voxels;
    // An end: the line's next voxels (1 to 2.5 voxels ahead, within 1.5 voxels of its axis) are empty.
    bool ahead = false, behind = false;
    for (const Vec3& n : neighbours) {
      const double t = n.dot(d);
      if (n.squaredNorm() - t * t > 2.25) continue;
      if (t > 1.0 && t <= 2.5) ahead = true;
      if (t < -1.0 && t >= -2.5) behind = true;
    }
    if (!ahead) ends.push_back({v, d});
    if (!behind) ends.push_back({v, -d});
  }
  result.line_ends = ends.size();

  // Each end to the nearest thin voxel ahead of it.
  const double cos_max = std::cos(rule.max_angle_deg * M_PI / 180.0);
  const int gap = static_cast<int>(std::floor(rule.max_gap / resolution + 1e-9));
  const double gap2 = static_cast<double>(rule.max_gap / resolution) * (rule.max_gap / resolution) + 1e-9;
  VoxelKeySet added;
  for (const End& end : ends) {
    const Vec3 d_a = end.heading;
    double best = 1e300;
    Index3 target = end.voxel;
    for (int dz = -gap; dz <= gap; ++dz)
      for (int dy = -gap; dy <= gap; ++dy)
        for (int dx = -gap; dx <= gap; ++dx) {
          const Vec3 offset(dx, dy, dz);
          const double dist2 = offset.squaredNorm();
          if (dist2 > gap2 || dist2 < 3.3 || dist2 >= best) continue;  // 26-neighbours (<= 3) are no gap
          if (offset.dot(d_a) < cos_max * std::sqrt(dist2)) continue;
          const Index3 b = end.voxel + Index3(dx, dy, dz);
          if (!set.contains(b)) continue;
          const auto it = direction.find(VoxelKeySet::pack(b));
          if (it == direction.end() || std::abs(it->second.dot(d_a)) < cos_max) continue;
          best = dist2;
          target = b;
        }
    if (best == 1e300) continue;
    // The voxels the segment between the two centres passes through, sampled at an eighth of a voxel.
    const Vec3 a = end.voxel.cast<double>().array() + 0.5;
    const Vec3 b = target.cast<double>().array() + 0.5;
    const int steps = static_cast<int>(std::ceil((b - a).norm() * 8.0));
    std::size_t filled = 0;
    for (int s = 1; s < steps; ++s) {
      const Vec3 p = a + (b - a) * (static_cast<double>(s) / steps);
      const Index3 v(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())),
                     static_cast<int>(std::floor(p.z())));
      if (!set.contains(v) && added.insert(v)) ++filled;
    }
    if (filled > 0) ++result.bridges;
    result.added += filled;
  }
  added.forEachKey([&](std::uint64_t k) { set.insertKey(k); });
  voxels = set.sorted();
  return result;
}

// --- the import ---------------------------------------------------------------------------------------------

ImportResult importPointClouds(const std::vector<std::string>& paths, const ImportOptions& options) {
  const double r = options.resolution;
  require(std::isfinite(r) && r > 0, "--resolution", r, "must be a positive number of metres");
  require(r >= 0.01, "--resolution", r, "must be at least 0.01 m");
  if (paths.empty()) throw InvalidInput("map import: no point cloud file given");
  if (options.crop && !(options.crop->min.allFinite() && options.crop->max.allFinite() && options.crop->valid())) {
    throw InvalidInput("--crop = " + toString(*options.crop) + ": must be a box with min < max on every axis");
  }
  bool keep[256];
  for (int c = 0; c < 256; ++c) keep[c] = options.classes.empty() ? (c != 7 && c != 18) : false;
  for (const int c : options.classes) {
    require(c >= 0 && c <= 255, "--classes", c, "must be LAS classes in 0..255");
    keep[c] = true;
  }

  ImportResult result;
  result.map.resolution = r;
  VoxelKeySet voxels;
  bool have_origin = false;
  Vec3 origin = Vec3::Zero();  // the provisional lattice origin: the first point, floored to whole metres
  const double inverse = 1.0 / r;
  for (const std::string& path : paths) {
    const pointcloud::Format format = pointcloud::detectFormat(path);
    const bool classified = format == pointcloud::Format::las;
    std::uint64_t index = 0;
    pointcloud::CloudInfo info = pointcloud::readPointCloud(path, [&](const pointcloud::Point* points, std::size_t n) {
      for (std::size_t i = 0; i < n; ++i, ++index) {
        const pointcloud::Point& p = points[i];
        if (classified && !keep[p.classification]) {
          ++result.points_filtered_class;
          continue;
        }
        const Vec3 q(p.x, p.y, p.z);
        if (options.crop && !options.crop->contains(q)) {
          ++result.points_outside_crop;
          continue;
        }
        if (!have_origin) {
          origin = q.array().floor();
          have_origin = true;
        }
        const Vec3 f = ((q - origin) * inverse).array().floor();
        if (!(f.array().abs() < static_cast<double>(VoxelKeySet::kBias)).all()) {
          throw InvalidInput("point cloud file '" + path + "': point " + std::to_string(index) + " " + toString(q) +
                             " lies more than 2^20 voxels of " + describe(r) + " m from the first point " +
                             toString(origin) + " (a cloud that wide needs a coarser resolution or --crop)");
        }
        voxels.insert(Index3(static_cast<int>(f.x()), static_cast<int>(f.y()), static_cast<int>(f.z())));
        ++result.points_used;
      }
    });
    result.points_read += info.points;
    for (const pointcloud::CloudInfo& other : result.sources) {
      if (!sameCrs(other, info.crs_wkt, info.epsg)) {
        throw InvalidInput("point cloud file '" + path + "': its CRS (" + describeCrs(info) + ") differs from that of '" +
                           other.path + "' (" + describeCrs(other) + "); reproject the clouds to one CRS first");
      }
    }
    if (!info.crs_wkt.empty() && result.crs_wkt.empty()) result.crs_wkt = info.crs_wkt;
    if (info.epsg && !result.epsg) result.epsg = info.epsg;
    result.sources.push_back(std::move(info));
  }
  if (voxels.empty()) {
    throw InvalidInput("map import: no point left of the " + std::to_string(result.points_read) + " read (" +
                       std::to_string(result.points_outside_crop) + " outside --crop, " +
                       std::to_string(result.points_filtered_class) + " of classes not kept by --classes)");
  }

  // The local frame: the extent's centre in x and y, its bottom in z, on whole metres.
  Index3 lo = Index3::Constant(INT32_MAX), hi = Index3::Constant(INT32_MIN);
  voxels.forEachKey([&](std::uint64_t k) {
    const Index3 v = VoxelKeySet::unpack(k);
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  });
  const int step = wholeMetreStep(r);
  Index3 shift;
  for (int a = 0; a < 3; ++a) {
    const std::int64_t centre = a < 2 ? floorDiv(static_cast<std::int64_t>(lo[a]) + hi[a], 2) : lo[a];
    shift[a] = static_cast<int>(a < 2 ? static_cast<std::int64_t>(std::llround(static_cast<double>(centre) / step)) * step
                                      : floorDiv(centre, step) * step);
    if (hi[a] - shift[a] >= kOctomapHalfKeys || lo[a] - shift[a] < -kOctomapHalfKeys) {
      throw InvalidInput("map import: the points span " + describe((hi[a] - lo[a] + 1) * r) + " m along " + "xyz"[a] +
                         ", more than an Octomap's 65536 keys at " + describe(r) +
                         " m allow about the map's origin; use a coarser --resolution or --crop");
    }
  }
  result.offset = origin + shift.cast<double>() * r;
  result.voxels_from_points = voxels.size();

  std::vector<Index3> occupied;
  occupied.reserve(voxels.size());
  voxels.forEachKey([&](std::uint64_t k) { occupied.push_back(VoxelKeySet::unpack(k) - shift); });
  voxels = VoxelKeySet();
  result.gaps = closeThinGaps(occupied, r, options.gap_rule);

  // Free space along the rays of the files that carry their sensor's position (second pass over them).
  VoxelKeySet free_space;
  if (options.ray_cast) {
    const Index3 box_lo = lo - shift, box_hi = hi - shift;
    for (const pointcloud::CloudInfo& info : result.sources) {
      if (!info.sensor_origin) continue;
      const Vec3 sensor = (Vec3((*info.sensor_origin)[0], (*info.sensor_origin)[1], (*info.sensor_origin)[2]) -
                           result.offset) * inverse;
      pointcloud::readPointCloud(info.path, [&](const pointcloud::Point* points, std::size_t n) {
        for (std::size_t i = 0; i < n; ++i) {
          const Vec3 q(points[i].x, points[i].y, points[i].z);
          if (options.crop && !options.crop->contains(q)) continue;
          const Vec3 end = (q - result.offset) * inverse;
          // Samples at a quarter voxel from the sensor to the point's voxel (not included), inside the extent.
          const double length = (end - sensor).norm();
          const int steps = static_cast<int>(std::ceil(length * 4.0));
          const Index3 last(static_cast<int>(std::floor(end.x())), static_cast<int>(std::floor(end.y())),
                            static_cast<int>(std::floor(end.z())));
          for (int s = 0; s < steps; ++s) {
            const Vec3 p = sensor + (end - sensor) * (static_cast<double>(s) / steps);
            const Index3 v(static_cast<int>(std::floor(p.x())), static_cast<int>(std::floor(p.y())),
                           static_cast<int>(std::floor(p.z())));
            if (v == last) break;
            if ((v.array() < box_lo.array()).any() || (v.array() > box_hi.array()).any()) continue;
            free_space.insert(v);
          }
          ++result.rays;
        }
      });
    }
  }
  VoxelKeySet occupied_set;
  for (const Index3& v : occupied) occupied_set.insert(v);
  for (const Index3& v : free_space.sorted())
    if (!occupied_set.contains(v)) result.map.known_free.push_back(v);
  result.map.occupied = std::move(occupied);
  return result;
}

// --- the sidecar ---------------------------------------------------------------------------------------------

std::string sidecarPathFor(const std::string& map_file) {
  return std::filesystem::path(map_file).replace_extension(".yaml").string();
}

void writeMapSidecar(const ImportResult& result, const ImportOptions& options, const std::string& map_file,
                     const std::string& sidecar_path) {
  YAML::Emitter out;
  out.SetDoublePrecision(17);
  out << YAML::Comment("arena map import: the map's origin in the cloud's coordinates (map point = cloud point - "
                       "offset), and what the map was made from");
  out << YAML::BeginMap;
  out << YAML::Key << "map" << YAML::Value << std::filesystem::path(map_file).filename().string();
  out << YAML::Key << "offset" << YAML::Value << YAML::Flow << YAML::BeginSeq << result.offset.x() << result.offset.y()
      << result.offset.z() << YAML::EndSeq;
  out << YAML::Key << "resolution" << YAML::Value << result.map.resolution;
  out << YAML::Key << "crs" << YAML::Value << YAML::BeginMap;
  if (result.epsg) out << YAML::Key << "epsg" << YAML::Value << *result.epsg;
  if (!result.crs_wkt.empty()) out << YAML::Key << "wkt" << YAML::Value << result.crs_wkt;
  if (!result.epsg && result.crs_wkt.empty()) out << YAML::Key << "declared" << YAML::Value << false;
  out << YAML::EndMap;
  out << YAML::Key << "sources" << YAML::Value << YAML::BeginSeq;
  for (const pointcloud::CloudInfo& s : result.sources) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "file" << YAML::Value << s.path;
    std::string format = pointcloud::formatName(s.format) + " " + s.version;
    if (s.las_point_format >= 0) format += " point format " + std::to_string(s.las_point_format);
    out << YAML::Key << "format" << YAML::Value << format;
    out << YAML::Key << "points" << YAML::Value << s.points;
    if (s.sensor_origin) {
      out << YAML::Key << "sensor_origin" << YAML::Value << YAML::Flow << YAML::BeginSeq << (*s.sensor_origin)[0]
          << (*s.sensor_origin)[1] << (*s.sensor_origin)[2] << YAML::EndSeq;
    }
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
  out << YAML::Key << "points" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "read" << YAML::Value << result.points_read;
  out << YAML::Key << "used" << YAML::Value << result.points_used;
  out << YAML::Key << "outside_crop" << YAML::Value << result.points_outside_crop;
  out << YAML::Key << "class_filtered" << YAML::Value << result.points_filtered_class;
  out << YAML::EndMap;
  if (options.crop) {
    out << YAML::Key << "crop" << YAML::Value << YAML::Flow << YAML::BeginSeq << options.crop->min.x()
        << options.crop->min.y() << options.crop->min.z() << options.crop->max.x() << options.crop->max.y()
        << options.crop->max.z() << YAML::EndSeq;
  }
  out << YAML::Key << "voxels" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "from_points" << YAML::Value << result.voxels_from_points;
  out << YAML::Key << "added_by_gap_rule" << YAML::Value << result.gaps.added;
  out << YAML::Key << "occupied" << YAML::Value << result.map.occupied.size();
  out << YAML::Key << "known_free" << YAML::Value << result.map.known_free.size();
  out << YAML::EndMap;
  out << YAML::Key << "gap_rule" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "max_gap" << YAML::Value << options.gap_rule.max_gap;
  out << YAML::Key << "max_angle_deg" << YAML::Value << options.gap_rule.max_angle_deg;
  out << YAML::Key << "thin_voxels" << YAML::Value << result.gaps.thin_voxels;
  out << YAML::Key << "line_ends" << YAML::Value << result.gaps.line_ends;
  out << YAML::Key << "bridges" << YAML::Value << result.gaps.bridges;
  out << YAML::EndMap;
  out << YAML::Key << "free_space" << YAML::Value
      << (result.rays > 0 ? "ray-cast from the sensor origins" : "not observed (occupancy only; the scenario's unknown_space decides)");
  out << YAML::EndMap;
  std::ofstream file(sidecar_path, std::ios::trunc);
  if (!file) throw InvalidInput("map sidecar '" + sidecar_path + "': cannot be opened for writing");
  file << out.c_str() << "\n";
  if (!file) throw InvalidInput("map sidecar '" + sidecar_path + "': writing failed");
}

MapSidecar readMapSidecar(const std::string& path) {
  MapSidecar s;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InvalidInput("map sidecar '" + path + "': " + e.what());
  }
  const auto fail = [&](const std::string& field, const std::string& why) -> void {
    throw InvalidInput("map sidecar '" + path + "': " + field + ": " + why);
  };
  try {
    if (!root.IsMap()) fail("(top level)", "must be a map");
    const YAML::Node offset = root["offset"];
    if (!offset || !offset.IsSequence() || offset.size() != 3) fail("offset", "must be [x, y, z]");
    for (int a = 0; a < 3; ++a) s.offset[a] = offset[a].as<double>();
    if (!s.offset.allFinite()) fail("offset", "must be finite");
    if (!root["resolution"]) fail("resolution", "missing");
    s.resolution = root["resolution"].as<double>();
    if (!(std::isfinite(s.resolution) && s.resolution > 0)) fail("resolution", "must be a positive number");
    if (const YAML::Node crs = root["crs"]; crs && crs.IsMap()) {
      if (crs["epsg"]) s.epsg = crs["epsg"].as<int>();
      if (crs["wkt"]) s.crs_wkt = crs["wkt"].as<std::string>();
    }
    if (const YAML::Node sources = root["sources"]; sources && sources.IsSequence()) {
      for (const YAML::Node& n : sources) s.sources.push_back(n["file"] ? n["file"].as<std::string>() : "");
    }
    if (const YAML::Node points = root["points"]; points && points.IsMap() && points["used"]) {
      s.points = points["used"].as<std::uint64_t>();
    }
  } catch (const YAML::Exception& e) {
    throw InvalidInput("map sidecar '" + path + "': " + e.what());
  }
  return s;
}

}  // namespace arena
