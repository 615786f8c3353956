#pragma once
// Oracles for the environment and objectives tests: random voxel maps (seeded) and brute-force distances to
// closed cubes.

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "arena/environment/voxel_map.hpp"

namespace arena::testing {

/// A random map of `count` voxels inside the index box [lo, hi]^3, half of them grown into 2x2x2 blocks so that
/// the union has interior points.
inline VoxelMap randomMap(std::uint64_t seed, double resolution, int lo, int hi, int count) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> index(lo, hi - 1);
  VoxelMap map;
  map.resolution = resolution;
  map.source = "random";
  for (int n = 0; n < count; ++n) {
    const Index3 v(index(rng), index(rng), index(rng));
    if (n % 2 == 0) {
      map.occupied.push_back(v);
    } else {
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
          for (int k = 0; k < 2; ++k) map.occupied.push_back(v + Index3(i, j, k));
    }
  }
  return map;
}

/// Exact distance from p to the closed cube of voxel v.
inline double cubeDistance(const Vec3& p, const Index3& v, double r) {
  double s = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double lo = v[a] * r;
    const double d = std::max({lo - p[a], 0.0, p[a] - (lo + r)});
    s += d * d;
  }
  return std::sqrt(s);
}

/// Exact distance from p to the union of the occupied cubes of `voxels`, counting only voxels inside the
/// index box [box_lo, box_hi] (inclusive), as the occupancy grid does.
inline double bruteDistance(const Vec3& p, const std::vector<Index3>& voxels, double r, const Index3& box_lo,
                            const Index3& box_hi) {
  double best = std::numeric_limits<double>::infinity();
  for (const Index3& v : voxels) {
    if ((v.array() < box_lo.array()).any() || (v.array() > box_hi.array()).any()) continue;
    best = std::min(best, cubeDistance(p, v, r));
  }
  return best;
}

/// Distance from the segment [a, b] to the closed cube of voxel v, by ternary search on the parameter: the
/// distance to a convex set is convex along a segment, so the search converges to the minimum.
inline double segmentCubeDistance(const Vec3& a, const Vec3& b, const Index3& v, double r) {
  double lo = 0.0, hi = 1.0;
  const auto f = [&](double t) { return cubeDistance(a + t * (b - a), v, r); };
  for (int it = 0; it < 100; ++it) {  // (2/3)^100 ~ 2e-18
    const double m1 = lo + (hi - lo) / 3.0, m2 = hi - (hi - lo) / 3.0;
    if (f(m1) <= f(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  return std::min({f(0.0), f(1.0), f(0.5 * (lo + hi))});
}

/// Distance from the segment [a, b] to the union of the occupied cubes inside [box_lo, box_hi].
inline double bruteSegmentDistance(const Vec3& a, const Vec3& b, const std::vector<Index3>& voxels, double r,
                                   const Index3& box_lo, const Index3& box_hi) {
  double best = std::numeric_limits<double>::infinity();
  for (const Index3& v : voxels) {
    if ((v.array() < box_lo.array()).any() || (v.array() > box_hi.array()).any()) continue;
    best = std::min(best, segmentCubeDistance(a, b, v, r));
  }
  return best;
}

}  // namespace arena::testing
