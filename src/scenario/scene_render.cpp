#include "arena/scenario/scene_render.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <limits>
#include <stdexcept>

#include <png.h>

#include "arena/core/error.hpp"

namespace arena::scenario {

namespace {

constexpr int kMaxSide = 16384;

// -------------------------------------------------------------------------------------- rendering

std::uint32_t mix(std::uint32_t a, std::uint32_t b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  std::uint32_t out = 0;
  for (int shift = 16; shift >= 0; shift -= 8) {
    const double ca = (a >> shift) & 0xff;
    const double cb = (b >> shift) & 0xff;
    out |= static_cast<std::uint32_t>(std::lround(ca + (cb - ca) * t)) << shift;
  }
  return out;
}

/// Magma, reversed: pale yellow (low) to near black (high).
std::uint32_t heightColor(double t) {
  static const std::array<std::uint32_t, 6> stops = {0xfcfdbf, 0xfeb078, 0xf1605d, 0xb73779, 0x721f81, 0x2c115f};
  t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), stops.size() - 2);
  return mix(stops[i], stops[i + 1], t - static_cast<double>(i));
}

/// Near (dark slate) to far (light grey).
std::uint32_t depthColor(double t) { return mix(0x27374d, 0xd5dce6, t); }

struct Canvas {
  Image& image;
  double x0, v1, ppm;  ///< image column of world x: (x - x0) ppm; row of world v (y or z): (v1 - v) ppm

  double column(double x) const { return (x - x0) * ppm; }
  double row(double v) const { return (v1 - v) * ppm; }

  void line(double ax, double ay, double bx, double by, std::uint32_t color, int width, int dash = 0) {
    // Clip to the image grown by a few pixels (Liang-Barsky), so that far-away geometry costs nothing and never
    // reaches an integer conversion out of range.
    if (!std::isfinite(ax) || !std::isfinite(ay) || !std::isfinite(bx) || !std::isfinite(by)) return;
    const double lo_x = -4.0, hi_x = image.width + 4.0, lo_y = -4.0, hi_y = image.height + 4.0;
    double t0 = 0.0, t1 = 1.0;
    const double dx = bx - ax, dy = by - ay;
    for (const auto& [p, q] : {std::make_pair(-dx, ax - lo_x), std::make_pair(dx, hi_x - ax),
                               std::make_pair(-dy, ay - lo_y), std::make_pair(dy, hi_y - ay)}) {
      if (p == 0.0) {
        if (q < 0.0) return;
        continue;
      }
      const double t = q / p;
      if (p < 0.0) {
        t0 = std::max(t0, t);
      } else {
        t1 = std::min(t1, t);
      }
      if (t0 > t1) return;
    }
    const double full = std::hypot(dx, dy);
    const double offset = t0 * full;  // keeps the dash pattern anchored at the original start
    bx = ax + t1 * dx;
    by = ay + t1 * dy;
    ax += t0 * dx;
    ay += t0 * dy;
    const double length = std::hypot(bx - ax, by - ay);
    const int steps = std::max(1, static_cast<int>(std::ceil(length * 2.0)));
    for (int s = 0; s <= steps; ++s) {
      const double t = static_cast<double>(s) / steps;
      if (dash > 0 && (static_cast<long long>(offset + t * length) / dash) % 2 == 1) continue;
      const int x = static_cast<int>(std::floor(ax + (bx - ax) * t));
      const int y = static_cast<int>(std::floor(ay + (by - ay) * t));
      for (int dy = 0; dy < width; ++dy)
        for (int dx = 0; dx < width; ++dx) image.set(x + dx - width / 2, y + dy - width / 2, color);
    }
  }

  void disc(double cx, double cy, double radius, std::uint32_t fill) {
    if (!(std::abs(cx) < 1e6 && std::abs(cy) < 1e6)) return;
    const int r = static_cast<int>(std::ceil(radius + 1.5));
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx) {
        const double d = std::hypot(dx + 0.5 - (cx - std::floor(cx)), dy + 0.5 - (cy - std::floor(cy)));
        const int x = static_cast<int>(std::floor(cx)) + dx;
        const int y = static_cast<int>(std::floor(cy)) + dy;
        if (d <= radius) {
          image.set(x, y, fill);
        } else if (d <= radius + 1.5) {
          image.set(x, y, 0x000000);
        }
      }
  }
};

}  // namespace

Image::Image(int w, int h, std::uint32_t color) : width(w), height(h) {
  require(w >= 1 && w <= kMaxSide, "image width", w, "must lie in [1, 16384] pixels");
  require(h >= 1 && h <= kMaxSide, "image height", h, "must lie in [1, 16384] pixels");
  rgb.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3);
  for (std::size_t i = 0; i < rgb.size(); i += 3) {
    rgb[i] = static_cast<std::uint8_t>(color >> 16);
    rgb[i + 1] = static_cast<std::uint8_t>(color >> 8);
    rgb[i + 2] = static_cast<std::uint8_t>(color);
  }
}

