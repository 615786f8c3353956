#include "arena/scenario/voxel_set.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "arena/core/error.hpp"

namespace arena::scenario {

namespace {

constexpr int kIndexBits = 21;
constexpr std::int64_t kIndexOffset = std::int64_t{1} << (kIndexBits - 1);  // 2^20
constexpr std::uint64_t kIndexMask = (std::uint64_t{1} << kIndexBits) - 1;

std::uint64_t pack(const Index3& v) {
  std::uint64_t key = 0;
  for (int a = 2; a >= 0; --a) key = (key << kIndexBits) | static_cast<std::uint64_t>(v[a] + kIndexOffset);
  return key;
}

Index3 unpack(std::uint64_t key) {
  Index3 v;
  for (int a = 0; a < 3; ++a) {
    v[a] = static_cast<int>(static_cast<std::int64_t>(key & kIndexMask) - kIndexOffset);
    key >>= kIndexBits;
  }
  return v;
}

int floorIndex(double x, double resolution) { return static_cast<int>(std::floor(x / resolution)); }

}  // namespace

VoxelSet::VoxelSet(double resolution) : resolution_(resolution) {
  require(std::isfinite(resolution) && resolution > 0.0, "resolution", resolution,
          "must be a positive number of metres");
}

void VoxelSet::insert(const Index3& voxel) {
  for (int a = 0; a < 3; ++a) {
    if (voxel[a] < -kIndexOffset || voxel[a] >= kIndexOffset) {
      throw InvalidInput("voxel (" + std::to_string(voxel.x()) + ", " + std::to_string(voxel.y()) + ", " +
                         std::to_string(voxel.z()) + "): index outside [-2^20, 2^20); the scene is too large "
                         "for its resolution");
    }
  }
  keys_.insert(pack(voxel));
}

bool VoxelSet::contains(const Index3& voxel) const {
  for (int a = 0; a < 3; ++a) {
    if (voxel[a] < -kIndexOffset || voxel[a] >= kIndexOffset) return false;
  }
  return keys_.count(pack(voxel)) != 0;
}

void VoxelSet::merge(const VoxelSet& other) {
  require(other.resolution_ == resolution_, "resolution", other.resolution_,
          "differs from the resolution of the set it is merged into (" + describe(resolution_) + " m)");
  keys_.insert(other.keys_.begin(), other.keys_.end());
}

std::vector<Index3> VoxelSet::sorted() const {
  // The packed key orders by z, then y, then x.
  std::vector<std::uint64_t> keys(keys_.begin(), keys_.end());
  std::sort(keys.begin(), keys.end());
  std::vector<Index3> out;
  out.reserve(keys.size());
  for (const std::uint64_t key : keys) out.push_back(unpack(key));
  return out;
}

Index3 VoxelSet::voxelOf(const Vec3& p) const {
  require(p.allFinite() && (p.array().abs() / resolution_ < 1e9).all(), "point",
          describe(p.x()) + ", " + describe(p.y()) + ", " + describe(p.z()),
          "must be finite and within 1e9 voxels of the origin");
  return Index3(floorIndex(p.x(), resolution_), floorIndex(p.y(), resolution_), floorIndex(p.z(), resolution_));
}

double segmentBoxDistanceSquared(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi) {
  // f(t) = |p(t) - box|^2 with p(t) = a + t d is a sum of one convex piecewise quadratic per axis, whose pieces
  // change where p(t) crosses a slab plane. Between consecutive breakpoints f is one quadratic, minimised in
  // closed form; the minimum over all pieces is the exact distance.
  const Vec3 d = b - a;
  std::array<double, 8> breaks{};
  std::size_t n = 0;
  breaks[n++] = 0.0;
  for (int axis = 0; axis < 3; ++axis) {
    if (d[axis] == 0.0) continue;
    for (const double plane : {lo[axis], hi[axis]}) {
      const double t = (plane - a[axis]) / d[axis];
      if (t > 0.0 && t < 1.0) breaks[n++] = t;
    }
  }
  breaks[n++] = 1.0;
  for (std::size_t i = 1; i < n; ++i) {  // insertion sort of at most 8 values
    for (std::size_t j = i; j > 0 && breaks[j] < breaks[j - 1]; --j) std::swap(breaks[j], breaks[j - 1]);
  }

  double best = INFINITY;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double t0 = breaks[i];
    const double t1 = breaks[i + 1];
    const double tm = 0.5 * (t0 + t1);
    // The quadratic A t^2 + B t + C of this piece: per axis, the part of p(t) beyond the slab it lies past.
    double qa = 0.0, qb = 0.0, qc = 0.0;
    for (int axis = 0; axis < 3; ++axis) {
      const double x = a[axis] + tm * d[axis];
      double plane;
      if (x < lo[axis]) {
        plane = lo[axis];
      } else if (x > hi[axis]) {
        plane = hi[axis];
      } else {
        continue;
      }
      const double offset = a[axis] - plane;  // (offset + t d)^2
      qa += d[axis] * d[axis];
      qb += 2.0 * offset * d[axis];
      qc += offset * offset;
    }
    const auto f = [&](double t) { return (qa * t + qb) * t + qc; };
    double piece = std::min(f(t0), f(t1));
    if (qa > 0.0) {
      const double t = -qb / (2.0 * qa);
      if (t > t0 && t < t1) piece = std::min(piece, f(t));
    }
    best = std::min(best, std::max(piece, 0.0));
  }
  return best;
}

