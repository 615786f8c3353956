#pragma once
/// @file Pictures of a map: orthographic top and side views of the occupied voxels, with the zones' outlines,
/// the planning bounds, the start and the goal, written as PNG files (by libpng).

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/environment/oriented_box.hpp"
#include "arena/environment/voxel_map.hpp"

namespace arena::scenario {

/// An 8-bit RGB image, rows top to bottom.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes

  Image() = default;
  /// Filled with one colour. Throws InvalidInput for sizes outside [1, 16384].
  Image(int width, int height, std::uint32_t color = 0xffffff);
  /// 0xRRGGBB; pixels outside the image are ignored.
  void set(int x, int y, std::uint32_t color);
  std::uint32_t get(int x, int y) const;
};

/// The PNG file of an RGB image (colour type 2, bit depth 8, no interlace, sRGB). Throws InvalidInput for an
/// image without pixels or with a pixel buffer of the wrong size, std::runtime_error if libpng fails.
std::vector<std::uint8_t> encodePng(const Image& image);
/// encodePng written to `path`; throws InvalidInput naming the path if the file cannot be written.
void writePng(const Image& image, const std::string& path);

enum class View {
  top,   ///< looking down: x to the right, y up; colour = height of the highest voxel of the column
  side,  ///< looking along +y (from the -y side): x to the right, z up; colour = depth of the nearest voxel
};

struct Overlay {
  std::vector<OrientedBox> zones;  ///< drawn as the projection of their 12 edges (orange)
  std::optional<Box3> bounds;      ///< drawn as a dashed rectangle (grey)
  std::optional<Vec3> start;       ///< green disc
  std::optional<Vec3> goal;        ///< red disc
  /// Trajectories (polylines), drawn thin in green; the one at `selected_path`, if any, thick in black.
  std::vector<std::vector<Vec3>> paths;
  std::optional<std::size_t> selected_path;
};

struct RenderOptions {
  double pixels_per_metre = 0.0;  ///< 0: chosen so that the picture is about `target_width` pixels wide
  int target_width = 900;
  double grid_spacing = 10.0;     ///< m, light grid lines (0: none)
  double margin = 2.0;            ///< m of empty border around the drawn region
};

/// The drawn region is the map's occupied extent joined with the overlay's bounds, start and goal.
/// Throws InvalidInput for an empty map or a picture that would exceed 16384 pixels on a side.
Image renderView(const VoxelMap& map, View view, const Overlay& overlay, const RenderOptions& options = {});

}  // namespace arena::scenario
