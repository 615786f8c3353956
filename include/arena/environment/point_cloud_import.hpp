#pragma once
/// @file From point clouds (LAS, PLY, PCD, XYZ: arena/format/point_cloud.hpp) to a voxel map in a local frame,
/// with the gap rule that closes the dropouts of thin wires (docs/maps.md, "The gap rule").
///
/// Frame. Projected coordinates are large (UTM eastings near 600,000 m) while an Octomap's keys span 65,536
/// voxels; the map is written in a local frame whose origin lies at `offset` in the cloud's coordinates: the
/// centre of the points' extent in x and y and its bottom in z, moved to whole metres (to a whole number of
/// voxels where the resolution does not divide a metre). Map point = cloud point - offset, exactly on the voxel
/// lattice: cloud point p lies in voxel floor((p - offset) / resolution).
///
/// Streaming. Each file is read once (files with a sensor origin twice, see ray casting); the points go straight
/// into a hash set of voxels, so memory follows the voxels, not the points.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/environment/voxel_map.hpp"
#include "arena/format/point_cloud.hpp"

namespace arena {

/// The gap rule: a thin voxel (its neighbourhood within `neighbourhood` metres is a line: linearity
/// (l1 - l2) / l1 >= `min_linearity` of the covariance of the voxel centres, at least 4 voxels) at the end of its
/// line is joined to the nearest thin voxel ahead of it, within `max_gap` metres, inside a cone of
/// `max_angle_deg` about its direction and with a direction within `max_angle_deg` of it; the voxels the straight
/// segment between their centres passes through are filled. Nothing else is added, so surfaces, blobs and
/// isolated returns never grow.
struct GapRule {
  double max_gap = 2.0;          ///< m, the longest gap closed; 0 turns the rule off
  double max_angle_deg = 15.0;
  double neighbourhood = 1.0;    ///< m, at least 2 voxels
  double min_linearity = 0.75;
  /// Voxels with more occupied 26-neighbours than this are not thin (a surface voxel has 8 or more).
  int max_neighbours = 6;
};

struct GapClosing {
  std::size_t thin_voxels = 0;  ///< voxels whose neighbourhood is a line
  std::size_t line_ends = 0;    ///< of those, the ends of their lines
  std::size_t bridges = 0;      ///< gaps closed
  std::size_t added = 0;        ///< voxels filled
};

/// Applies the gap rule to `voxels` (indices at `resolution`), adding the filled voxels (sorted order kept).
GapClosing closeThinGaps(std::vector<Index3>& voxels, double resolution, const GapRule& rule);

struct ImportOptions {
  double resolution = 0.5;               ///< m, the voxel edge
  std::optional<Box3> crop;              ///< in the cloud's coordinates; points outside are left out
  /// LAS classes kept (0..255); empty: every class but 7 (low noise) and 18 (high noise). Files without
  /// classes (PLY, PCD, XYZ) keep every point.
  std::vector<int> classes;
  GapRule gap_rule;
  /// Free space along the rays from a file's sensor origin (PCD VIEWPOINT) to its points, within the occupied
  /// extent; files without one give occupancy only.
  bool ray_cast = true;
};

struct ImportResult {
  VoxelMap map;                    ///< in the local frame
  Vec3 offset = Vec3::Zero();      ///< the cloud coordinates of the map's origin
  std::vector<pointcloud::CloudInfo> sources;
  std::uint64_t points_read = 0;
  std::uint64_t points_outside_crop = 0;
  std::uint64_t points_filtered_class = 0;
  std::uint64_t points_used = 0;
  std::size_t voxels_from_points = 0;
  GapClosing gaps;
  std::size_t rays = 0;
  std::string crs_wkt;             ///< the sources' CRS (they must agree)
  std::optional<int> epsg;
};

/// Reads every file and voxelises the kept points. Throws InvalidInput for a bad file (its reader's message),
/// sources that declare different CRSs, no point left after the crop and the class filter, a non-positive
/// resolution, or a cloud wider than the 65,536 voxels of an Octomap key at that resolution.
ImportResult importPointClouds(const std::vector<std::string>& paths, const ImportOptions& options);

/// The sidecar of `map_file` (written beside it by `arena map import`, its name with .yaml): offset, resolution,
/// sources, point and voxel counts, the gap rule's figures, the CRS.
void writeMapSidecar(const ImportResult& result, const ImportOptions& options, const std::string& map_file,
                     const std::string& sidecar_path);

/// What a sidecar says (the part `arena map info` and a scenario's origin need).
struct MapSidecar {
  Vec3 offset = Vec3::Zero();
  double resolution = 0.0;
  std::string crs_wkt;
  std::optional<int> epsg;
  std::vector<std::string> sources;
  std::uint64_t points = 0;
};
/// Reads a sidecar; InvalidInput naming the file and the field when it is malformed.
MapSidecar readMapSidecar(const std::string& path);
/// MAP.yaml for MAP.bt.
std::string sidecarPathFor(const std::string& map_file);

}  // namespace arena
