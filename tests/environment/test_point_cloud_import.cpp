// The import of point clouds: a generated scene -> LiDAR-like points (3 cm noise, 20 % of every wire without
// returns, at projected coordinates) -> import -> the occupancy compared with the scene's own voxels; the gap
// rule's effect on the wires and nowhere else; the local frame, the sidecar, and bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/environment/point_cloud_import.hpp"
#include "arena/format/point_cloud.hpp"
#include "arena/scenario/powerline.hpp"
#include "arena/scenario/scene_cloud.hpp"
#include "support/scratch.hpp"

namespace arena {
namespace {

using Key = std::tuple<int, int, int>;
Key key(const Index3& v) { return {v.x(), v.y(), v.z()}; }

const Vec3 kProjected(612345.0, 5012345.0, 150.0);  // a UTM-like position for the scene

scenario::Scene smallCorridor(std::uint64_t seed) {
  scenario::PowerlineOptions o;
  o.common.seed = seed;
  o.common.resolution = 0.25;
  o.spans = 1;
  o.span_length = 40;
  o.pylon_height = 16;
  o.sag = 1.0;
  o.corridor_width = 40;
  o.trees = 0;
  return scenario::generatePowerline(o);
}

std::string writeCloud(const scenario::Scene& scene, const scenario::ScanNoise& noise, const std::string& name) {
  const std::string path = test::scratchPath(name);
  pointcloud::LasWriter las(path, {0.001, 0.001, 0.001}, {kProjected.x(), kProjected.y(), 0.0});
  scenario::sampleScene(scene, noise, kProjected, [&](const pointcloud::Point& p) { las.add(p); });
  las.close();
  return path;
}

struct Comparison {
  double iou = 0;
  double wire_recall = 0;     ///< of the scene's wire voxels, the share occupied in the import
  std::size_t false_voxels = 0;
  std::size_t far_voxels = 0;  ///< false voxels with no scene voxel among their 26 neighbours
  std::size_t true_voxels = 0;
};

/// The imported map against the scene's voxels, both at the scene's lattice (the import's offset is whole metres).
Comparison compare(const scenario::Scene& scene, const ImportResult& imported) {
  const double r = scene.resolution;
  const Index3 shift = ((imported.offset - kProjected) / r).array().round().cast<int>();
  EXPECT_TRUE(((imported.offset - kProjected) / r - shift.cast<double>()).cwiseAbs().maxCoeff() < 1e-6);
  std::set<Key> truth, wires, got;
  for (const auto& o : scene.objects) {
    for (const Index3& v : o.voxels.sorted()) {
      truth.insert(key(v - shift));
      if (o.kind == scenario::ObjectKind::conductor || o.kind == scenario::ObjectKind::ground_wire) wires.insert(key(v - shift));
    }
  }
  for (const Index3& v : imported.map.occupied) got.insert(key(v));
  Comparison c;
  std::size_t both = 0, wires_hit = 0;
  for (const Key& k : got) {
    both += truth.count(k);
    bool near = truth.count(k) != 0;
    for (int dz = -1; dz <= 1 && !near; ++dz)
      for (int dy = -1; dy <= 1 && !near; ++dy)
        for (int dx = -1; dx <= 1 && !near; ++dx)
          near = truth.count(Key{std::get<0>(k) + dx, std::get<1>(k) + dy, std::get<2>(k) + dz}) != 0;
    c.far_voxels += near ? 0 : 1;
  }
  for (const Key& k : wires) wires_hit += got.count(k);
  c.iou = static_cast<double>(both) / static_cast<double>(truth.size() + got.size() - both);
  c.wire_recall = static_cast<double>(wires_hit) / static_cast<double>(wires.size());
  c.false_voxels = got.size() - both;
  c.true_voxels = truth.size();
  return c;
}

TEST(PointCloudImport, RoundTripOfAGeneratedScene) {
  const scenario::Scene scene = smallCorridor(4711);
  scenario::ScanNoise noise;  // sigma 3 cm, 20 % of the wires without returns
  const std::string cloud = writeCloud(scene, noise, "corridor.las");

  ImportOptions with_rule;
  with_rule.resolution = scene.resolution;
  ImportOptions without_rule = with_rule;
  without_rule.gap_rule.max_gap = 0;
  const ImportResult closed = importPointClouds({cloud}, with_rule);
  const ImportResult open = importPointClouds({cloud}, without_rule);
  const Comparison a = compare(scene, closed), b = compare(scene, open);
  std::printf("gap rule on: IoU %.4f, wire recall %.4f, %zu false (%zu not next to the scene) of %zu true voxels, %zu "
              "added in %zu bridges (%zu thin voxels, %zu line ends)\n",
              a.iou, a.wire_recall, a.false_voxels, a.far_voxels, a.true_voxels, closed.gaps.added, closed.gaps.bridges,
              closed.gaps.thin_voxels, closed.gaps.line_ends);
  std::printf("gap rule off: IoU %.4f, wire recall %.4f, %zu false (%zu not next to the scene)\n", b.iou, b.wire_recall,
              b.false_voxels, b.far_voxels);
  scenario::ScanNoise full = noise;
  full.wire_dropout = 0;
  const Comparison c = compare(scene, importPointClouds({writeCloud(scene, full, "full.las")}, without_rule));
  std::printf("no dropouts, gap rule off: IoU %.4f, wire recall %.4f, %zu false (%zu not next to the scene)\n", c.iou,
              c.wire_recall, c.false_voxels, c.far_voxels);
  EXPECT_GE(a.iou, 0.95);
  // Without dropouts the wires' recall is c.wire_recall (the supercover's corner voxels that no return hits);
  // the dropouts take about a fifth of that, and the rule gives back nine tenths of the loss.
  EXPECT_LT(b.wire_recall, c.wire_recall - 0.1);
  EXPECT_GE(a.wire_recall, c.wire_recall - 0.02);
  EXPECT_GT(closed.gaps.bridges, 30u);
  // The rule adds wire, not clutter: every added voxel is in the scene or next to it (the straight bridge
  // against the curve's staircase).
  EXPECT_EQ(a.far_voxels, b.far_voxels);

  // The frame: x, y centred, z from the bottom, whole metres; the map inside Octomap's keys.
  EXPECT_EQ(closed.offset.x(), std::round(closed.offset.x()));
  EXPECT_EQ(closed.offset.z(), std::round(closed.offset.z()));
  const Box3 extent = closed.map.occupiedExtent();
  EXPECT_NEAR(extent.min.z(), 0.0, scene.resolution);
  EXPECT_NEAR(extent.min.x() + extent.max.x(), 0.0, 2.0);
  EXPECT_EQ(closed.points_read, closed.points_used);
}

TEST(PointCloudImport, GapRuleLeavesSurfacesAndBlobsAlone) {
  // A plane, a cube of voxels and scattered single voxels: no line, so nothing is added; two collinear segments
  // 1.5 m apart are joined, the same two at 40 degrees are not.
  std::vector<Index3> voxels;
  for (int x = 0; x < 40; ++x)
    for (int y = 0; y < 40; ++y) voxels.emplace_back(x, y, 0);
  for (int x = 0; x < 5; ++x)
    for (int y = 0; y < 5; ++y)
      for (int z = 10; z < 15; ++z) voxels.emplace_back(x + 50, y, z);
  for (int k = 0; k < 30; ++k) voxels.emplace_back(100 + 3 * k, 7 * k % 23, 30 + k % 5);
  std::vector<Index3> surfaces = voxels;
  const GapClosing none = closeThinGaps(surfaces, 0.25, GapRule{});
  EXPECT_EQ(none.added, 0u);
  EXPECT_EQ(surfaces.size(), voxels.size());

  std::vector<Index3> line;
  for (int x = 0; x < 20; ++x) line.emplace_back(x, 0, 50);
  for (int x = 26; x < 46; ++x) line.emplace_back(x, 0, 50);  // 6 voxels (1.5 m) missing
  const GapClosing joined = closeThinGaps(line, 0.25, GapRule{});
  EXPECT_EQ(joined.bridges, 1u);
  EXPECT_EQ(joined.added, 6u);
  EXPECT_EQ(line.size(), 46u);

  std::vector<Index3> bent;
  for (int x = 0; x < 20; ++x) bent.emplace_back(x, 0, 50);
  for (int k = 0; k < 20; ++k) bent.emplace_back(25 + static_cast<int>(std::round(k * std::cos(0.7))), static_cast<int>(std::round(3 + k * std::sin(0.7))), 50);
  const GapClosing apart = closeThinGaps(bent, 0.25, GapRule{});
  EXPECT_EQ(apart.added, 0u);

  std::vector<Index3> far;
  for (int x = 0; x < 20; ++x) far.emplace_back(x, 0, 50);
  for (int x = 30; x < 50; ++x) far.emplace_back(x, 0, 50);  // 10 voxels = 2.5 m > max_gap 2 m
  EXPECT_EQ(closeThinGaps(far, 0.25, GapRule{}).added, 0u);
}

TEST(PointCloudImport, MapAndSidecarOnDisk) {
  const std::string las = std::string(ARENA_TEST_DATA_DIR) + "/pointclouds/simple.las";
  ImportOptions o;
  o.resolution = 2.0;
  o.classes = {2};  // ground only: laspy's count is 276
  const ImportResult r = importPointClouds({las}, o);
  EXPECT_EQ(r.points_used, 276u);
  EXPECT_EQ(r.points_filtered_class, 789u);
  const std::string map = test::scratchPath("simple.bt");
  saveOctomap(r.map, map);
  writeMapSidecar(r, o, map, sidecarPathFor(map));
  const VoxelMap back = loadOctomap(map);
  EXPECT_EQ(back.occupied.size(), r.map.occupied.size());
  const MapSidecar s = readMapSidecar(sidecarPathFor(map));
  EXPECT_EQ(s.offset, r.offset);
  EXPECT_EQ(s.resolution, 2.0);
  EXPECT_EQ(s.points, 276u);
  // Every ground point lies in an occupied voxel of the local frame.
  std::set<Key> occupied;
  for (const Index3& v : back.occupied) occupied.insert(key(v));
  pointcloud::readPointCloud(las, [&](const pointcloud::Point* p, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      if (p[i].classification != 2) continue;
      const Vec3 local = (Vec3(p[i].x, p[i].y, p[i].z) - s.offset) / 2.0;
      EXPECT_EQ(occupied.count(Key{static_cast<int>(std::floor(local.x())), static_cast<int>(std::floor(local.y())),
                                   static_cast<int>(std::floor(local.z()))}), 1u);
    }
  });

