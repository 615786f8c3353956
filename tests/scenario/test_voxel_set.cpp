// Voxelisation of procedural geometry: exact segment-box distance, supercover chains with no gap, closed hollow
// shells, ground without holes.
#include "arena/scenario/voxel_set.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <random>
#include <set>

#include "arena/core/error.hpp"

namespace {

using arena::Index3;
using arena::Vec3;
using arena::scenario::VoxelSet;

double pointBoxDistance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
}

/// Brute-force oracle: the distance to a box is convex along the segment, so its minimiser lies within one
/// step of the best of 201 samples; golden section refines it there.
double oracleDistance(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi) {
  double best_t = 0.0;
  double best = INFINITY;
  for (int i = 0; i <= 200; ++i) {
    const double t = i / 200.0;
    const double d = pointBoxDistance(a + t * (b - a), lo, hi);
    if (d < best) {
      best = d;
      best_t = t;
    }
  }
  double l = std::max(0.0, best_t - 0.005), h = std::min(1.0, best_t + 0.005);
  for (int it = 0; it < 80; ++it) {
    const double m1 = l + (h - l) * 0.381966, m2 = h - (h - l) * 0.381966;
    if (pointBoxDistance(a + m1 * (b - a), lo, hi) < pointBoxDistance(a + m2 * (b - a), lo, hi)) {
      h = m2;
    } else {
      l = m1;
    }
  }
  return std::min(best, pointBoxDistance(a + 0.5 * (l + h) * (b - a), lo, hi));
}

/// Number of 26-connected components of a voxel set.
int components26(const std::vector<Index3>& voxels) {
  std::set<std::tuple<int, int, int>> remaining;
  for (const Index3& v : voxels) remaining.insert({v.x(), v.y(), v.z()});
  int count = 0;
  while (!remaining.empty()) {
    ++count;
    std::queue<std::tuple<int, int, int>> queue;
    queue.push(*remaining.begin());
    remaining.erase(remaining.begin());
    while (!queue.empty()) {
      const auto [x, y, z] = queue.front();
      queue.pop();
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const auto it = remaining.find({x + dx, y + dy, z + dz});
            if (it == remaining.end()) continue;
            queue.push(*it);
            remaining.erase(it);
          }
    }
  }
  return count;
}

/// True iff a 6-connected walk through free voxels leads from `inside` out of the box [lo, hi] of indices.
bool escapes6(const VoxelSet& set, const Index3& inside, const Index3& lo, const Index3& hi) {
  std::set<std::tuple<int, int, int>> seen;
  std::queue<Index3> queue;
  queue.push(inside);
  seen.insert({inside.x(), inside.y(), inside.z()});
  while (!queue.empty()) {
    const Index3 v = queue.front();
    queue.pop();
    if ((v.array() < lo.array()).any() || (v.array() > hi.array()).any()) return true;
    for (int a = 0; a < 3; ++a)
      for (const int step : {-1, 1}) {
        Index3 n = v;
        n[a] += step;
        if (set.contains(n) || !seen.insert({n.x(), n.y(), n.z()}).second) continue;
        queue.push(n);
      }
  }
  return false;
}

TEST(SegmentBoxDistance, HandWorkedCases) {
  const Vec3 lo(0, 0, 0), hi(1, 1, 1);
  // Through the box: 0. Parallel to the top face, 2 m above it: 2. Pointing away from a corner: |a - corner|.
  EXPECT_EQ(arena::scenario::segmentBoxDistanceSquared(Vec3(-1, 0.5, 0.5), Vec3(2, 0.5, 0.5), lo, hi), 0.0);
  EXPECT_DOUBLE_EQ(arena::scenario::segmentBoxDistanceSquared(Vec3(-5, 0.5, 3), Vec3(5, 0.5, 3), lo, hi), 4.0);
  EXPECT_DOUBLE_EQ(arena::scenario::segmentBoxDistanceSquared(Vec3(2, 2, 2), Vec3(3, 4, 5), lo, hi), 3.0);
  // Crossing diagonally past an edge: the segment x + y = 3 (z = 0.5) is sqrt(2)/2 from the edge x = y = 1.
  EXPECT_NEAR(arena::scenario::segmentBoxDistanceSquared(Vec3(3, 0, 0.5), Vec3(0, 3, 0.5), lo, hi), 0.5, 1e-15);
  // A degenerate segment is a point.
  EXPECT_DOUBLE_EQ(arena::scenario::segmentBoxDistanceSquared(Vec3(1, 3, 1), Vec3(1, 3, 1), lo, hi), 4.0);
}

