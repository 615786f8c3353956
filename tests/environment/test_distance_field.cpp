// The distance field against brute force: exact node values, the trilinear error bound, the rigorous lower bound.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "arena/core/error.hpp"
#include "arena/environment/distance_field.hpp"
#include "support/brute_force.hpp"

namespace arena {
namespace {

struct Scene {
  VoxelMap map;
  Box3 region;
  Index3 box_lo;
  Index3 box_hi;
};

/// A random map whose grid covers `region` (the same region for the grid and the field, as in Environment).
Scene randomScene(std::uint64_t seed, double r) {
  Scene s;
  s.map = testing::randomMap(seed, r, -5, 5, 14);
  s.region = Box3{Vec3(-4.3 * r, -3.9 * r, -4.0 * r), Vec3(4.1 * r, 4.6 * r, 3.7 * r)};
  return s;
}

/// Node (i, j, k) is interior to the union of closed cubes iff the 8 points h/4 away along the diagonals all lie
/// in occupied cubes (each of them lies in one of the voxels that contain the node).
bool bruteInterior(const Vec3& node, double h, const std::vector<Index3>& voxels, double r, const Index3& lo,
                   const Index3& hi) {
  for (int c = 0; c < 8; ++c) {
    const Vec3 q = node + 0.25 * h * Vec3(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
    if (testing::bruteDistance(q, voxels, r, lo, hi) > 0.0) return false;
  }
  return true;
}

TEST(DistanceField, HandWorkedValuesAroundOneVoxel) {
  // The cube [0, 1]^3, nodes every 0.5 m.
  VoxelMap map;
  map.resolution = 1.0;
  map.occupied.emplace_back(0, 0, 0);
  const Box3 region{Vec3(-3, -3, -3), Vec3(4, 4, 4)};
  const OccupancyGrid grid(map, region);
  const DistanceField field(grid, region, 0.5, 2.0);
  EXPECT_DOUBLE_EQ(field.resolution(), 0.5);
  EXPECT_EQ(field.dims(), Index3(15, 15, 15));
  EXPECT_DOUBLE_EQ(field.region().min.x(), -3.0);
  const auto at = [&](double x, double y, double z) {
    return field.node(static_cast<int>((x + 3) * 2), static_cast<int>((y + 3) * 2), static_cast<int>((z + 3) * 2));
  };
  EXPECT_FLOAT_EQ(at(2.0, 0.5, 0.5), 1.0f);                        // one metre off a face
  EXPECT_FLOAT_EQ(at(1.5, 1.5, 1.5), static_cast<float>(std::sqrt(0.75)));  // off the corner (1, 1, 1)
  EXPECT_FLOAT_EQ(at(1.0, 1.0, 1.0), 0.0f);                        // the corner itself
  EXPECT_FLOAT_EQ(at(0.5, 1.0, 0.5), 0.0f);                        // a face centre
  EXPECT_FLOAT_EQ(at(0.5, 0.5, 0.5), -0.5f);                       // the cube centre: 0.5 m deep
  EXPECT_LE(at(3.5, 3.5, 3.5), 2.0f);                              // clamped at max_distance
  EXPECT_GT(at(3.5, 3.5, 3.5), 2.0f - 1e-6f);
  // Between nodes: trilinear. Half-way between the face-centre node (value 0) and (1.5, 0.5, 0.5) (value 0.5).
  EXPECT_NEAR(field.distance(Vec3(1.25, 0.5, 0.5)), 0.25, 1e-6);
  // lowerBound at a node is the node value; off the nodes it stays below the exact distance.
  EXPECT_NEAR(field.lowerBound(Vec3(2.0, 0.5, 0.5)), 1.0, 1e-6);
  EXPECT_LE(field.lowerBound(Vec3(2.2, 0.7, 0.1)), 1.2);
}

TEST(DistanceField, NodeValuesAreExact) {
  for (int trial = 0; trial < 6; ++trial) {
    const double r = trial % 2 == 0 ? 1.0 : 0.5;
    const int k = 1 + trial % 3;
    const double max_distance = 2.5 * r;
    const Scene s = randomScene(7000 + trial, r);
    const OccupancyGrid grid(s.map, s.region);
    const Index3 lo = grid.minIndex();
    const Index3 hi = lo + grid.dims() - Index3::Ones();
    const DistanceField field(grid, s.region, r / k, max_distance);
    const double h = field.resolution();
    ASSERT_NEAR(h, r / k, 1e-15);
    // Interior nodes and their non-interior neighbours, for the inside values.
    const Index3 dims = field.dims();
    std::vector<char> interior(static_cast<std::size_t>(dims.prod()));
    std::vector<Vec3> outside_nodes;
    const auto nodePosition = [&](int i, int j, int l) { return Vec3(field.region().min + h * Vec3(i, j, l)); };
    int interior_count = 0;
    int surface_count = 0;
    int clamped_count = 0;
    for (int l = 0; l < dims.z(); ++l)
      for (int j = 0; j < dims.y(); ++j)
        for (int i = 0; i < dims.x(); ++i) {
          const Vec3 p = nodePosition(i, j, l);
          const double exact = testing::bruteDistance(p, s.map.occupied, r, lo, hi);
          const float value = field.node(i, j, l);
          if (exact > 0.0) {
            ASSERT_NEAR(value, std::min(exact, max_distance), 1e-5) << "node " << p.transpose();
            ASSERT_LE(value, std::min(exact, max_distance) + 1e-12);  // rounded down (the oracle rounds too)
            clamped_count += exact >= max_distance;
            outside_nodes.push_back(p);
          } else if (bruteInterior(p, h, s.map.occupied, r, lo, hi)) {
            interior[(static_cast<std::size_t>(l) * dims.y() + j) * dims.x() + i] = 1;
            ++interior_count;
          } else {
            ASSERT_EQ(value, 0.0f) << "surface node " << p.transpose();
            outside_nodes.push_back(p);
            ++surface_count;
          }
        }
    // Inside: minus the distance to the nearest non-interior node (brute force over all of them).
    for (int l = 0; l < dims.z(); ++l)
      for (int j = 0; j < dims.y(); ++j)
        for (int i = 0; i < dims.x(); ++i) {
          if (!interior[(static_cast<std::size_t>(l) * dims.y() + j) * dims.x() + i]) continue;
          const Vec3 p = nodePosition(i, j, l);
          double depth = max_distance;
          for (const Vec3& q : outside_nodes) depth = std::min(depth, (q - p).norm());
          ASSERT_NEAR(field.node(i, j, l), -depth, 1e-5) << "interior node " << p.transpose();
          ASSERT_LE(field.node(i, j, l), -h + 1e-6);
        }
    // The scene exercises every kind of node.
    EXPECT_GT(surface_count, 0);
    EXPECT_GT(clamped_count, 0);
    if (k > 1) {
      EXPECT_GT(interior_count, 0);
    }
  }
}

TEST(DistanceField, UnknownSpaceAsObstacleIsExactToo) {
  // Everything unknown is occupied: a few known-free pockets inside a solid block.
  VoxelMap map;
  map.resolution = 1.0;
  for (int i = -2; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j) map.known_free.emplace_back(i, j, 0);
  map.known_free.emplace_back(3, 3, 3);
  map.occupied.emplace_back(0, 0, 0);  // occupied wins over free
  const Box3 region{Vec3(-3.5, -3.5, -3.5), Vec3(3.5, 3.5, 3.5)};
  const OccupancyGrid grid(map, region, UnknownSpace::occupied);
  std::vector<Index3> occupied;
  const Index3 lo = grid.minIndex();
  const Index3 hi = lo + grid.dims() - Index3::Ones();
  for (int c = lo.z(); c <= hi.z(); ++c)
    for (int b = lo.y(); b <= hi.y(); ++b)
      for (int a = lo.x(); a <= hi.x(); ++a)
        if (grid.occupied(Index3(a, b, c))) occupied.emplace_back(a, b, c);
  ASSERT_EQ(occupied.size(), 8u * 8u * 8u - 12u);  // voxels -4..3 per axis; 13 known free, one of them occupied
  const DistanceField field(grid, region, 0.5, 3.0);
  int free_nodes = 0;
  for (int l = 0; l < field.dims().z(); ++l)
    for (int j = 0; j < field.dims().y(); ++j)
      for (int i = 0; i < field.dims().x(); ++i) {
        const Vec3 p = field.region().min + field.resolution() * Vec3(i, j, l);
        const double exact = testing::bruteDistance(p, occupied, 1.0, lo, hi);
        if (exact > 0.0) {
          ASSERT_NEAR(field.node(i, j, l), std::min(exact, 3.0), 1e-5) << p.transpose();
          ++free_nodes;
        } else {
          ASSERT_LE(field.node(i, j, l), 0.0f);
        }
      }
  // Free nodes: the voxel centres (1 + 1 per pocket voxel) and the interior face/edge nodes between free voxels.
  EXPECT_GT(free_nodes, 10);
  // The node (-2.5, -2.5, 2.5) is deep in the solid: its nearest non-interior node is the corner (-2, -1, 1) of the
  // free voxel (-2, -1, 0), at sqrt(0.5^2 + 1.5^2 + 1.5^2).
  EXPECT_NEAR(field.node(2, 2, 12), -std::sqrt(4.75), 1e-6);
}

TEST(DistanceField, TrilinearErrorAndLowerBoundAreRigorous) {
  // Claim: the exact distance d is 1-Lipschitz, so is min(d, max_distance); trilinear weights w_c are convex and
  // sum_c w_c |p - c|^2 = sum over axes of t (1 - t) h^2 <= 3 h^2 / 4, hence in a cell whose 8 node values are
  // exact (>= 0) |trilinear(p) - min(d(p), max_distance)| <= sum_c w_c |p - c| <= h sqrt(3) / 2.
  // And d(p) >= d(c) - |p - c| >= value(c) - |p - c| for every node c (values never exceed d).
  std::mt19937_64 rng(424242);
  for (int trial = 0; trial < 6; ++trial) {
    const double r = trial % 2 == 0 ? 1.0 : 0.5;
    const int k = 1 + trial % 3;
    const double max_distance = 2.0 * r;
    const Scene s = randomScene(9100 + trial, r);
    const OccupancyGrid grid(s.map, s.region);
    const Index3 lo = grid.minIndex();
    const Index3 hi = lo + grid.dims() - Index3::Ones();
    const DistanceField field(grid, s.region, r / k, max_distance);
    const double h = field.resolution();
    const double bound = h * std::sqrt(3.0) / 2.0;
    std::uniform_real_distribution<double> ux(s.region.min.x() - r, s.region.max.x() + r);
    std::uniform_real_distribution<double> uy(s.region.min.y() - r, s.region.max.y() + r);
    std::uniform_real_distribution<double> uz(s.region.min.z() - r, s.region.max.z() + r);
    double worst = 0.0;
    int checked = 0;
    for (int n = 0; n < 3000; ++n) {
      const Vec3 p(ux(rng), uy(rng), uz(rng));
      const double exact = testing::bruteDistance(p, s.map.occupied, r, lo, hi);
      ASSERT_LE(field.lowerBound(p), exact + 1e-9) << "p " << p.transpose();
      if (!field.region().contains(p)) continue;
      // The cell's nodes.
      const Vec3 u = (p - field.region().min) / h;
      const Index3 c = u.array().floor().cast<int>().min(field.dims().array() - 2).matrix();
      bool exact_cell = true;
      for (int corner = 0; corner < 8; ++corner) {
        exact_cell &= field.node(c.x() + (corner & 1), c.y() + ((corner >> 1) & 1), c.z() + ((corner >> 2) & 1)) >= 0;
      }
      if (!exact_cell) continue;
      const double error = std::abs(field.distance(p) - std::min(exact, max_distance));
      ASSERT_LE(error, bound + 1e-5) << "p " << p.transpose();
      worst = std::max(worst, error);
      ++checked;
    }
    EXPECT_GT(checked, 1000);
    EXPECT_GT(worst, 0.0);  // the field is not trivially exact between nodes
  }
}

TEST(DistanceField, GradientIsTheTrilinearDerivative) {
  const Scene s = randomScene(31337, 1.0);
  const OccupancyGrid grid(s.map, s.region);
  const DistanceField field(grid, s.region, 0.5, 3.0);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int n = 0; n < 200; ++n) {
    const Vec3 p(u(rng), u(rng), u(rng));
    Vec3 g;
    const double d = field.distance(p, g);
    EXPECT_DOUBLE_EQ(d, field.distance(p));
    // Central differences small enough to stay inside the cell, except right at a cell face.
    const double e = 1e-6;
    for (int a = 0; a < 3; ++a) {
      const double t = (p[a] - field.region().min[a]) / field.resolution();
      if (std::abs(t - std::round(t)) < 1e-4) continue;
      Vec3 pp = p, pm = p;
      pp[a] += e;
      pm[a] -= e;
      EXPECT_NEAR(g[a], (field.distance(pp) - field.distance(pm)) / (2 * e), 1e-5);
    }
  }
}

TEST(DistanceField, BatchLookupEqualsOneLookupPerPoint) {
  const Scene s = randomScene(4242, 1.0);
  const OccupancyGrid grid(s.map, s.region);
  const DistanceField field(grid, s.region, 0.5, 3.0);
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-6.0, 6.0);  // inside and outside the region
  std::vector<Vec3> points;
  for (int n = 0; n < 300; ++n) points.emplace_back(u(rng), u(rng), u(rng));
  points.emplace_back(std::nan(""), 0.0, 0.0);
  points.emplace_back(0.0, std::nan(""), 0.0);
  points.emplace_back(0.0, 0.0, std::nan(""));  // 303 points: the lanes and a remainder of 3
  std::vector<double> batch(points.size(), -99.0);
  field.distances(points.data(), static_cast<int>(points.size()), batch.data());
  // The same from one array per axis (the evaluator's layout), from every start so that each point passes
  // through every lane and the remainder.
  std::vector<double> axes[3];
  for (const Vec3& p : points)
    for (int a = 0; a < 3; ++a) axes[a].push_back(p[a]);
  double spread = 0.0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    EXPECT_EQ(batch[k], field.distance(points[k])) << "point " << k;
    spread = std::max(spread, std::abs(batch[k] - batch[0]));
  }
  for (int start = 0; start < 4; ++start) {
    const int count = static_cast<int>(points.size()) - start;
    std::vector<double> lanes(count, -99.0);
    field.distances(axes[0].data() + start, axes[1].data() + start, axes[2].data() + start, count, lanes.data());
    for (int k = 0; k < count; ++k) EXPECT_EQ(lanes[k], field.distance(points[start + k])) << "point " << start + k;
  }
  EXPECT_GT(spread, 0.5);  // the points do see different values
}

