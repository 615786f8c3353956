#include "arena/environment/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "arena/core/error.hpp"

namespace arena {

namespace {

/// Largest grid accepted (voxels): 2^33 bits is 1 GiB of bitset.
constexpr double kMaxVoxels = 8589934592.0;
/// Index range accepted per axis (Octomap keys span [-32768, 32767]; this leaves room for finer lattices).
constexpr double kMaxIndex = 1073741824.0;

/// Distance along one axis from coordinate x to the closed interval [i r, (i+1) r].
inline double axisDistance(int i, double x, double r) {
  const double lo = i * r;
  const double hi = lo + r;
  return std::max({lo - x, 0.0, x - hi});
}

/// Bit of voxel v in a grid of `dims` voxels from `min`, or -1 outside (64-bit arithmetic: any int index is safe).
inline std::int64_t bitIndex(const Index3& v, const Index3& min, const Index3& dims) {
  std::int64_t d[3];
  for (int a = 0; a < 3; ++a) {
    d[a] = static_cast<std::int64_t>(v[a]) - min[a];
    if (d[a] < 0 || d[a] >= dims[a]) return -1;
  }
  return (d[2] * dims.y() + d[1]) * dims.x() + d[0];
}

/// Position of the first set bit in [first, last] (inclusive), or -1.
std::int64_t findFirstSet(const std::vector<std::uint64_t>& bits, std::int64_t first, std::int64_t last) {
  if (first > last) return -1;
  std::int64_t word = first >> 6;
  const std::int64_t last_word = last >> 6;
  std::uint64_t w = bits[word] & (~std::uint64_t{0} << (first & 63));
  while (true) {
    if (w != 0) {
      const std::int64_t pos = (word << 6) + __builtin_ctzll(w);
      return pos <= last ? pos : -1;
    }
    if (++word > last_word) return -1;
    w = bits[word];
  }
}

/// Position of the last set bit in [first, last] (inclusive), or -1.
std::int64_t findLastSet(const std::vector<std::uint64_t>& bits, std::int64_t first, std::int64_t last) {
  if (first > last) return -1;
  std::int64_t word = last >> 6;
  const std::int64_t first_word = first >> 6;
  const int shift = 63 - static_cast<int>(last & 63);
  std::uint64_t w = bits[word] & (~std::uint64_t{0} >> shift);
  while (true) {
    if (w != 0) {
      const std::int64_t pos = (word << 6) + 63 - __builtin_clzll(w);
      return pos >= first ? pos : -1;
    }
    if (--word < first_word) return -1;
    w = bits[word];
  }
}

/// Squared distance from the point x to the closed box [lo, hi].
inline double pointBoxDistance2(const Vec3& x, const Vec3& lo, const Vec3& hi) {
  double s = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double d = std::max({lo[a] - x[a], 0.0, x[a] - hi[a]});
    s += d * d;
  }
  return s;
}

/// Exact squared distance from the segment a + t d, t in [0, 1], to the closed box [lo, hi]. The squared
/// distance is convex in t and, between the parameters where the segment crosses one of the box's six
/// planes, a quadratic (each axis is either inside its slab, contributing 0, or on one side of it): its
/// minimum is the smallest of the pieces' minima, each at the quadratic's stationary point clamped to its
/// piece.
double segmentBoxDistance2(const Vec3& a, const Vec3& d, const Vec3& lo, const Vec3& hi) {
  double t[8];
  int count = 0;
  t[count++] = 0.0;
  for (int ax = 0; ax < 3; ++ax) {
    if (d[ax] == 0.0) continue;
    for (double plane : {lo[ax], hi[ax]}) {
      const double s = (plane - a[ax]) / d[ax];
      if (s > 0.0 && s < 1.0) t[count++] = s;
    }
  }
  t[count++] = 1.0;
  // Insertion sort of the (at most six) crossings: std::sort on this 8-element array draws GCC 12's
  // -Warray-bounds false positive (its insertion-sort threshold is 16).
  for (int i = 2; i + 1 < count; ++i)
    for (int j = i; j > 1 && t[j] < t[j - 1]; --j) std::swap(t[j], t[j - 1]);
  double best = pointBoxDistance2(a, lo, hi);
  for (int i = 0; i + 1 < count; ++i) {
    const double s0 = t[i], s1 = t[i + 1];
    const Vec3 mid = a + (0.5 * (s0 + s1)) * d;
    // The piece's quadratic: sum over the axes outside their slab of (offset + t d)^2.
    double num = 0.0, den = 0.0;
    for (int ax = 0; ax < 3; ++ax) {
      double offset;
      if (mid[ax] < lo[ax]) {
        offset = a[ax] - lo[ax];
      } else if (mid[ax] > hi[ax]) {
        offset = a[ax] - hi[ax];
      } else {
        continue;
      }
      num -= offset * d[ax];
      den += d[ax] * d[ax];
    }
    const double s = den > 0.0 ? std::min(std::max(num / den, s0), s1) : s0;
    best = std::min(best, pointBoxDistance2(a + s * d, lo, hi));
  }
  return std::min(best, pointBoxDistance2(a + d, lo, hi));
}

}  // namespace