TEST(SegmentBoxDistance, MatchesBruteForceOracle) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 4.0);
  const Vec3 lo(0, 0, 0), hi(1, 0.5, 2);
  for (int i = 0; i < 300; ++i) {
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    const double exact = std::sqrt(arena::scenario::segmentBoxDistanceSquared(a, b, lo, hi));
    EXPECT_NEAR(exact, oracleDistance(a, b, lo, hi), 1e-7) << "segment " << i;
  }
}

TEST(Capsule, ZeroRadiusIsTheExactSupercover) {
  // Every voxel of a 4 m box around the segment is tested against the oracle: in the set iff its closed cube
  // meets the segment.
  const double r = 0.5;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0.0, 4.0);
  for (int s = 0; s < 20; ++s) {
    VoxelSet set(r);
    const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng));
    arena::scenario::addCapsule(set, a, b, 0.0);
    for (int k = -1; k < 9; ++k)
      for (int j = -1; j < 9; ++j)
        for (int i = -1; i < 9; ++i) {
          const Vec3 clo = Vec3(i, j, k) * r;
          const bool meets = oracleDistance(a, b, clo, clo.array() + r) < 1e-9;
          EXPECT_EQ(set.contains(Index3(i, j, k)), meets) << "segment " << s << " voxel " << i << " " << j << " " << k;
        }
    EXPECT_EQ(components26(set.sorted()), 1);
    EXPECT_TRUE(set.contains(set.voxelOf(a)));
    EXPECT_TRUE(set.contains(set.voxelOf(b)));
  }
}

TEST(Capsule, RadiusTakesEveryCubeWithinIt) {
  const double r = 0.5, radius = 0.3;
  VoxelSet set(r);
  const Vec3 a(0.1, 0.2, 0.3), b(3.7, 2.1, 1.4);
  arena::scenario::addCapsule(set, a, b, radius);
  std::size_t inside = 0;
  for (int k = -3; k < 7; ++k)
    for (int j = -3; j < 8; ++j)
      for (int i = -3; i < 11; ++i) {
        const Vec3 clo = Vec3(i, j, k) * r;
        const bool within = oracleDistance(a, b, clo, clo.array() + r) <= radius + 1e-9;
        EXPECT_EQ(set.contains(Index3(i, j, k)), within) << i << " " << j << " " << k;
        inside += within ? 1 : 0;
      }
  EXPECT_EQ(set.size(), inside);
}

TEST(Polyline, RandomCurvesAreConnectedChainsAtEveryResolution) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> step(0.0, 0.7);
  for (const double r : {0.25, 0.5, 1.0}) {
    for (int trial = 0; trial < 10; ++trial) {
      std::vector<Vec3> points = {Vec3(0.123, -0.456, 7.89)};
      for (int i = 0; i < 60; ++i) points.push_back(points.back() + Vec3(step(rng), step(rng), step(rng)));
      VoxelSet set(r);
      arena::scenario::addPolyline(set, points, 0.0);
      EXPECT_EQ(components26(set.sorted()), 1) << "resolution " << r << " trial " << trial;
      for (const Vec3& p : points) EXPECT_TRUE(set.contains(set.voxelOf(p)));
    }
  }
}

