// The exact collision oracle: OccupancyGrid::distanceToOccupied and segmentDistanceToOccupied against brute
// force, and the grid's layout.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "arena/core/error.hpp"
#include "arena/environment/occupancy_grid.hpp"
#include "support/brute_force.hpp"

namespace arena {
namespace {

VoxelMap singleVoxel(double r) {
  VoxelMap map;
  map.resolution = r;
  map.occupied.emplace_back(0, 0, 0);
  return map;
}

TEST(OccupancyGrid, CoversEveryVoxelMeetingTheClosedRegion) {
  // Region [0.5, 2] on x at r = 1: voxels [0,1], [1,2], [2,3] meet it; [2,3] only touches it at x = 2.
  const OccupancyGrid a(singleVoxel(1.0), Box3{Vec3(0.5, 0.5, 0.5), Vec3(2.0, 2.0, 2.0)});
  EXPECT_EQ(a.minIndex(), Index3(0, 0, 0));
  EXPECT_EQ(a.dims(), Index3(3, 3, 3));
  // Region [0, 2]: voxel [-1, 0] touches it at 0 as well.
  const OccupancyGrid b(singleVoxel(1.0), Box3{Vec3(0, 0, 0), Vec3(2, 2, 2)});
  EXPECT_EQ(b.minIndex(), Index3(-1, -1, -1));
  EXPECT_EQ(b.dims(), Index3(4, 4, 4));
  EXPECT_TRUE(b.occupied(Index3(0, 0, 0)));
  EXPECT_FALSE(b.occupied(Index3(1, 0, 0)));
  EXPECT_FALSE(b.occupied(Index3(100, 0, 0)));  // outside the grid: free
  EXPECT_FALSE(b.occupied(Index3(std::numeric_limits<int>::min(), 0, std::numeric_limits<int>::max())));
  VoxelMap extreme = singleVoxel(1.0);
  extreme.occupied.emplace_back(std::numeric_limits<int>::min(), 0, std::numeric_limits<int>::max());
  EXPECT_EQ(OccupancyGrid(extreme, Box3{Vec3(0, 0, 0), Vec3(2, 2, 2)}).occupiedCount(), 1u);
  EXPECT_EQ(b.occupiedCount(), 1u);
}

TEST(OccupancyGrid, HandWorkedDistancesToOneCube) {
  // The cube [0, 0.5]^3.
  const OccupancyGrid g(singleVoxel(0.5), Box3{Vec3(-3, -3, -3), Vec3(3, 3, 3)});
  EXPECT_DOUBLE_EQ(g.distanceToOccupied(Vec3(1.5, 0.25, 0.25), 5.0), 1.0);              // face
  EXPECT_DOUBLE_EQ(g.distanceToOccupied(Vec3(1.5, 1.5, 0.25), 5.0), std::sqrt(2.0));    // edge
  EXPECT_DOUBLE_EQ(g.distanceToOccupied(Vec3(-1, -1, -1), 5.0), std::sqrt(3.0));        // corner
  EXPECT_DOUBLE_EQ(g.distanceToOccupied(Vec3(0.25, 0.1, 0.4), 5.0), 0.0);               // inside
  EXPECT_DOUBLE_EQ(g.distanceToOccupied(Vec3(0.5, 0.2, 0.2), 5.0), 0.0);                // on the surface
  EXPECT_DOUBLE_EQ(g.distanceToOccupied(Vec3(1.5, 0.25, 0.25), 0.75), 0.75);            // capped
  EXPECT_TRUE(g.sphereFree(Vec3(1.5, 0.25, 0.25), 1.0));    // touching counts as free
  EXPECT_FALSE(g.sphereFree(Vec3(1.5, 0.25, 0.25), 1.0 + 1e-9));
  EXPECT_DOUBLE_EQ(g.distanceToOccupied(Vec3(NAN, 0, 0), 1.0), 0.0);  // no clearance for a non-finite point
}

// Trial t's random map (voxels of 1, 0.5 or 0.3 m), its grid over part of it, and the grid's index box.
struct RandomGrid {
  double r;
  VoxelMap map;
  OccupancyGrid grid;
  Index3 lo, hi;
  RandomGrid(std::uint64_t seed, int trial)
      : r(trial % 3 == 0 ? 1.0 : (trial % 3 == 1 ? 0.5 : 0.3)),
        map(testing::randomMap(seed, r, -6, 6, 25)),
        grid(map, Box3{Vec3::Constant(-4.0 * r), Vec3::Constant(4.0 * r + 0.1)}),
        lo(grid.minIndex()),
        hi(lo + grid.dims() - Index3::Ones()) {}
};

TEST(OccupancyGrid, DistanceMatchesBruteForceOnRandomMaps) {
  std::mt19937_64 rng(20240611);
  for (int trial = 0; trial < 12; ++trial) {
    const RandomGrid random(1000 + trial, trial);
    const double r = random.r;
    const OccupancyGrid& grid = random.grid;
    std::uniform_real_distribution<double> coord(-7.0 * r, 7.0 * r);
    for (int n = 0; n < 400; ++n) {
      const Vec3 p(coord(rng), coord(rng), coord(rng));
      const double exact = testing::bruteDistance(p, random.map.occupied, r, random.lo, random.hi);
      for (double cap : {0.3, 1.0, 2.5, 100.0}) {
        const double expected = std::min(exact, cap);
        ASSERT_NEAR(grid.distanceToOccupied(p, cap), expected, 1e-12)
            << "trial " << trial << " p " << p.transpose() << " cap " << cap;
      }
    }
  }
}

TEST(OccupancyGrid, HandWorkedSegmentDistancesToOneCube) {
  // The cube [0, 0.5]^3.
  const OccupancyGrid g(singleVoxel(0.5), Box3{Vec3(-3, -3, -3), Vec3(3, 3, 3)});
  // Parallel to the face x = 0.5 at 1 m, past it: the face's distance, though both ends are farther.
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(1.5, -1, 0.25), Vec3(1.5, 1, 0.25), 5.0), 1.0);
  EXPECT_GT(g.distanceToOccupied(Vec3(1.5, -1, 0.25), 5.0), 1.4);
  // Along z past the edge x = y = 0.5 at (1, 1): sqrt(0.5).
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(1, 1, -2), Vec3(1, 1, 2), 5.0), std::sqrt(0.5));
  // Obliquely past the corner (0.5, 0.5, 0.5): the line (1, 0, 0) + t (-1, 1, 0) + (0, 0, 1) at t = 0.5 is
  // (0.5, 0.5, 1), 0.5 above the corner.
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(1, 0, 1), Vec3(0, 1, 1), 5.0), 0.5);
  // Through the cube, and from inside it: 0.
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(-1, -1, -1), Vec3(1, 1, 1), 5.0), 0.0);
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(0.25, 0.25, 0.25), Vec3(2, 2, 2), 5.0), 0.0);
  // Nearest at an end: the corner's distance from (1, 2, 3).
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(1, 2, 3), Vec3(2, 3, 4), 5.0), std::sqrt(0.25 + 2.25 + 6.25));
  // A point segment is the point's distance; a cap caps.
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(1.5, 1.5, 0.25), Vec3(1.5, 1.5, 0.25), 5.0), std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(1.5, -1, 0.25), Vec3(1.5, 1, 0.25), 0.75), 0.75);
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(1.5, -1, 0.25), Vec3(1.5, 1, 0.25), 0.0), 0.0);
  // Non-finite ends: contact, as for points.
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(NAN, 0, 0), Vec3(1, 1, 1), 1.0), 0.0);
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(0, 0, 0), Vec3(INFINITY, 1, 1), 1.0), 0.0);
  // Far from the grid: nothing within the cap.
  EXPECT_DOUBLE_EQ(g.segmentDistanceToOccupied(Vec3(1e300, 0, 0), Vec3(2e300, 0, 0), 1.0), 1.0);
}