OccupancyGrid::OccupancyGrid(const VoxelMap& map, const Box3& region, UnknownSpace unknown)
    : voxel_size_(map.resolution) {
  const std::string source = map.source.empty() ? std::string("map") : "map '" + map.source + "'";
  require(std::isfinite(voxel_size_) && voxel_size_ > 0.0, source + " resolution", voxel_size_,
          "must be a positive number of metres");
  if (!region.min.allFinite() || !region.max.allFinite() || !region.valid()) {
    throw InvalidInput("occupancy region = " + toString(region) + ": must be finite with min < max on every axis");
  }
  // Every voxel whose closed cube meets the closed region: i r <= max and (i+1) r >= min.
  double count = 1.0;
  Index3 max_index;
  for (int a = 0; a < 3; ++a) {
    const double lo = std::ceil(region.min[a] / voxel_size_) - 1.0;
    const double hi = std::floor(region.max[a] / voxel_size_);
    if (std::abs(lo) > kMaxIndex || std::abs(hi) > kMaxIndex) {
      throw InvalidInput("occupancy region = " + toString(region) + ": too far from the origin for voxels of " +
                         describe(voxel_size_) + " m");
    }
    min_index_[a] = static_cast<int>(lo);
    max_index[a] = static_cast<int>(hi);
    dims_[a] = max_index[a] - min_index_[a] + 1;
    count *= dims_[a];
  }
  if (count > kMaxVoxels) {
    throw InvalidInput("occupancy region = " + toString(region) + ": covers " + describe(count) +
                       " voxels of " + describe(voxel_size_) + " m, more than the limit of 2^33");
  }
  const auto total = static_cast<std::size_t>(count);
  bits_.assign((total + 63) / 64, 0);

  const auto linear = [this](const Index3& v) { return bitIndex(v, min_index_, dims_); };
  if (unknown == UnknownSpace::occupied) {
    // Everything is an obstacle except what the map knows to be free; occupied voxels win over free ones.
    std::fill(bits_.begin(), bits_.end(), ~std::uint64_t{0});
    if (total % 64 != 0) bits_.back() = (std::uint64_t{1} << (total % 64)) - 1;
    for (const Index3& v : map.known_free) {
      const std::int64_t b = linear(v);
      if (b >= 0) bits_[b >> 6] &= ~(std::uint64_t{1} << (b & 63));
    }
  }
  for (const Index3& v : map.occupied) {
    const std::int64_t b = linear(v);
    if (b >= 0) bits_[b >> 6] |= std::uint64_t{1} << (b & 63);
  }
  for (std::uint64_t w : bits_) occupied_count_ += static_cast<std::size_t>(__builtin_popcountll(w));
  row_occupied_.assign((static_cast<std::size_t>(dims_.y()) * dims_.z() + 63) / 64, 0);
  plane_occupied_.assign(dims_.z(), 0);
  for (int k = 0; k < dims_.z(); ++k)
    for (int j = 0; j < dims_.y(); ++j) {
      const std::size_t row = static_cast<std::size_t>(k) * dims_.y() + j;
      const std::int64_t first = static_cast<std::int64_t>(row) * dims_.x();
      if (findFirstSet(bits_, first, first + dims_.x() - 1) < 0) continue;
      row_occupied_[row >> 6] |= std::uint64_t{1} << (row & 63);
      plane_occupied_[k] = 1;
    }
}

