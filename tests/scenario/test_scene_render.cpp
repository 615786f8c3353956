// The PNG writer read back by libpng's own reader (simplified API); the views put voxels, markers and zones where
// the projection says, and the written files hold those pixels.
#include "arena/scenario/scene_render.hpp"

#include <gtest/gtest.h>
#include <png.h>

#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

#include "arena/core/error.hpp"

namespace {

using arena::Index3;
using arena::Vec3;
using namespace arena::scenario;

/// Reads a PNG (a file, or bytes in memory) into an RGB image with libpng's simplified reader, which frees its
/// structures on every path and reports a failure as a zero return with the reason in `message`.
Image readPng(const std::string* path, const std::vector<std::uint8_t>* bytes) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  const int begun = path ? png_image_begin_read_from_file(&png, path->c_str())
                         : png_image_begin_read_from_memory(&png, bytes->data(), bytes->size());
  if (!begun) throw std::runtime_error(std::string("libpng cannot read the PNG: ") + png.message);
  png.format = PNG_FORMAT_RGB;
  Image image;
  image.width = static_cast<int>(png.width);
  image.height = static_cast<int>(png.height);
  image.rgb.resize(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, image.rgb.data(), 0, nullptr)) {
    png_image_free(&png);
    throw std::runtime_error(std::string("libpng cannot decode the PNG: ") + png.message);
  }
  return image;
}
Image readPngFile(const std::string& path) { return readPng(&path, nullptr); }
Image readPngBytes(const std::vector<std::uint8_t>& bytes) { return readPng(nullptr, &bytes); }

std::string tempPath(const std::string& name) { return ::testing::TempDir() + "arena_scene_render_" + name; }

TEST(Png, DecodesBackToTheSamePixels) {
  // Given an image of one colour with 100 random pixels and one known pixel
  Image image(37, 11, 0x102030);
  std::mt19937_64 rng(2);
  for (int i = 0; i < 100; ++i) image.set(static_cast<int>(rng() % 37), static_cast<int>(rng() % 11), static_cast<std::uint32_t>(rng() & 0xffffff));
  image.set(36, 10, 0xabcdef);
  // When it is encoded in memory and written to a file
  const Image from_bytes = readPngBytes(encodePng(image));
  const std::string path = tempPath("pixels.png");
  writePng(image, path);
  const Image from_file = readPngFile(path);
  std::remove(path.c_str());
  // Then libpng's reader finds the same size and the same pixels in both
  for (const Image* back : {&from_bytes, &from_file}) {
    EXPECT_EQ(back->width, 37);
    EXPECT_EQ(back->height, 11);
    EXPECT_EQ(back->get(36, 10), 0xabcdefU);
    EXPECT_EQ(back->rgb, image.rgb);
  }
  EXPECT_THROW(Image(0, 5), arena::InvalidInput);
  EXPECT_THROW(encodePng(Image()), arena::InvalidInput);
}

TEST(Png, AFileThatCannotBeWrittenIsBadInputNamingIt) {
  const std::string path = "/nonexistent-directory-of-arena/view.png";
  try {
    writePng(Image(2, 2), path);
    FAIL() << "no exception";
  } catch (const arena::InvalidInput& e) {
    EXPECT_EQ(std::string(e.what()), "image file '" + path + "': cannot be opened for writing");
  }
}

TEST(Render, TopAndSideViewsPutVoxelsAndMarkersWhereTheProjectionSays) {
  // One column of voxels at x in [10, 11], y in [20, 21], z in [0, 5] at 1 m; the bounds [0, 30]^2 x [0, 10].
  arena::VoxelMap map;
  map.resolution = 1.0;
  for (int k = 0; k < 5; ++k) map.occupied.push_back(Index3(10, 20, k));
  Overlay overlay;
  overlay.bounds = arena::Box3{Vec3(0, 0, 0), Vec3(30, 30, 10)};
  overlay.start = Vec3(5, 5, 2);
  overlay.goal = Vec3(25, 25, 8);
  RenderOptions options;
  options.pixels_per_metre = 10.0;
  options.margin = 0.0;
  options.grid_spacing = 0.0;
  const Image top = renderView(map, View::top, overlay, options);
  EXPECT_EQ(top.width, 300);
  EXPECT_EQ(top.height, 300);
  // The column's top (the highest voxel of the map): the darkest colour of the height scale.
  EXPECT_EQ(top.get(105, 300 - 205), 0x2c115fU);
  EXPECT_EQ(top.get(150, 150), 0xffffffU);
  EXPECT_EQ(top.get(50, 300 - 50), 0x00b050U);  // start, green
  EXPECT_EQ(top.get(250, 300 - 250), 0xe41a1cU);  // goal, red
  // Written as PNG, the view reads back (libpng) with the same pixels.
  const std::string path = tempPath("top.png");
  writePng(top, path);
  const Image top_file = readPngFile(path);
  std::remove(path.c_str());
  EXPECT_EQ(top_file.width, 300);
  EXPECT_EQ(top_file.height, 300);
  EXPECT_EQ(top_file.get(105, 300 - 205), 0x2c115fU);
  EXPECT_EQ(top_file.get(50, 300 - 50), 0x00b050U);
  EXPECT_EQ(top_file.rgb, top.rgb);
  const Image side = renderView(map, View::side, overlay, options);
  EXPECT_EQ(side.width, 300);
  EXPECT_EQ(side.height, 100);
  EXPECT_NE(side.get(105, 100 - 25), 0xffffffU);  // the column, seen from the side
  EXPECT_EQ(side.get(105, 100 - 75), 0xffffffU);  // above it
  EXPECT_EQ(side.get(50, 100 - 20), 0x00b050U);
  // A zone's outline is drawn along its edges.
  overlay.zones.push_back(arena::OrientedBox::fromYawPitchRoll("z", Vec3(15, 15, 5), Vec3(2, 2, 2), 0, 0, 0));
  const Image zoned = renderView(map, View::top, overlay, options);
  EXPECT_EQ(zoned.get(130, 300 - 150), 0x1f77b4U);  // x = 13, on the edge
  EXPECT_EQ(zoned.get(150, 300 - 150), 0xffffffU);  // centre, not drawn
  // Geometry far outside the picture is clipped (no overflow, no time): only the part inside is drawn.
  overlay.zones = {arena::OrientedBox::fromYawPitchRoll("far", Vec3(1e12, 15, 5), Vec3(1e12 - 20, 1, 1), 0, 0, 0)};
  overlay.paths = {{Vec3(-1e15, 3, 3), Vec3(1e15, 3, 3)}};
  const Image clipped = renderView(map, View::top, overlay, options);
  EXPECT_EQ(clipped.get(250, 140), 0x1f77b4U);  // the far box starts at x = 20; its edge y = 16 is row 140
  EXPECT_EQ(clipped.get(150, 270), 0x2ca25fU);  // the path along y = 3 is row 270
  arena::VoxelMap empty;
  EXPECT_THROW(renderView(empty, View::top, overlay, options), arena::InvalidInput);
}

}  // namespace