TEST(DistanceField, OutsideTheRegionTheFieldIsProjectedOntoIt) {
  const Scene s = randomScene(11, 1.0);
  const OccupancyGrid grid(s.map, s.region);
  const DistanceField field(grid, s.region, 1.0, 3.0);
  const Vec3 inside(field.region().max.x(), 0.3, -0.2);
  Vec3 g;
  EXPECT_DOUBLE_EQ(field.distance(inside + Vec3(7, 0, 0), g), field.distance(inside));
  EXPECT_EQ(g.x(), 0.0);
}

TEST(DistanceField, ThreadsBuildTheSameField) {
  // Every node bit-identical for 1, 2 and 3 threads (the lines of each pass are independent), on maps with
  // interior nodes (the signed pass) and at two lattice refinements.
  for (int trial = 0; trial < 4; ++trial) {
    const double r = trial % 2 == 0 ? 1.0 : 0.5;
    const int k = 1 + trial % 2;
    const Scene s = randomScene(9100 + trial, r);
    const OccupancyGrid grid(s.map, s.region);
    const DistanceField one(grid, s.region, r / k, 2.5 * r, 1);
    for (int threads : {2, 3}) {
      const DistanceField many(grid, s.region, r / k, 2.5 * r, threads);
      ASSERT_EQ(many.dims(), one.dims());
      int negative = 0;
      for (int l = 0; l < one.dims().z(); ++l)
        for (int j = 0; j < one.dims().y(); ++j)
          for (int i = 0; i < one.dims().x(); ++i) {
            ASSERT_EQ(many.node(i, j, l), one.node(i, j, l)) << "trial " << trial << " threads " << threads;
            negative += one.node(i, j, l) < 0.0f;
          }
      EXPECT_GT(negative, 0) << "trial " << trial;  // the signed pass ran
    }
  }
}

