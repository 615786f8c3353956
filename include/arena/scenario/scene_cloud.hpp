#pragma once
/// @file A generated scene as a LiDAR-like point cloud, for the import's round trip, its benchmark and the
/// example scans: returns near the centres of the objects' surface voxels and along the wires' analytic curves,
/// with Gaussian noise, runs without returns along the wires (the dotted lines of a distant conductor), and the
/// ASPRS class of each object (ground 2, tree 5, building 6, wire 14, tower 15, anything else 1).

#include <cstdint>
#include <functional>

#include "arena/core/geometry.hpp"
#include "arena/format/point_cloud.hpp"
#include "arena/scenario/scene.hpp"

namespace arena::scenario {

struct ScanNoise {
  double sigma = 0.03;           ///< m, standard deviation of the noise on each coordinate
  double wire_dropout = 0.2;     ///< fraction of each wire's length without returns
  double dropout_min = 0.3;      ///< m, shortest run without returns
  double dropout_max = 1.5;      ///< m, longest
  double wire_spacing = 0.05;    ///< m between consecutive wire returns
  int points_per_voxel = 2;      ///< returns per surface voxel
  std::uint64_t seed = 1;
};

/// The ASPRS LAS class of an object kind.
std::uint8_t lasClass(ObjectKind kind);

/// Calls `visit` with every point of the scene, shifted by `offset` (so that a scene can stand at projected
/// coordinates). Deterministic for a seed.
void sampleScene(const Scene& scene, const ScanNoise& noise, const Vec3& offset,
                 const std::function<void(const pointcloud::Point&)>& visit);

}  // namespace arena::scenario