TEST(BoxSurface, AlignedCubeHasItsSixFaceLayersAndIsHollow) {
  // [0, 3]^3 at 1 m: the faces lie on lattice planes; the voxels whose centre is within half a voxel of the
  // surface are the 9 face-neighbours outside each face (edge and corner voxels are sqrt(0.5) away): 54.
  VoxelSet set(1.0);
  arena::scenario::addBoxSurface(set, arena::OrientedBox::fromYawPitchRoll("cube", Vec3(1.5, 1.5, 1.5), Vec3(1.5, 1.5, 1.5), 0, 0, 0));
  EXPECT_EQ(set.size(), 54u);
  EXPECT_TRUE(set.contains(Index3(-1, 1, 1)));
  EXPECT_TRUE(set.contains(Index3(3, 0, 2)));
  EXPECT_FALSE(set.contains(Index3(-1, -1, 1)));
  EXPECT_FALSE(set.contains(Index3(1, 1, 1)));
  EXPECT_FALSE(escapes6(set, Index3(1, 1, 1), Index3(-2, -2, -2), Index3(4, 4, 4)));
}

TEST(BoxSurface, RotatedBoxIsAClosedShellOnTheSurface) {
  const double r = 0.5;
  const auto box = arena::OrientedBox::fromYawPitchRoll("b", Vec3(3.1, -2.2, 4.3), Vec3(4.0, 2.5, 3.0), 0.6, 0.2, -0.1);
  VoxelSet set(r);
  arena::scenario::addBoxSurface(set, box);
  for (const Index3& v : set.sorted()) EXPECT_LE(std::abs(box.signedDistance(set.center(v))), 0.5 * r + 1e-12);
  EXPECT_FALSE(set.contains(set.voxelOf(box.center)));
  const Index3 c = set.voxelOf(box.center);
  EXPECT_FALSE(escapes6(set, c, c - Index3::Constant(14), c + Index3::Constant(14)));
}

TEST(BoxSurface, PlateThinnerThanAVoxelStillBlocks) {
  // A 5 cm fence panel at 0.5 m, in the plane y = 0.13: voxel centres with |y - 0.13| < 0.275 form exactly
  // the layer j = 0 over the panel's extent x in [-3, 3], z in [0, 2] (grown by half a voxel).
  VoxelSet aligned(0.5);
  arena::scenario::addBoxSurface(aligned, arena::OrientedBox::fromYawPitchRoll("panel", Vec3(0, 0.13, 1), Vec3(3, 0.025, 1), 0, 0, 0));
  for (const Index3& v : aligned.sorted()) EXPECT_EQ(v.y(), 0);
  for (int k = 0; k < 4; ++k)
    for (int i = -6; i < 6; ++i) EXPECT_TRUE(aligned.contains(Index3(i, 0, k))) << i << " " << k;
  // Rotated by 0.4 rad: every column along y under the panel holds a voxel within one of the panel's point.
  const auto box = arena::OrientedBox::fromYawPitchRoll("panel", Vec3(0, 0, 1), Vec3(3, 0.025, 1), 0.4, 0, 0);
  VoxelSet set(0.5);
  arena::scenario::addBoxSurface(set, box);
  for (double s = -2.9; s <= 2.9; s += 0.1)
    for (double z = 0.1; z <= 1.9; z += 0.1) {
      const Index3 v = set.voxelOf(box.center + box.rotation * Vec3(s, 0, z - 1));
      EXPECT_TRUE(set.contains(v) || set.contains(v + Index3(0, 1, 0)) || set.contains(v - Index3(0, 1, 0)))
          << s << " " << z;
    }
}

TEST(SphereSurface, ClosedHollowAndOnTheSphere) {
  const double r = 0.5;
  VoxelSet set(r);
  const Vec3 c(1.3, 2.7, 9.1);
  arena::scenario::addSphereSurface(set, c, 2.5);
  for (const Index3& v : set.sorted()) EXPECT_LE(std::abs((set.center(v) - c).norm() - 2.5), 0.5 * r + 1e-12);
  const Index3 ci = set.voxelOf(c);
  EXPECT_FALSE(set.contains(ci));
  EXPECT_FALSE(escapes6(set, ci, ci - Index3::Constant(8), ci + Index3::Constant(8)));
  EXPECT_THROW(arena::scenario::addSphereSurface(set, c, -1.0), arena::InvalidInput);
}