bool OccupancyGrid::occupied(const Index3& voxel) const {
  const std::int64_t b = bitIndex(voxel, min_index_, dims_);
  return b >= 0 && ((bits_[b >> 6] >> (b & 63)) & 1U);
}

double OccupancyGrid::distanceToOccupied(const Vec3& p, double cap) const {
  if (!(cap > 0.0)) return cap;
  // A non-finite point has no meaningful clearance; report contact so every caller treats it as a collision.
  if (!p.allFinite()) return 0.0;
  const double r = voxel_size_;
  const double inv_r = 1.0 / r;

  // Voxels whose cube may come closer than `cap`: i r <= x + cap and (i+1) r >= x - cap, clipped to the grid;
  // c is the voxel containing the point, clipped to [lo, hi + 1].
  int lo[3];
  int hi[3];
  int c[3];
  for (int a = 0; a < 3; ++a) {
    const double gmin = min_index_[a];
    const double gmax = min_index_[a] + dims_[a] - 1;
    const double l = std::max(std::ceil((p[a] - cap) * inv_r) - 1.0, gmin);
    const double h = std::min(std::floor((p[a] + cap) * inv_r), gmax);
    if (!(l <= h)) return cap;
    lo[a] = static_cast<int>(l);
    hi[a] = static_cast<int>(h);
    c[a] = static_cast<int>(std::min(std::max(std::floor(p[a] * inv_r), l), h + 1.0));
  }

  // Along each axis the distance to the voxel slabs grows monotonically away from c (upwards from c, downwards
  // from c - 1), so planes and rows are visited from the point outwards and each direction stops at the first
  // slab that is already farther than the best distance found. In a row, the nearest occupied voxel on each side
  // is found by a bit scan, bounded by the remaining reach.
  double best2 = cap * cap;
  const double x = p.x();
  const auto scanRow = [&](int j, int k, double dyz2) {
    if (!rowOccupied(j, k)) return;
    const std::int64_t row =
        ((static_cast<std::int64_t>(k - min_index_.z()) * dims_.y()) + (j - min_index_.y())) * dims_.x() -
        min_index_.x();
    const double reach = std::sqrt(best2 - dyz2);
    const int right_end = static_cast<int>(std::min(std::floor((x + reach) * inv_r), static_cast<double>(hi[0])));
    const int left_end = static_cast<int>(std::max(std::ceil((x - reach) * inv_r) - 1.0, static_cast<double>(lo[0])));
    double dx = -1.0;
    if (c[0] <= right_end) {
      const std::int64_t b = findFirstSet(bits_, row + std::max(c[0], left_end), row + right_end);
      if (b >= 0) dx = axisDistance(static_cast<int>(b - row), x, r);
    }
    if (c[0] - 1 >= left_end) {
      const std::int64_t b = findLastSet(bits_, row + left_end, row + std::min(c[0] - 1, right_end));
      if (b >= 0) {
        const double d = axisDistance(static_cast<int>(b - row), x, r);
        if (dx < 0.0 || d < dx) dx = d;
      }
    }
    if (dx >= 0.0) best2 = std::min(best2, dyz2 + dx * dx);
  };
  const auto scanPlane = [&](int k, double dz2) {
    if (!plane_occupied_[k - min_index_.z()]) return;
    for (int j = c[1]; j <= hi[1]; ++j) {
      const double dy = axisDistance(j, p.y(), r);
      const double dyz2 = dz2 + dy * dy;
      if (dyz2 >= best2) break;
      scanRow(j, k, dyz2);
    }
    for (int j = c[1] - 1; j >= lo[1]; --j) {
      const double dy = axisDistance(j, p.y(), r);
      const double dyz2 = dz2 + dy * dy;
      if (dyz2 >= best2) break;
      scanRow(j, k, dyz2);
    }
  };
  for (int k = c[2]; k <= hi[2]; ++k) {
    const double dz = axisDistance(k, p.z(), r);
    if (dz * dz >= best2) break;
    scanPlane(k, dz * dz);
  }
  for (int k = c[2] - 1; k >= lo[2]; --k) {
    const double dz = axisDistance(k, p.z(), r);
    if (dz * dz >= best2) break;
    scanPlane(k, dz * dz);
  }
  return std::min(std::sqrt(best2), cap);
}

