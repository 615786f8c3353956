// The hand-placed zones of the real map (examples/map_test_3_zones.yaml) cover its pylon and conductors, leave
// its scaffolds and the authors' start and goal outside.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>
#include <vector>

#include "arena/environment/occupancy_grid.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/environment/oriented_box.hpp"

namespace {

using arena::Index3;
using arena::OrientedBox;
using arena::Vec3;

constexpr double kPi = 3.14159265358979323846;

std::vector<OrientedBox> loadZones() {
  const YAML::Node doc = YAML::LoadFile(std::string(ARENA_SOURCE_DIR) + "/examples/map_test_3_zones.yaml");
  std::vector<OrientedBox> zones;
  for (const YAML::Node& z : doc["zones"]) {
    const auto v = [&](const char* key) {
      return Vec3(z[key][0].as<double>(), z[key][1].as<double>(), z[key][2].as<double>());
    };
    const Vec3 ypr = v("yaw_pitch_roll_deg") * (kPi / 180.0);
    zones.push_back(OrientedBox::fromYawPitchRoll(z["label"].as<std::string>(), v("center"), v("half_extents"),
                                                  ypr.x(), ypr.y(), ypr.z()));
    zones.back().validate("zones");
  }
  return zones;
}

/// True iff all 8 corners of the 1 m cube of `v` lie in `box`, at least `margin` inside its faces.
bool cubeInside(const Index3& v, const OrientedBox& box, double margin) {
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner = v.cast<double>() + Vec3(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    if (box.signedDistance(corner) > -margin) return false;
  }
  return true;
}

TEST(MapTest3Zones, EveryPylonAndConductorVoxelLiesInsideABox) {
  const std::vector<OrientedBox> zones = loadZones();
  ASSERT_EQ(zones.size(), 10u);
  EXPECT_EQ(zones[0].label, "pylon");
  const arena::VoxelMap map = arena::loadOctomap(std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt");
  ASSERT_EQ(map.resolution, 1.0);
  // The pylon and the wires, told apart from the rest without the boxes: above 13 m only they exist (the
  // scaffolds end at 12 m, the ground at 0), and the pylon's footprint is x 98..113 above the ground.
  std::size_t objects = 0, covered = 0;
  for (const Index3& v : map.occupied) {
    const bool pylon = v.x() >= 98 && v.x() <= 113 && v.z() >= 0;
    if (!(pylon || v.z() >= 13)) continue;
    ++objects;
    bool inside = false;
    // The boxes were made with 1 m of margin; rounding to 0.1 m may cost a few centimetres of it.
    for (const OrientedBox& z : zones) inside = inside || cubeInside(v, z, 0.9);
    covered += inside ? 1 : 0;
    EXPECT_TRUE(inside) << "voxel " << v.transpose();
  }
  EXPECT_GT(objects, 4000u);
  EXPECT_EQ(covered, objects);
}

TEST(MapTest3Zones, ScaffoldsGroundAndTheAuthorsQueryStayOutside) {
  const std::vector<OrientedBox> zones = loadZones();
  ASSERT_EQ(zones.size(), 10u);  // every check below is over them
  const arena::VoxelMap map = arena::loadOctomap(std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt");
  // The scaffolds (x 40..95, up to 12 m) and the ground: no such voxel centre lies in a zone.
  std::size_t scaffold_voxels = 0;
  for (const Index3& v : map.occupied) {
    if (v.z() > 12 || (v.x() >= 98 && v.x() <= 113)) continue;
    scaffold_voxels += (v.x() >= 40 && v.x() <= 95 && v.z() >= 1) ? 1 : 0;
    const Vec3 centre = v.cast<double>().array() + 0.5;
    for (const OrientedBox& z : zones) EXPECT_GT(z.signedDistance(centre), 0.0) << z.label << " " << v.transpose();
  }
  EXPECT_GT(scaffold_voxels, 500u);
  // The authors' query (shared/maps/README.md): outside every zone by more than a metre, and with clearance.
  const arena::OccupancyGrid grid(map, map.occupiedExtent());
  for (const Vec3& p : {Vec3(95.367, 15.637, 6.376), Vec3(59.367, -26.573, 44.997)}) {
    for (const OrientedBox& z : zones) EXPECT_GT(z.signedDistance(p), 1.0) << z.label;
    EXPECT_GE(grid.distanceToOccupied(p, 6.0), 6.0);
  }
}

}  // namespace