  ImportOptions crop = o;
  crop.classes.clear();
  crop.crop = Box3{Vec3(0, 0, 0), Vec3(1, 1, 1)};
  try {
    importPointClouds({las}, crop);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("no point left of the 1065 read (1065 outside --crop"), std::string::npos) << e.what();
  }
  ImportOptions fine = o;
  fine.resolution = 0.05;  // 3.4 km at 5 cm: more than 65536 keys
  try {
    importPointClouds({las}, fine);
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("more than an Octomap's 65536 keys"), std::string::npos) << e.what();
  }
}

TEST(PointCloudImport, SensorOriginGivesFreeSpace) {
  // The viewpoint file: the sensor at (10, 20, 30); the rays to its points cross free voxels.
  ImportOptions o;
  o.resolution = 0.5;
  const ImportResult r = importPointClouds({std::string(ARENA_TEST_DATA_DIR) + "/pointclouds/viewpoint_ascii.pcd"}, o);
  EXPECT_EQ(r.rays, 100u);
  EXPECT_GT(r.map.known_free.size(), 0u);
  std::set<Key> occupied;
  for (const Index3& v : r.map.occupied) occupied.insert(key(v));
  for (const Index3& v : r.map.known_free) EXPECT_EQ(occupied.count(key(v)), 0u);
  ImportOptions no = o;
  no.ray_cast = false;
  EXPECT_TRUE(importPointClouds({std::string(ARENA_TEST_DATA_DIR) + "/pointclouds/viewpoint_ascii.pcd"}, no).map.known_free.empty());
}

}  // namespace
}  // namespace arena