TEST(DistanceField, RejectsBadSettings) {
  VoxelMap map;
  map.resolution = 1.0;
  map.occupied.emplace_back(0, 0, 0);
  const Box3 region{Vec3(-2, -2, -2), Vec3(2, 2, 2)};
  const OccupancyGrid grid(map, region);
  const auto message = [&](double resolution, double max_distance, const Box3& box) {
    try {
      DistanceField(grid, box, resolution, max_distance);
    } catch (const InvalidInput& e) {
      return std::string(e.what());
    }
    return std::string("no exception");
  };
  EXPECT_NE(message(0.3, 2.0, region).find("resolution = 0.3: must be the voxel size 1 divided by"),
            std::string::npos);
  EXPECT_NE(message(1.5, 2.0, region).find("resolution = 1.5"), std::string::npos);
  EXPECT_NE(message(-0.5, 2.0, region).find("resolution = -0.5"), std::string::npos);
  EXPECT_NE(message(0.5, 0.0, region).find("max_distance = 0"), std::string::npos);
  EXPECT_NE(message(0.5, NAN, region).find("max_distance = nan"), std::string::npos);
  EXPECT_NE(message(0.5, 2.0, Box3{Vec3(0, 0, 0), Vec3(0, 1, 1)}).find("field region"), std::string::npos);
  try {
    DistanceField(grid, region, 0.5, 2.0, 0);
    ADD_FAILURE() << "no exception for 0 threads";
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("threads = 0"), std::string::npos) << e.what();
  }
  // 1/3 of a voxel within 1e-9 is accepted and snapped to exactly voxel / 3.
  const DistanceField third(grid, region, 1.0 / 3.0 + 5e-10, 1.0);
  EXPECT_DOUBLE_EQ(third.resolution(), 1.0 / 3.0);
}

}  // namespace
}  // namespace arena