void addCapsule(VoxelSet& set, const Vec3& a, const Vec3& b, double radius) {
  require(a.allFinite() && b.allFinite(), "segment", "non-finite end", "capsule ends must be finite");
  require(std::isfinite(radius) && radius >= 0.0, "radius", radius, "must be a finite number of metres >= 0");
  const double r = set.resolution();
  // Steps of at most r/2 along the segment: the point of the segment nearest any voxel it reaches is within r/4
  // of a step, so the candidate boxes around the steps hold every such voxel.
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.5 * r))));
  const double reach = radius + 0.25 * r + 1e-9;
  // 1 nm of tolerance: a segment running exactly along a cube face still takes the cube despite rounding.
  const double radius2 = (radius + 1e-9) * (radius + 1e-9);
  for (int s = 0; s <= steps; ++s) {
    const Vec3 p = a + (b - a) * (static_cast<double>(s) / steps);
    const Index3 lo = set.voxelOf(p.array() - reach);
    const Index3 hi = set.voxelOf(p.array() + reach);
    for (int k = lo.z(); k <= hi.z(); ++k)
      for (int j = lo.y(); j <= hi.y(); ++j)
        for (int i = lo.x(); i <= hi.x(); ++i) {
          const Index3 v(i, j, k);
          if (set.contains(v)) continue;
          const Vec3 cube_lo = v.cast<double>() * r;
          const Vec3 cube_hi = cube_lo.array() + r;
          if (segmentBoxDistanceSquared(a, b, cube_lo, cube_hi) <= radius2) set.insert(v);
        }
  }
}

void addPolyline(VoxelSet& set, const std::vector<Vec3>& points, double radius) {
  if (points.size() == 1) addCapsule(set, points[0], points[0], radius);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) addCapsule(set, points[i], points[i + 1], radius);
}

void addSurface(VoxelSet& set, const std::function<double(const Vec3&)>& signed_distance, const Box3& extent) {
  const double r = set.resolution();
  const Index3 lo = set.voxelOf(extent.min);
  const Index3 hi = set.voxelOf(extent.max);
  for (int k = lo.z(); k <= hi.z(); ++k)
    for (int j = lo.y(); j <= hi.y(); ++j)
      for (int i = lo.x(); i <= hi.x(); ++i) {
        const Index3 v(i, j, k);
        const double sd = signed_distance(set.center(v));
        if (sd > -0.5 * r && sd <= 0.5 * r) set.insert(v);
      }
}

void addBoxSurface(VoxelSet& set, const OrientedBox& box) {
  box.validate("box '" + box.label + "'");
  // World-axis half extent of the oriented box: sum over its axes of |column| * half extent.
  const Vec3 half = box.rotation.cwiseAbs() * box.half_extents;
  Box3 extent{box.center - half, box.center + half};
  addSurface(set, [&box](const Vec3& p) { return box.signedDistance(p); }, extent.expanded(set.resolution()));
}

void addSphereSurface(VoxelSet& set, const Vec3& center, double radius) {
  require(center.allFinite(), "sphere centre", "non-finite", "must be finite");
  require(std::isfinite(radius) && radius > 0.0, "sphere radius", radius, "must be positive");
  const Box3 extent{center.array() - radius, center.array() + radius};
  addSurface(set, [&](const Vec3& p) { return (p - center).norm() - radius; }, extent.expanded(set.resolution()));
}

void addGround(VoxelSet& set, double x0, double x1, double y0, double y1,
               const std::function<double(double, double)>& height) {
  require(x0 < x1, "ground x range", describe(x0) + " .. " + describe(x1), "must be increasing");
  require(y0 < y1, "ground y range", describe(y0) + " .. " + describe(y1), "must be increasing");
  const double r = set.resolution();
  const int i0 = static_cast<int>(std::ceil(x0 / r - 0.5));
  const int i1 = static_cast<int>(std::floor(x1 / r - 0.5));
  const int j0 = static_cast<int>(std::ceil(y0 / r - 0.5));
  const int j1 = static_cast<int>(std::floor(y1 / r - 0.5));
  const int nx = i1 - i0 + 1;
  const int ny = j1 - j0 + 1;
  if (nx <= 0 || ny <= 0) return;
  // Top voxel of each column: the one whose cube top is the first lattice plane at or above h.
  std::vector<int> top(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  const auto at = [&](int i, int j) -> int& {
    return top[static_cast<std::size_t>(j - j0) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(i - i0)];
  };
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const double h = height((i + 0.5) * r, (j + 0.5) * r);
      require(std::isfinite(h), "ground height", h, "must be finite");
      at(i, j) = static_cast<int>(std::ceil(h / r - 1e-9)) - 1;
    }
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const int k_top = at(i, j);
      int k_low = k_top - 1;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int ni = i + di;
          const int nj = j + dj;
          if (ni < i0 || ni > i1 || nj < j0 || nj > j1) continue;
          k_low = std::min(k_low, at(ni, nj));
        }
      for (int k = k_low; k <= k_top; ++k) set.insert(Index3(i, j, k));
    }
}

}  // namespace arena::scenario