TEST(Ground, FlatGroundIsTwoLayersUnderZero) {
  VoxelSet set(1.0);
  arena::scenario::addGround(set, 0.0, 10.0, 0.0, 10.0, [](double, double) { return 0.0; });
  EXPECT_EQ(set.size(), 200u);
  for (const Index3& v : set.sorted()) {
    EXPECT_TRUE(v.z() == -1 || v.z() == -2);
    EXPECT_TRUE(v.x() >= 0 && v.x() < 10 && v.y() >= 0 && v.y() < 10);
  }
}

TEST(Ground, SteepGroundHasNoHole) {
  // h = 1.7 x: neighbouring column tops differ by 1.7 voxels; filling down to the lowest neighbour keeps the
  // surface closed: nothing 6-connected passes from above to below.
  VoxelSet set(0.5);
  arena::scenario::addGround(set, 0.0, 6.0, 0.0, 6.0, [](double x, double y) { return 1.7 * x + 0.3 * y; });
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 12; ++i) {
      const double h = 1.7 * (i + 0.5) * 0.5 + 0.3 * (j + 0.5) * 0.5;
      const int top = static_cast<int>(std::ceil(h / 0.5 - 1e-9)) - 1;
      EXPECT_TRUE(set.contains(Index3(i, j, top)));
      EXPECT_FALSE(set.contains(Index3(i, j, top + 1)));
    }
  // Walk down each column from above: the first voxel met is the top; then 6-connected free paths from above
  // the surface cannot reach below it inside the patch.
  for (int j = 1; j < 11; ++j)
    for (int i = 1; i < 11; ++i) {
      for (int a = 0; a < 2; ++a) {
        // Any two 6-neighbouring columns overlap in height, so no gap between them.
        const Index3 n = a == 0 ? Index3(i + 1, j, 0) : Index3(i, j + 1, 0);
        int lo_a = 1000, hi_a = -1000, lo_b = 1000, hi_b = -1000;
        for (int k = -5; k < 40; ++k) {
          if (set.contains(Index3(i, j, k))) lo_a = std::min(lo_a, k), hi_a = std::max(hi_a, k);
          if (set.contains(Index3(n.x(), n.y(), k))) lo_b = std::min(lo_b, k), hi_b = std::max(hi_b, k);
        }
        EXPECT_TRUE(lo_a <= hi_b && lo_b <= hi_a) << i << " " << j;
      }
    }
}

TEST(VoxelSet, SortedOrderIsZYXAndRejectsBadInput) {
  VoxelSet set(0.5);
  set.insert(Index3(1, 0, 0));
  set.insert(Index3(0, 1, 0));
  set.insert(Index3(0, 0, 1));
  set.insert(Index3(-1, 0, 0));
  set.insert(Index3(1, 0, 0));
  const std::vector<Index3> s = set.sorted();
  ASSERT_EQ(s.size(), 4u);
  EXPECT_EQ(s[0], Index3(-1, 0, 0));
  EXPECT_EQ(s[1], Index3(1, 0, 0));
  EXPECT_EQ(s[2], Index3(0, 1, 0));
  EXPECT_EQ(s[3], Index3(0, 0, 1));
  EXPECT_EQ(set.voxelOf(Vec3(-0.01, 0.5, 0.49)), Index3(-1, 1, 0));
  EXPECT_THROW(VoxelSet(0.0), arena::InvalidInput);
  EXPECT_THROW(VoxelSet(NAN), arena::InvalidInput);
  EXPECT_THROW(set.insert(Index3(1 << 21, 0, 0)), arena::InvalidInput);
  VoxelSet other(1.0);
  EXPECT_THROW(set.merge(other), arena::InvalidInput);
  EXPECT_THROW(arena::scenario::addCapsule(set, Vec3(0, 0, 0), Vec3(1, 1, 1), -0.1), arena::InvalidInput);
}

}  // namespace
