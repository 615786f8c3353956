// The PNG writer against an independent inflate (RFC 1951) and the published check values of CRC-32 and
// Adler-32; the views put voxels, markers and zones where the projection says.
#include "arena/scenario/scene_render.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <stdexcept>
#include <string>

#include "arena/core/error.hpp"

namespace {

using arena::Index3;
using arena::Vec3;
using namespace arena::scenario;

/// A small inflater for stored and fixed-Huffman blocks (all the writer emits), written from RFC 1951.
class Inflater {
 public:
  explicit Inflater(const std::vector<std::uint8_t>& in) : in_(in) {}

  std::vector<std::uint8_t> run() {
    std::vector<std::uint8_t> out;
    bool last = false;
    while (!last) {
      last = bits(1) == 1;
      const unsigned type = bits(2);
      if (type == 0) {
        bit_ = (bit_ + 7) / 8 * 8;
        const unsigned len = bits(16);
        const unsigned nlen = bits(16);
        if ((len ^ 0xffffU) != nlen) throw std::runtime_error("stored block length check");
        for (unsigned i = 0; i < len; ++i) out.push_back(static_cast<std::uint8_t>(bits(8)));
      } else if (type == 1) {
        while (true) {
          const int symbol = literalLength();
          if (symbol < 256) {
            out.push_back(static_cast<std::uint8_t>(symbol));
            continue;
          }
          if (symbol == 256) break;
          static const int base[] = {3, 4, 5, 6, 7, 8, 9, 10, 11, 13, 15, 17, 19, 23, 27, 31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
          static const int extra[] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
          static const int dbase[] = {1, 2, 3, 4, 5, 7, 9, 13, 17, 25, 33, 49, 65, 97, 129, 193, 257, 385, 513, 769, 1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
          static const int dextra[] = {0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6, 6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
          const int li = symbol - 257;
          if (li < 0 || li > 28) throw std::runtime_error("bad length symbol");
          const int length = base[li] + static_cast<int>(bits(extra[li]));
          int dcode = 0;
          for (int i = 0; i < 5; ++i) dcode = (dcode << 1) | static_cast<int>(bits(1));
          if (dcode > 29) throw std::runtime_error("bad distance symbol");
          const int distance = dbase[dcode] + static_cast<int>(bits(dextra[dcode]));
          if (distance > static_cast<int>(out.size())) throw std::runtime_error("distance beyond the output");
          for (int i = 0; i < length; ++i) out.push_back(out[out.size() - static_cast<std::size_t>(distance)]);
        }
      } else {
        throw std::runtime_error("dynamic or reserved block type");
      }
    }
    return out;
  }
  std::size_t bytesUsed() const { return (bit_ + 7) / 8; }

 private:
  unsigned bits(int count) {
    unsigned v = 0;
    for (int i = 0; i < count; ++i) {
      if (bit_ / 8 >= in_.size()) throw std::runtime_error("input ends early");
      v |= ((in_[bit_ / 8] >> (bit_ % 8)) & 1U) << i;
      ++bit_;
    }
    return v;
  }
  // Fixed code: read 7 bits MSB first, extend to 8 or 9 as the code ranges say.
  int literalLength() {
    int code = 0;
    for (int i = 0; i < 7; ++i) code = (code << 1) | static_cast<int>(bits(1));
    if (code <= 0x17) return 256 + code;  // 7-bit codes 0000000-0010111: 256-279
    code = (code << 1) | static_cast<int>(bits(1));
    if (code >= 0x30 && code <= 0xBF) return code - 0x30;        // 0-143
    if (code >= 0xC0 && code <= 0xC7) return 280 + code - 0xC0;  // 280-287
    code = (code << 1) | static_cast<int>(bits(1));
    if (code >= 0x190 && code <= 0x1FF) return 144 + code - 0x190;  // 144-255
    throw std::runtime_error("bad literal/length code");
  }
  const std::vector<std::uint8_t>& in_;
  std::size_t bit_ = 0;
};

std::vector<std::uint8_t> unzlib(const std::vector<std::uint8_t>& z) {
  if (z.size() < 6) throw std::runtime_error("too short");
  if (((z[0] << 8) | z[1]) % 31 != 0 || (z[0] & 0x0f) != 8) throw std::runtime_error("bad zlib header");
  const std::vector<std::uint8_t> body(z.begin() + 2, z.end());
  Inflater inflater(body);
  std::vector<std::uint8_t> out = inflater.run();
  const std::size_t at = 2 + inflater.bytesUsed();
  if (at + 4 != z.size()) throw std::runtime_error("trailing bytes");
  const std::uint32_t adler = (static_cast<std::uint32_t>(z[at]) << 24) | (z[at + 1] << 16) | (z[at + 2] << 8) | z[at + 3];
  if (adler != adler32(out.data(), out.size())) throw std::runtime_error("adler mismatch");
  return out;
}

std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return (static_cast<std::uint32_t>(b[at]) << 24) | (b[at + 1] << 16) | (b[at + 2] << 8) | b[at + 3];
}

/// Decodes a PNG written by encodePng (checks signature, chunk CRCs, IHDR) back into an image.
Image decodePng(const std::vector<std::uint8_t>& png) {
  const std::uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (png.size() < 8 || std::memcmp(png.data(), signature, 8) != 0) throw std::runtime_error("signature");
  std::size_t at = 8;
  Image image;
  std::vector<std::uint8_t> idat;
  bool end = false;
  while (!end) {
    const std::uint32_t length = be32(png, at);
    const std::string type(png.begin() + static_cast<std::ptrdiff_t>(at + 4), png.begin() + static_cast<std::ptrdiff_t>(at + 8));
    const std::uint32_t crc = be32(png, at + 8 + length);
    if (crc != crc32(png.data() + at + 4, length + 4)) throw std::runtime_error("chunk CRC of " + type);
    const std::size_t data = at + 8;
    if (type == "IHDR") {
      image.width = static_cast<int>(be32(png, data));
      image.height = static_cast<int>(be32(png, data + 4));
      if (png[data + 8] != 8 || png[data + 9] != 2 || png[data + 12] != 0) throw std::runtime_error("IHDR");
    } else if (type == "IDAT") {
      idat.insert(idat.end(), png.begin() + static_cast<std::ptrdiff_t>(data), png.begin() + static_cast<std::ptrdiff_t>(data + length));
    } else if (type == "IEND") {
      end = true;
    }
    at += 12 + length;
  }
  const std::vector<std::uint8_t> raw = unzlib(idat);
  const std::size_t stride = static_cast<std::size_t>(image.width) * 3;
  if (raw.size() != (stride + 1) * static_cast<std::size_t>(image.height)) throw std::runtime_error("raw size");
  for (int y = 0; y < image.height; ++y) {
    if (raw[static_cast<std::size_t>(y) * (stride + 1)] != 0) throw std::runtime_error("filter type");
    const auto row = raw.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(y) * (stride + 1) + 1);
    image.rgb.insert(image.rgb.end(), row, row + static_cast<std::ptrdiff_t>(stride));
  }
  return image;
}

TEST(Checksums, PublishedCheckValues) {
  const std::string digits = "123456789";
  EXPECT_EQ(crc32(reinterpret_cast<const std::uint8_t*>(digits.data()), digits.size()), 0xCBF43926U);
  const std::string wiki = "Wikipedia";
  EXPECT_EQ(adler32(reinterpret_cast<const std::uint8_t*>(wiki.data()), wiki.size()), 0x11E60398U);
  // CRC of the PNG IEND chunk (type only, no data): AE 42 60 82, as every PNG ends.
  const std::uint8_t iend[4] = {'I', 'E', 'N', 'D'};
  EXPECT_EQ(crc32(iend, 4), 0xAE426082U);
}

TEST(Zlib, RoundTripsThroughAnIndependentInflater) {
  std::mt19937_64 rng(1);
  std::vector<std::vector<std::uint8_t>> inputs = {{}, {42}, std::vector<std::uint8_t>(100000, 7)};
  std::vector<std::uint8_t> random(50000);
  for (auto& b : random) b = static_cast<std::uint8_t>(rng());
  inputs.push_back(random);
  std::vector<std::uint8_t> text;
  const std::string phrase = "the conductor hangs between the insulators; ";
  for (int i = 0; i < 3000; ++i) text.insert(text.end(), phrase.begin(), phrase.end() - (i % 7));
  inputs.push_back(text);
  for (const auto& input : inputs) EXPECT_EQ(unzlib(zlibCompress(input)), input) << "size " << input.size();
  // Repetitive data compresses: 100 kB of one byte in well under 1 kB.
  EXPECT_LT(zlibCompress(inputs[2]).size(), 1000u);
}

TEST(Png, DecodesBackToTheSamePixels) {
  Image image(37, 11, 0x102030);
  std::mt19937_64 rng(2);
  for (int i = 0; i < 100; ++i) image.set(static_cast<int>(rng() % 37), static_cast<int>(rng() % 11), static_cast<std::uint32_t>(rng() & 0xffffff));
  const Image back = decodePng(encodePng(image));
  EXPECT_EQ(back.width, 37);
  EXPECT_EQ(back.height, 11);
  EXPECT_EQ(back.rgb, image.rgb);
  EXPECT_THROW(Image(0, 5), arena::InvalidInput);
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