double OccupancyGrid::segmentDistanceToOccupied(const Vec3& a, const Vec3& b, double cap) const {
  if (!(cap > 0.0)) return cap;
  if (!a.allFinite() || !b.allFinite()) return 0.0;
  const double r = voxel_size_;
  const double inv_r = 1.0 / r;
  const Vec3 d = b - a;
  // Voxels whose cube may come closer than `cap` to the segment's bounding box, clipped to the grid.
  int lo[3], hi[3];
  for (int ax = 0; ax < 3; ++ax) {
    const double gmin = min_index_[ax];
    const double gmax = min_index_[ax] + dims_[ax] - 1;
    const double l = std::max(std::ceil((std::min(a[ax], b[ax]) - cap) * inv_r) - 1.0, gmin);
    const double h = std::min(std::floor((std::max(a[ax], b[ax]) + cap) * inv_r), gmax);
    if (!(l <= h)) return cap;
    lo[ax] = static_cast<int>(l);
    hi[ax] = static_cast<int>(h);
  }
  // Each row (j, k) of voxels along x: the parameters where the segment is within the best distance of the
  // row's y and z slabs form an interval; only the row's voxels within that distance of the segment's x over
  // it can come closer, and those are found by bit scans.
  double best2 = cap * cap;
  const auto slabInterval = [&](int ax, int index, double reach, double& t0, double& t1) {
    // t with index r - reach <= a + t d <= (index + 1) r + reach, intersected with [t0, t1].
    const double low = index * r - reach, high = (index + 1) * r + reach;
    if (d[ax] == 0.0) {
      if (a[ax] < low || a[ax] > high) t1 = -1.0;
      return;
    }
    double s0 = (low - a[ax]) / d[ax], s1 = (high - a[ax]) / d[ax];
    if (s0 > s1) std::swap(s0, s1);
    t0 = std::max(t0, s0);
    t1 = std::min(t1, s1);
  };
  for (int k = lo[2]; k <= hi[2]; ++k) {
    if (!plane_occupied_[k - min_index_.z()]) continue;
    for (int j = lo[1]; j <= hi[1]; ++j) {
      if (!rowOccupied(j, k)) continue;
      const double reach = std::sqrt(best2);
      double t0 = 0.0, t1 = 1.0;
      slabInterval(2, k, reach, t0, t1);
      slabInterval(1, j, reach, t0, t1);
      if (!(t0 <= t1)) continue;
      const double x0 = std::min(a.x() + t0 * d.x(), a.x() + t1 * d.x());
      const double x1 = std::max(a.x() + t0 * d.x(), a.x() + t1 * d.x());
      const double first_x = std::max(std::ceil((x0 - reach) * inv_r) - 1.0, static_cast<double>(lo[0]));
      const double last_x = std::min(std::floor((x1 + reach) * inv_r), static_cast<double>(hi[0]));
      if (!(first_x <= last_x)) continue;
      const int first = static_cast<int>(first_x), last = static_cast<int>(last_x);
      const std::int64_t row =
          ((static_cast<std::int64_t>(k - min_index_.z()) * dims_.y()) + (j - min_index_.y())) * dims_.x() -
          min_index_.x();
      for (std::int64_t bit = findFirstSet(bits_, row + first, row + last); bit >= 0;
           bit = findFirstSet(bits_, bit + 1, row + last)) {
        const int i = static_cast<int>(bit - row);
        const Vec3 cube_lo(i * r, j * r, k * r);
        const Vec3 cube_hi = cube_lo + Vec3::Constant(r);
        best2 = std::min(best2, segmentBoxDistance2(a, d, cube_lo, cube_hi));
        if (best2 == 0.0) return 0.0;
      }
    }
  }
  return std::min(std::sqrt(best2), cap);
}

}  // namespace arena