TEST(OccupancyGrid, SegmentDistanceMatchesBruteForceOnRandomMaps) {
  std::mt19937_64 rng(20261213);
  for (int trial = 0; trial < 9; ++trial) {
    const RandomGrid random(2000 + trial, trial);
    const double r = random.r;
    const OccupancyGrid& grid = random.grid;
    std::uniform_real_distribution<double> coord(-7.0 * r, 7.0 * r);
    std::normal_distribution<double> offset(0.0, r);
    for (int n = 0; n < 150; ++n) {
      const Vec3 a(coord(rng), coord(rng), coord(rng));
      // Long and short segments, and some along an axis (the slab tests' division by zero).
      Vec3 b = n % 3 == 0 ? Vec3(coord(rng), coord(rng), coord(rng))
                          : Vec3(a + Vec3(offset(rng), offset(rng), offset(rng)));
      if (n % 5 == 0) b.tail<2>() = a.tail<2>();
      const double exact = testing::bruteSegmentDistance(a, b, random.map.occupied, r, random.lo, random.hi);
      for (double cap : {0.3, 1.0, 2.5, 100.0}) {
        const double expected = std::min(exact, cap);
        ASSERT_NEAR(grid.segmentDistanceToOccupied(a, b, cap), expected, 1e-9)
            << "trial " << trial << " a " << a.transpose() << " b " << b.transpose() << " cap " << cap;
      }
    }
  }
}