void Image::set(int x, int y, std::uint32_t color) {
  if (x < 0 || y < 0 || x >= width || y >= height) return;
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  rgb[i] = static_cast<std::uint8_t>(color >> 16);
  rgb[i + 1] = static_cast<std::uint8_t>(color >> 8);
  rgb[i + 2] = static_cast<std::uint8_t>(color);
}

std::uint32_t Image::get(int x, int y) const {
  if (x < 0 || y < 0 || x >= width || y >= height) return 0;
  const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 3;
  return (static_cast<std::uint32_t>(rgb[i]) << 16) | (static_cast<std::uint32_t>(rgb[i + 1]) << 8) | rgb[i + 2];
}

std::vector<std::uint8_t> encodePng(const Image& image) {
  require(image.width >= 1 && image.height >= 1 &&
              image.rgb.size() == static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3,
          "image", std::to_string(image.width) + " x " + std::to_string(image.height), "has no or inconsistent pixels");
  // libpng's simplified write API: it catches its own errors (setjmp inside libpng) and frees its structures
  // before returning, on success and on failure; a failure is a zero return with the reason in `png.message`.
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(image.width);
  png.height = static_cast<png_uint_32>(image.height);
  png.format = PNG_FORMAT_RGB;
  const auto fail = [&png] { return std::runtime_error(std::string("PNG encoding (libpng) failed: ") + png.message); };
  // First the size of the file, then the file into a buffer of exactly that size.
  png_alloc_size_t size = 0;
  if (!png_image_write_get_memory_size(png, size, 0, image.rgb.data(), 0, nullptr)) throw fail();
  std::vector<std::uint8_t> file(size);
  if (!png_image_write_to_memory(&png, file.data(), &size, 0, image.rgb.data(), 0, nullptr)) throw fail();
  file.resize(size);
  return file;
}

void writePng(const Image& image, const std::string& path) {
  const std::vector<std::uint8_t> png = encodePng(image);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InvalidInput("image file '" + path + "': cannot be opened for writing");
  out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  out.close();
  if (out.fail()) throw InvalidInput("image file '" + path + "': writing failed");
}

