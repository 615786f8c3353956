#include "arena/environment/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <sstream>

#include "core/target_clones.hpp"
#include "arena/core/error.hpp"
#include "arena/core/parallel.hpp"

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace arena {

// Construction (the paper's SDF, Sec. IV-A, built exactly):
//  1. Nodes n h (h = voxel / k) form a lattice containing every voxel corner. A node is occupied when it lies in a
//     closed occupied cube, and interior when every voxel whose closed cube contains it is occupied (it is then an
//     interior point of the union of cubes); occupied nodes that are not interior lie on the obstacle surface.
//  2. The nearest point of a closed cube [a h, b h]^3 (a, b integers) to a node is obtained by clamping each
//     coordinate to [a h, b h]: it is a node of the cube. So the distance from a node to the union of occupied
//     cubes equals h times the distance (in node steps) to the nearest occupied node: the exact squared Euclidean
//     distance transform of the node lattice (Felzenszwalb & Huttenlocher, "Distance Transforms of Sampled
//     Functions", 2012: lower envelope of parabolas, one separable pass per axis) gives exact node values.
//  3. Inside, the same transform from the non-interior nodes gives minus the depth of each interior node
//     (surface nodes keep 0, their exact distance).
// Values are clamped at +-max_distance and stored as float rounded towards -infinity, so a stored value never
// exceeds the exact distance (rounding included): this is what makes lowerBound() rigorous.
//
// Exactness is relative to the occupied cubes of `occupancy` that meet the node lattice's box. Cubes of the grid
// lying wholly outside that box are not seen; Environment builds the grid and the field over the same region, so
// there every cube of the grid is seen.

namespace {

/// Node counts accepted (4 GiB of floats).
constexpr double kMaxNodes = 1073741824.0;

inline int floorDiv(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/// Asks the kernel to back [data, data + bytes) with transparent huge pages where it can. Filling a field of tens
/// of MB otherwise takes one page fault per 4 KiB, a large part of the build on virtual machines
/// (bench_environment times the build). Purely advisory: nothing changes where it is not supported.
void adviseHugePages(void* data, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{1} << 21;
  const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data;
  (void)bytes;
#endif
}

/// Largest float not above `v`.
inline float floatBelow(double v) {
  float f = static_cast<float>(v);
  if (static_cast<double>(f) > v) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}

/// Scratch buffers of the 1-D transform.
struct Scratch {
  std::vector<double> f;
  std::vector<double> z;
  std::vector<int> v;
  explicit Scratch(int n) : f(n), z(n + 1), v(n) {}
};

/// One line of the squared EDT: out[q] = min(cap, min_p f[p] + (q - p)^2) (Felzenszwalb & Huttenlocher,
/// algorithm DT(f)). Only samples below `cap` become parabolas: min(D, cap) = min over those, capped.
void transformLine(const double* f, int n, double cap, double* out, Scratch& s) {
  int top = -1;
  for (int q = 0; q < n; ++q) {
    if (f[q] >= cap) continue;
    const double fq = f[q] + static_cast<double>(q) * q;
    double cross = -std::numeric_limits<double>::infinity();
    while (top >= 0) {
      const int p = s.v[top];
      cross = (fq - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
      if (cross > s.z[top]) break;
      --top;
    }
    ++top;
    s.v[top] = q;
    s.z[top] = top == 0 ? -std::numeric_limits<double>::infinity() : cross;
    s.z[top + 1] = std::numeric_limits<double>::infinity();
  }
  if (top < 0) {
    std::fill(out, out + n, cap);
    return;
  }
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (s.z[j + 1] < q) ++j;
    const int p = s.v[j];
    const double d = static_cast<double>(q - p) * (q - p) + f[p];
    out[q] = d < cap ? d : cap;
  }
}

/// The squared EDT of `data` (values 0 at sites, `cap` elsewhere, in node steps squared), in place, one pass per
/// axis, each pass's independent lines spread over `threads` threads (by plane). Lines without any site or
/// without any non-zero value are left as they are (the transform is the identity on them).
void squaredTransform(std::vector<float>& data, const Index3& dims, double cap, int threads) {
  const int nx = dims.x();
  const int ny = dims.y();
  const int nz = dims.z();
  const int longest = std::max({nx, ny, nz});
  constexpr int kBlock = 16;  // consecutive x columns transformed together for cache-friendly strided passes
  // One set of buffers per thread at most: a plane's lines use one set.
  struct Buffers {
    Scratch s;
    std::vector<double> in, out;
    explicit Buffers(int n) : s(n), in(static_cast<std::size_t>(kBlock) * n), out(static_cast<std::size_t>(kBlock) * n) {}
  };
  std::mutex pool_lock;
  std::vector<std::unique_ptr<Buffers>> pool;
  const auto forEachPlane = [&](int count, const std::function<void(int, Buffers&)>& body) {
    parallelFor(static_cast<std::size_t>(count), threads, [&](std::size_t i) {
      std::unique_ptr<Buffers> b;
      {
        std::lock_guard<std::mutex> guard(pool_lock);
        if (!pool.empty()) {
          b = std::move(pool.back());
          pool.pop_back();
        }
      }
      if (!b) b = std::make_unique<Buffers>(longest);
      body(static_cast<int>(i), *b);
      std::lock_guard<std::mutex> guard(pool_lock);
      pool.push_back(std::move(b));
    });
  };

  // Pass along x: contiguous rows, plane by plane.
  forEachPlane(nz, [&](int zz, Buffers& b) {
    for (int yy = 0; yy < ny; ++yy) {
      float* row = data.data() + (static_cast<std::size_t>(zz) * ny + yy) * nx;
      bool has_site = false;
      bool has_other = false;
      for (int x = 0; x < nx; ++x) {
        has_site |= row[x] < cap;
        has_other |= row[x] > 0.0f;
      }
      if (!has_site || !has_other) continue;
      for (int x = 0; x < nx; ++x) b.in[x] = row[x];
      transformLine(b.in.data(), nx, cap, b.out.data(), b.s);
      for (int x = 0; x < nx; ++x) row[x] = static_cast<float>(b.out[x]);
    }
  });

  // Passes along y and z: lines of `n` samples `stride` apart, gathered kBlock columns at a time.
  const auto stridedPass = [&](int n, std::size_t stride, int outer, std::size_t outer_stride) {
    forEachPlane(outer, [&](int o, Buffers& buffers) {
      double* in = buffers.in.data();
      double* out = buffers.out.data();
      for (int x0 = 0; x0 < nx; x0 += kBlock) {
        const int width = std::min(kBlock, nx - x0);
        float* base = data.data() + o * outer_stride + x0;
        bool any = false;
        for (int t = 0; t < n; ++t) {
          const float* src = base + t * stride;
          for (int b = 0; b < width; ++b) in[static_cast<std::size_t>(b) * n + t] = src[b];
        }
        for (int b = 0; b < width; ++b) {
          const double* line = in + static_cast<std::size_t>(b) * n;
          bool has_site = false;
          bool has_other = false;
          for (int t = 0; t < n; ++t) {
            has_site |= line[t] < cap;
            has_other |= line[t] > 0.0;
          }
          double* result = out + static_cast<std::size_t>(b) * n;
          if (has_site && has_other) {
            transformLine(line, n, cap, result, buffers.s);
            any = true;
          } else {
            std::copy(line, line + n, result);
          }
        }
        if (!any) continue;
        for (int t = 0; t < n; ++t) {
          float* dst = base + t * stride;
          for (int b = 0; b < width; ++b) dst[b] = static_cast<float>(out[static_cast<std::size_t>(b) * n + t]);
        }
      }
    });
  };
  const std::size_t plane = static_cast<std::size_t>(nx) * ny;
  stridedPass(ny, nx, nz, plane);  // along y, for each z plane
  stridedPass(nz, plane, ny, nx);  // along z, for each y
}

}  // namespace

int voxelFraction(double voxel_size, double resolution) {
  const double k = std::round(voxel_size / resolution);
  return k >= 1.0 && k <= 1024.0 && std::abs(voxel_size / k - resolution) <= 1e-9 ? static_cast<int>(k) : 0;
}

DistanceField::DistanceField(const OccupancyGrid& occupancy, const Box3& region, double resolution,
                             double max_distance, int threads)
    : max_distance_(max_distance) {
  const double voxel = occupancy.voxelSize();
  require(std::isfinite(max_distance) && max_distance > 0.0, "max_distance", max_distance,
          "must be a positive number of metres");
  require(std::isfinite(resolution) && resolution > 0.0, "resolution", resolution,
          "must be a positive number of metres");
  const int k = voxelFraction(voxel, resolution);
  require(k > 0, "resolution", resolution,
          "must be the voxel size " + describe(voxel) + " divided by an integer from 1 to 1024");
  h_ = voxel / k;  // exactly a divisor of the voxel, so that voxel corners are nodes
  inv_h_ = 1.0 / h_;
  require(threads >= 1, "threads", threads, "must be at least 1");
  require(max_distance * inv_h_ <= kMaxNodesToMaxDistance, "max_distance", max_distance,
          "must be at most " + describe(kMaxNodesToMaxDistance) + " field nodes (" +
              describe(kMaxNodesToMaxDistance * h_) + " m at resolution " + describe(h_) + " m)");
  if (!region.min.allFinite() || !region.max.allFinite() || !region.valid()) {
    throw InvalidInput("field region = " + toString(region) + ": must be finite with min < max on every axis");
  }

  // The node lattice: whole cells covering the region, node (0, 0, 0) at absolute node index `origin`.
  Index3 origin;
  double count = 1.0;
  for (int a = 0; a < 3; ++a) {
    const double lo = std::floor(region.min[a] * inv_h_);
    const double hi = std::ceil(region.max[a] * inv_h_);
    if (std::abs(lo) > 1e9 || std::abs(hi) > 1e9) {
      throw InvalidInput("field region = " + toString(region) + ": too far from the origin for nodes of " +
                         describe(h_) + " m");
    }
    origin[a] = static_cast<int>(lo);
    dims_[a] = static_cast<int>(hi - lo) + 1;
    count *= dims_[a];
    region_.min[a] = lo * h_;
    region_.max[a] = hi * h_;
  }
  if (count > kMaxNodes) {
    throw InvalidInput("field region = " + toString(region) + ": needs " + describe(count) + " nodes of " +
                       describe(h_) + " m, more than the limit of 2^30");
  }
  const std::size_t nx = dims_.x();
  const std::size_t nxy = nx * dims_.y();
  const std::size_t total = static_cast<std::size_t>(count);
  // Squared distances are capped just above (max_distance / h)^2; the cap commutes with the transform.
  const double cap = std::floor(std::pow(max_distance * inv_h_, 2)) + 1.0;
  const auto capf = static_cast<float>(cap);

  // Occupied nodes: every node of every occupied cube that meets the lattice box.
  const Index3 vmin = occupancy.minIndex();
  const Index3 vmax = vmin + occupancy.dims() - Index3::Ones();
  Index3 vlo;
  Index3 vhi;
  for (int a = 0; a < 3; ++a) {
    vlo[a] = std::max(vmin[a], floorDiv(origin[a], k) - 1);
    vhi[a] = std::min(vmax[a], floorDiv(origin[a] + dims_[a] - 1, k));
  }
  values_.reserve(total);
  adviseHugePages(values_.data(), total * sizeof(float));
  const auto markOccupied = [&]() {
    values_.assign(total, capf);
    for (int vz = vlo.z(); vz <= vhi.z(); ++vz)
      for (int vy = vlo.y(); vy <= vhi.y(); ++vy)
        for (int vx = vlo.x(); vx <= vhi.x(); ++vx) {
          if (!occupancy.occupied(Index3(vx, vy, vz))) continue;
          int lo[3];
          int hi[3];
          const int v[3] = {vx, vy, vz};
          for (int a = 0; a < 3; ++a) {
            lo[a] = std::max(v[a] * k - origin[a], 0);
            hi[a] = std::min((v[a] + 1) * k - origin[a], dims_[a] - 1);
          }
          for (int z = lo[2]; z <= hi[2]; ++z)
            for (int y = lo[1]; y <= hi[1]; ++y) {
              float* row = values_.data() + z * nxy + y * nx;
              std::fill(row + lo[0], row + hi[0] + 1, 0.0f);
            }
        }
  };
  markOccupied();

  // Interior nodes: every voxel containing the node (1 per axis off the voxel boundaries, 2 on them) is occupied.
  std::vector<std::uint32_t> interior;
  for (int z = 0; z < dims_.z(); ++z)
    for (int y = 0; y < dims_.y(); ++y) {
      const float* row = values_.data() + z * nxy + y * nx;
      for (int x = 0; x < dims_.x(); ++x) {
        if (row[x] != 0.0f) continue;
        const int n[3] = {x + origin[0], y + origin[1], z + origin[2]};
        int first[3];
        int last[3];
        for (int a = 0; a < 3; ++a) {
          last[a] = floorDiv(n[a], k);
          first[a] = n[a] - last[a] * k == 0 ? last[a] - 1 : last[a];
        }
        bool all = true;
        for (int c = first[2]; c <= last[2] && all; ++c)
          for (int b = first[1]; b <= last[1] && all; ++b)
            for (int a = first[0]; a <= last[0] && all; ++a) all = occupancy.occupied(Index3(a, b, c));
        if (all) interior.push_back(static_cast<std::uint32_t>(z * nxy + y * nx + x));
      }
    }

  // Depth of the interior nodes: the transform from every non-interior node.
  std::vector<float> depth;
  if (!interior.empty()) {
    std::fill(values_.begin(), values_.end(), 0.0f);
    for (std::uint32_t i : interior) values_[i] = capf;
    squaredTransform(values_, dims_, cap, threads);
    depth.reserve(interior.size());
    for (std::uint32_t i : interior) depth.push_back(values_[i]);
    markOccupied();
  }

  // Outside: the transform from every occupied node, then metres, clamped at max_distance, rounded down.
  squaredTransform(values_, dims_, cap, threads);
  // Squared distances are integers in [0, cap]: one table turns them into metres.
  const float top = floatBelow(max_distance);
  std::vector<float> metres(static_cast<std::size_t>(cap) + 1);
  for (std::size_t s = 0; s < metres.size(); ++s) {
    const double d = h_ * std::sqrt(static_cast<double>(s));
    metres[s] = d >= max_distance ? top : floatBelow(d);
  }
  for (float& v : values_) v = metres[static_cast<std::size_t>(v)];
  for (std::size_t i = 0; i < interior.size(); ++i) {
    values_[interior[i]] = -metres[static_cast<std::size_t>(depth[i])];
  }
}

namespace {

/// Cell coordinates of `p`: the cell's lower node (i, j, k) and the fractions t in [0, 1], for a lattice of
/// dims >= 2 on every axis. Points outside are projected onto the lattice box (NaN goes to the lower corner).
struct Cell {
  int i[3];
  double t[3];
  bool inside[3];  ///< false when the coordinate was clamped onto the box
};

inline Cell locate(const Vec3& p, const Vec3& origin, double inv_h, const Index3& dims) {
  Cell c;
  for (int a = 0; a < 3; ++a) {
    double u = (p[a] - origin[a]) * inv_h;
    const double top = dims[a] - 1;
    c.inside[a] = u >= 0.0 && u <= top;
    u = u > 0.0 ? u : 0.0;  // also maps NaN to 0
    u = u < top ? u : top;
    int i = static_cast<int>(u);
    if (i > dims[a] - 2) i = dims[a] - 2;
    c.i[a] = i;
    c.t[a] = u - i;
  }
  return c;
}

// The trilinear interpolant of the 8 nodes around cell c.
inline double trilinear(const float* values, std::size_t nx, std::size_t nxy, const Cell& c) {
  const float* v = values + c.i[2] * nxy + c.i[1] * nx + c.i[0];
  const double tx = c.t[0];
  const double ty = c.t[1];
  const double tz = c.t[2];
  const double c00 = v[0] + tx * (v[1] - v[0]);
  const double c10 = v[nx] + tx * (v[nx + 1] - v[nx]);
  const double c01 = v[nxy] + tx * (v[nxy + 1] - v[nxy]);
  const double c11 = v[nxy + nx] + tx * (v[nxy + nx + 1] - v[nxy + nx]);
  const double c0 = c00 + ty * (c10 - c00);
  const double c1 = c01 + ty * (c11 - c01);
  return c0 + tz * (c1 - c0);
}

}  // namespace

double DistanceField::distance(const Vec3& p) const {
  const std::size_t nx = dims_.x();
  return trilinear(values_.data(), nx, nx * dims_.y(), locate(p, region_.min, inv_h_, dims_));
}

void DistanceField::distances(const Vec3* points, int count, double* out) const {
  const std::size_t nx = dims_.x();
  const std::size_t nxy = nx * dims_.y();
  const float* values = values_.data();
  for (int k = 0; k < count; ++k) out[k] = trilinear(values, nx, nxy, locate(points[k], region_.min, inv_h_, dims_));
}

// Cloned per instruction set (ARENA_TARGET_CLONES). The file is compiled without contracting a * b + c into
// fused multiply-adds, so that every clone gives distance()'s values (the tests compare them bit for bit). The
// lanes stay because the plan is slower by more than 2 % with distance() per point in their place
// (bench/bench_plan under taskset -c 1, the two builds in turn).
ARENA_TARGET_CLONES
void DistanceField::distances(const double* x, const double* y, const double* z, int count, double* out) const {
  typedef double v4 __attribute__((vector_size(32)));
  const double* axes[3] = {x, y, z};
  const std::size_t nx = dims_.x();
  const std::size_t nxy = nx * dims_.y();
  const std::size_t stride[3] = {1, nx, nxy};
  const float* values = values_.data();
  const v4 zero = {0.0, 0.0, 0.0, 0.0};
  int k = 0;
  for (; k + 4 <= count; k += 4) {
    // locate() in lanes: the cell and the offsets in it.
    double offset[3][4], corner[8][4];
    std::size_t base[4] = {0, 0, 0, 0};
    for (int a = 0; a < 3; ++a) {
      v4 u;
      std::memcpy(&u, axes[a] + k, sizeof u);
      u = (u - region_.min[a]) * inv_h_;
      const v4 top = zero + static_cast<double>(dims_[a] - 1);
      u = u > zero ? u : zero;  // also maps NaN to 0
      u = u < top ? u : top;
      for (int lane = 0; lane < 4; ++lane) {
        int i = static_cast<int>(u[lane]);
        if (i > dims_[a] - 2) i = dims_[a] - 2;
        base[lane] += static_cast<std::size_t>(i) * stride[a];
        offset[a][lane] = u[lane] - i;
      }
    }
    // trilinear() in lanes: the 8 nodes of each lane's cell.
    for (int lane = 0; lane < 4; ++lane) {
      const float* v = values + base[lane];
      const std::size_t at[8] = {0, 1, nx, nx + 1, nxy, nxy + 1, nxy + nx, nxy + nx + 1};
      for (int c = 0; c < 8; ++c) corner[c][lane] = v[at[c]];
    }
    v4 t[3], node[8];
    std::memcpy(t, offset, sizeof t);
    std::memcpy(node, corner, sizeof node);
    const v4 c00 = node[0] + t[0] * (node[1] - node[0]);
    const v4 c10 = node[2] + t[0] * (node[3] - node[2]);
    const v4 c01 = node[4] + t[0] * (node[5] - node[4]);
    const v4 c11 = node[6] + t[0] * (node[7] - node[6]);
    const v4 c0 = c00 + t[1] * (c10 - c00);
    const v4 c1 = c01 + t[1] * (c11 - c01);
    const v4 d = c0 + t[2] * (c1 - c0);
    std::memcpy(out + k, &d, sizeof d);
  }
  for (; k < count; ++k) out[k] = distance(Vec3(x[k], y[k], z[k]));
}

double DistanceField::distance(const Vec3& p, Vec3& gradient) const {
  const Cell c = locate(p, region_.min, inv_h_, dims_);
  const std::size_t nx = dims_.x();
  const std::size_t nxy = nx * dims_.y();
  const float* v = values_.data() + c.i[2] * nxy + c.i[1] * nx + c.i[0];
  const double tx = c.t[0];
  const double ty = c.t[1];
  const double tz = c.t[2];
  const double v000 = v[0], v100 = v[1], v010 = v[nx], v110 = v[nx + 1];
  const double v001 = v[nxy], v101 = v[nxy + 1], v011 = v[nxy + nx], v111 = v[nxy + nx + 1];
  const double c00 = v000 + tx * (v100 - v000);
  const double c10 = v010 + tx * (v110 - v010);
  const double c01 = v001 + tx * (v101 - v001);
  const double c11 = v011 + tx * (v111 - v011);
  const double c0 = c00 + ty * (c10 - c00);
  const double c1 = c01 + ty * (c11 - c01);
  // Partial derivatives of the trilinear interpolant; zero along an axis where p was projected onto the box.
  const double dx0 = (v100 - v000) + ty * ((v110 - v010) - (v100 - v000));
  const double dx1 = (v101 - v001) + ty * ((v111 - v011) - (v101 - v001));
  gradient.x() = c.inside[0] ? (dx0 + tz * (dx1 - dx0)) * inv_h_ : 0.0;
  gradient.y() = c.inside[1] ? ((c10 - c00) + tz * ((c11 - c01) - (c10 - c00))) * inv_h_ : 0.0;
  gradient.z() = c.inside[2] ? (c1 - c0) * inv_h_ : 0.0;
  return c0 + tz * (c1 - c0);
}

double DistanceField::lowerBound(const Vec3& p) const {
  const Cell c = locate(p, region_.min, inv_h_, dims_);
  const std::size_t nx = dims_.x();
  const std::size_t nxy = nx * dims_.y();
  const float* v = values_.data() + c.i[2] * nxy + c.i[1] * nx + c.i[0];
  // Offsets of p from the cell's lower node, per axis, for the two node layers (1-Lipschitz bound per node).
  double d0[3];
  double d1[3];
  for (int a = 0; a < 3; ++a) {
    const double node = region_.min[a] + c.i[a] * h_;
    d0[a] = p[a] - node;
    d1[a] = d0[a] - h_;
    d0[a] *= d0[a];
    d1[a] *= d1[a];
  }
  double best = -std::numeric_limits<double>::infinity();
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy) {
      const float* row = v + dz * nxy + dy * nx;
      const double yz = (dz ? d1[2] : d0[2]) + (dy ? d1[1] : d0[1]);
      best = std::max(best, row[0] - std::sqrt(yz + d0[0]));
      best = std::max(best, row[1] - std::sqrt(yz + d1[0]));
    }
  return best;
}

}  // namespace arena