TEST(OccupancyGrid, UnknownSpaceCanBeOccupied) {
  VoxelMap map;
  map.resolution = 1.0;
  map.occupied.emplace_back(0, 0, 0);
  map.known_free = {Index3(1, 0, 0), Index3(1, 1, 0), Index3(0, 0, 0), Index3(50, 50, 50)};
  const Box3 region{Vec3(0.5, 0.5, 0.5), Vec3(2.5, 2.5, 2.5)};  // voxels 0..2 per axis: 27
  const OccupancyGrid free_grid(map, region, UnknownSpace::free);
  EXPECT_EQ(free_grid.occupiedCount(), 1u);
  const OccupancyGrid grid(map, region, UnknownSpace::occupied);
  EXPECT_EQ(grid.occupiedCount(), 27u - 2u);  // (0,0,0) is both: occupied wins; (50,50,50) is outside
  EXPECT_TRUE(grid.occupied(Index3(0, 0, 0)));
  EXPECT_FALSE(grid.occupied(Index3(1, 0, 0)));
  EXPECT_TRUE(grid.occupied(Index3(2, 2, 2)));
  // In the free voxel (1, 0, 0): 0.5 m from (0, 0, 0) and from the unknown (2, 0, 0) and (1, 0, 1) along x or z,
  // 0.1 m from the unknown (1, 0, 1) at z = 0.9; (1, -1, 0) lies outside the grid and counts as free.
  EXPECT_DOUBLE_EQ(grid.distanceToOccupied(Vec3(1.5, 0.5, 0.5), 3.0), 0.5);
  EXPECT_NEAR(grid.distanceToOccupied(Vec3(1.5, 0.4, 0.9), 3.0), 0.1, 1e-15);
  EXPECT_NEAR(grid.distanceToOccupied(Vec3(1.5, 0.1, 0.5), 3.0), 0.5, 1e-15);
}

TEST(OccupancyGrid, RejectsBadInput) {
  VoxelMap map = singleVoxel(1.0);
  map.source = "scan.bt";
  try {
    OccupancyGrid(map, Box3{Vec3(0, 0, 0), Vec3(1, -1, 1)});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("occupancy region = [(0, 0, 0), (1, -1, 1)]"), std::string::npos)
        << e.what();
  }
  map.resolution = 0.0;
  try {
    OccupancyGrid(map, Box3{Vec3(0, 0, 0), Vec3(1, 1, 1)});
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("map 'scan.bt' resolution = 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace arena