Image renderView(const VoxelMap& map, View view, const Overlay& overlay, const RenderOptions& options) {
  const Box3 extent = map.occupiedExtent();
  const double r = map.resolution;
  Box3 region = extent;
  const auto include = [&](const Vec3& p) {
    region.min = region.min.cwiseMin(p);
    region.max = region.max.cwiseMax(p);
  };
  if (overlay.bounds && overlay.bounds->valid()) {
    include(overlay.bounds->min);
    include(overlay.bounds->max);
  }
  if (overlay.start) include(*overlay.start);
  if (overlay.goal) include(*overlay.goal);
  region = region.expanded(options.margin);

  // Horizontal axis: x in both views; vertical: y (top) or z (side). Depth: z (top, highest first) or y (side,
  // nearest first).
  const int va = view == View::top ? 1 : 2;
  const int da = view == View::top ? 2 : 1;
  const double width_m = region.max.x() - region.min.x();
  const double height_m = region.max[va] - region.min[va];
  double ppm = options.pixels_per_metre;
  if (!(ppm > 0.0)) ppm = std::clamp(options.target_width / width_m, 1.0, 16.0);
  require(width_m * ppm <= kMaxSide && height_m * ppm <= kMaxSide, "picture size",
          describe(width_m * ppm) + " x " + describe(height_m * ppm), "exceeds 16384 pixels on a side");
  Image image(std::max(1, static_cast<int>(std::ceil(width_m * ppm))),
              std::max(1, static_cast<int>(std::ceil(height_m * ppm))), 0xffffff);
  Canvas canvas{image, region.min.x(), region.max[va], ppm};

  // For every (x, v) column of voxels, the highest (top) or nearest (side) voxel's depth index.
  Index3 lo = Index3::Constant(std::numeric_limits<int>::max());
  Index3 hi = Index3::Constant(std::numeric_limits<int>::min());
  for (const Index3& v : map.occupied) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const int nx = hi.x() - lo.x() + 1;
  const int nv = hi[va] - lo[va] + 1;
  constexpr int kNone = std::numeric_limits<int>::min();
  std::vector<int> depth(static_cast<std::size_t>(nx) * static_cast<std::size_t>(nv), kNone);
  for (const Index3& v : map.occupied) {
    int& d = depth[static_cast<std::size_t>(v[va] - lo[va]) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(v.x() - lo.x())];
    const int key = view == View::top ? v[da] : -v[da];  // larger key wins: highest z, or smallest y
    d = std::max(d, key);
  }
  const double depth_lo = lo[da];
  const double depth_span = std::max(1, hi[da] - lo[da]);
  for (int py = 0; py < image.height; ++py) {
    const double wv = region.max[va] - (py + 0.5) / ppm;
    const int iv = static_cast<int>(std::floor(wv / r)) - lo[va];
    if (iv < 0 || iv >= nv) continue;
    for (int px = 0; px < image.width; ++px) {
      const double wx = region.min.x() + (px + 0.5) / ppm;
      const int ix = static_cast<int>(std::floor(wx / r)) - lo.x();
      if (ix < 0 || ix >= nx) continue;
      const int d = depth[static_cast<std::size_t>(iv) * static_cast<std::size_t>(nx) + static_cast<std::size_t>(ix)];
      if (d == kNone) continue;
      const double t = view == View::top ? (d - depth_lo) / depth_span : (-d - depth_lo) / depth_span;
      image.set(px, py, view == View::top ? heightColor(t) : depthColor(t));
    }
  }

  // Grid lines every grid_spacing metres, blended over everything.
  if (options.grid_spacing > 0.0) {
    const auto blendLine = [&](bool vertical, int at) {
      const int count = vertical ? image.height : image.width;
      for (int s = 0; s < count; ++s) {
        const int x = vertical ? at : s;
        const int y = vertical ? s : at;
        if (x < 0 || y < 0 || x >= image.width || y >= image.height) continue;
        image.set(x, y, mix(image.get(x, y), 0x808080, 0.3));
      }
    };
    for (double x = std::ceil(region.min.x() / options.grid_spacing) * options.grid_spacing; x <= region.max.x();
         x += options.grid_spacing) {
      blendLine(true, static_cast<int>(std::floor(canvas.column(x))));
    }
    for (double v = std::ceil(region.min[va] / options.grid_spacing) * options.grid_spacing; v <= region.max[va];
         v += options.grid_spacing) {
      blendLine(false, static_cast<int>(std::floor(canvas.row(v))));
    }
  }

  const auto project = [&](const Vec3& p) { return std::make_pair(canvas.column(p.x()), canvas.row(p[va])); };
  if (overlay.bounds && overlay.bounds->valid()) {
    const Box3& b = *overlay.bounds;
    const double x0 = canvas.column(b.min.x()), x1 = canvas.column(b.max.x());
    const double y0 = canvas.row(b.max[va]), y1 = canvas.row(b.min[va]);
    canvas.line(x0, y0, x1, y0, 0x555555, 1, 6);
    canvas.line(x1, y0, x1, y1, 0x555555, 1, 6);
    canvas.line(x1, y1, x0, y1, 0x555555, 1, 6);
    canvas.line(x0, y1, x0, y0, 0x555555, 1, 6);
  }
  for (const OrientedBox& zone : overlay.zones) {
    std::array<Vec3, 8> corners;
    for (int c = 0; c < 8; ++c) {
      const Vec3 s((c & 1) ? 1.0 : -1.0, (c & 2) ? 1.0 : -1.0, (c & 4) ? 1.0 : -1.0);
      corners[static_cast<std::size_t>(c)] = zone.center + zone.rotation * s.cwiseProduct(zone.half_extents);
    }
    for (int c = 0; c < 8; ++c)
      for (const int bit : {1, 2, 4}) {
        if (c & bit) continue;
        const auto [ax, ay] = project(corners[static_cast<std::size_t>(c)]);
        const auto [bx, by] = project(corners[static_cast<std::size_t>(c | bit)]);
        canvas.line(ax, ay, bx, by, 0x1f77b4, 2);
      }
  }
  for (std::size_t i = 0; i < overlay.paths.size(); ++i) {
    if (overlay.selected_path && *overlay.selected_path == i) continue;
    const std::vector<Vec3>& path = overlay.paths[i];
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const auto [ax, ay] = project(path[k]);
      const auto [bx, by] = project(path[k + 1]);
      canvas.line(ax, ay, bx, by, 0x2ca25f, 1);
    }
  }
  if (overlay.selected_path && *overlay.selected_path < overlay.paths.size()) {
    const std::vector<Vec3>& path = overlay.paths[*overlay.selected_path];
    for (std::size_t k = 0; k + 1 < path.size(); ++k) {
      const auto [ax, ay] = project(path[k]);
      const auto [bx, by] = project(path[k + 1]);
      canvas.line(ax, ay, bx, by, 0x000000, 3);
    }
  }
  const double marker = std::max(4.0, 1.2 * ppm);
  if (overlay.start) {
    const auto [x, y] = project(*overlay.start);
    canvas.disc(x, y, marker, 0x00b050);
  }
  if (overlay.goal) {
    const auto [x, y] = project(*overlay.goal);
    canvas.disc(x, y, marker, 0xe41a1c);
  }
  return image;
}

}  // namespace arena::scenario
