// The point cloud readers against files no one here wrote (laspy's LAS files, Open3D's and CloudCompare's PLY,
// PCD and CSV, tests/data/pointclouds/README.md), LAS point formats 0-10 written here byte by byte from the
// specification's tables, and every kind of bad input: truncation at any byte, wrong counts, NaN, LAZ, LZF damage.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/format/point_cloud.hpp"
#include "support/scratch.hpp"

namespace arena::pointcloud {
namespace {

const std::string kData = std::string(ARENA_TEST_DATA_DIR) + "/pointclouds/";

struct Read {
  CloudInfo info;
  std::vector<Point> points;
};

Read readAll(const std::string& path) {
  Read r;
  r.info = readPointCloud(path, [&](const Point* p, std::size_t n) { r.points.insert(r.points.end(), p, p + n); });
  return r;
}

std::string bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string writeScratch(const std::string& name, const std::string& bytes) {
  const std::string path = test::scratchPath(name);
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
  return path;
}

/// The message of the InvalidInput that reading `path` throws ("" when none: the test then fails on it).
std::string errorOf(const std::string& path) {
  try {
    readAll(path);
  } catch (const InvalidInput& e) {
    return e.what();
  }
  return "";
}

void expectError(const std::string& path, const std::string& part) {
  const std::string message = errorOf(path);
  ASSERT_FALSE(message.empty()) << path << " was read without error";
  EXPECT_NE(message.find(path), std::string::npos) << message;
  EXPECT_NE(message.find(part), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

/// The points of make_files.py: (i / 2, (i % 7) / 4 - 1, (i * i % 11) / 8 + 100), i = 0 .. 99.
void expectGeneratedPoints(const std::vector<Point>& points, double dx = 0, double dy = 0, double dz = 0,
                           bool rotated = false) {
  ASSERT_EQ(points.size(), 100u);
  for (int i = 0; i < 100; ++i) {
    const double x = i / 2.0, y = (i % 7) / 4.0 - 1.0, z = (i * i % 11) / 8.0 + 100.0;
    EXPECT_NEAR(points[i].x, (rotated ? -y : x) + dx, 1e-9) << i;
    EXPECT_NEAR(points[i].y, (rotated ? x : y) + dy, 1e-9) << i;
    EXPECT_NEAR(points[i].z, z + dz, 1e-9) << i;
  }
}

// --- LAS: laspy's files, with the values of laspy's own tests (tests/test_reading_1_2.py, _1_4.py) ----------

TEST(Las, SimpleLas12MatchesLaspysPublishedValues) {
  const Read r = readAll(kData + "simple.las");
  EXPECT_EQ(r.info.format, Format::las);
  EXPECT_EQ(r.info.version, "1.2");
  EXPECT_EQ(r.info.las_point_format, 3);
  ASSERT_EQ(r.points.size(), 1065u);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  int classes[256] = {0}, returns[16] = {0};
  int min_returns = 99, max_returns = 0;
  for (const Point& p : r.points) {
    const double v[3] = {p.x, p.y, p.z};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
    ++classes[p.classification];
    ++returns[p.return_number];
    min_returns = std::min<int>(min_returns, p.number_of_returns);
    max_returns = std::max<int>(max_returns, p.number_of_returns);
  }
  // Unscaled X max 63898255, min 63561985; Y 85353543 / 84889970; Z 58638 / 40659; scale 0.01, offset 0.
  EXPECT_NEAR(hi[0], 638982.55, 1e-6);
  EXPECT_NEAR(lo[0], 635619.85, 1e-6);
  EXPECT_NEAR(hi[1], 853535.43, 1e-6);
  EXPECT_NEAR(lo[1], 848899.70, 1e-6);
  EXPECT_NEAR(hi[2], 586.38, 1e-9);
  EXPECT_NEAR(lo[2], 406.59, 1e-9);
  EXPECT_EQ(classes[1], 789);
  EXPECT_EQ(classes[2], 276);
  // The header's points by return: 925, 114, 21, 5, 0.
  EXPECT_EQ(returns[1], 925);
  EXPECT_EQ(returns[2], 114);
  EXPECT_EQ(returns[3], 21);
  EXPECT_EQ(returns[4], 5);
  EXPECT_EQ(min_returns, 1);
  EXPECT_EQ(max_returns, 4);
  EXPECT_FALSE(r.info.epsg.has_value());
  EXPECT_TRUE(r.info.crs_wkt.empty());
}

TEST(Las, ExtraBytesAreSkipped) {
  // extrabytes.las (LAS 1.4, format 3 with extra bytes per point) holds simple.las's points.
  const Read simple = readAll(kData + "simple.las");
  const Read extra = readAll(kData + "extrabytes.las");
  EXPECT_EQ(extra.info.version, "1.4");
  ASSERT_EQ(extra.points.size(), simple.points.size());
  for (std::size_t i = 0; i < simple.points.size(); ++i) {
    EXPECT_EQ(extra.points[i].x, simple.points[i].x) << i;
    EXPECT_EQ(extra.points[i].y, simple.points[i].y) << i;
    EXPECT_EQ(extra.points[i].z, simple.points[i].z) << i;
    EXPECT_EQ(extra.points[i].classification, simple.points[i].classification) << i;
    EXPECT_EQ(extra.points[i].return_number, simple.points[i].return_number) << i;
  }
}

TEST(Las, Las14Format6MatchesLaspysPublishedValues) {
  const Read r = readAll(kData + "test1_4.las");
  EXPECT_EQ(r.info.las_point_format, 6);
  ASSERT_EQ(r.points.size(), 1000u);
  // Scale and offset from the header (bytes 131 and 155), applied to laspy's unscaled extremes.
  const std::string bytes = bytesOf(kData + "test1_4.las");
  double scale[3], offset[3];
  std::memcpy(scale, bytes.data() + 131, 24);
  std::memcpy(offset, bytes.data() + 155, 24);
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  int min_return = 99, max_return = 0;
  for (const Point& p : r.points) {
    const double v[3] = {p.x, p.y, p.z};
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], v[a]), hi[a] = std::max(hi[a], v[a]);
    EXPECT_EQ(p.classification, 2);
    min_return = std::min<int>(min_return, p.return_number);
    max_return = std::max<int>(max_return, p.return_number);
  }
  EXPECT_DOUBLE_EQ(hi[0], 1751224820.0 * scale[0] + offset[0]);
  EXPECT_DOUBLE_EQ(lo[0], 1320803567.0 * scale[0] + offset[0]);
  EXPECT_DOUBLE_EQ(hi[1], -860121188.0 * scale[1] + offset[1]);
  EXPECT_DOUBLE_EQ(lo[1], -864646690.0 * scale[1] + offset[1]);
  EXPECT_DOUBLE_EQ(hi[2], -1745638014.0 * scale[2] + offset[2]);
  EXPECT_DOUBLE_EQ(lo[2], -1751937981.0 * scale[2] + offset[2]);
  EXPECT_EQ(min_return, 1);
  EXPECT_EQ(max_return, 4);
  EXPECT_NE(r.info.crs_wkt.find("PROJCS"), std::string::npos) << r.info.crs_wkt;
}

TEST(Las, Las14Format7AndAutzenCarryTheirCrs) {
  const Read simple14 = readAll(kData + "simple1_4.las");
  EXPECT_EQ(simple14.info.las_point_format, 7);
  EXPECT_EQ(simple14.points.size(), 22600u);
  EXPECT_EQ(simple14.info.epsg, 4326);
  EXPECT_FALSE(simple14.info.crs_wkt.empty());
  const Read autzen = readAll(kData + "autzen.las");
  EXPECT_EQ(autzen.info.las_point_format, 1);
  EXPECT_EQ(autzen.points.size(), 106u);
  EXPECT_EQ(autzen.info.epsg, 2994);  // NAD83(HARN) / Oregon GIC Lambert (ft), the Autzen stadium survey
  for (const Read* r : {&simple14, &autzen}) {
    const auto& b = *r->info.declared_bounds;
    for (const Point& p : r->points) {
      EXPECT_GE(p.x, b[0] - 1e-9);
      EXPECT_LE(p.x, b[3] + 1e-9);
      EXPECT_GE(p.z, b[2] - 1e-9);
      EXPECT_LE(p.z, b[5] + 1e-9);
    }
  }
}

// --- LAS: every point format, written from the specification's tables -------------------------------------

template <typename T>
void put(std::string& s, std::size_t at, T value) {
  std::memcpy(&s[at], &value, sizeof(T));
}

/// A LAS file of `n` points (X = 1000 + 7 i, Y = -500 + 3 i, Z = 11 i at scale 0.001 and offset (600000,
/// 5000000, 100)), classification i % 19, return i % 3 + 1 of 3, with `extra` extra bytes per point, one VLR
/// before the points and, for 1.4, one EVLR after them.
std::string makeLas(int minor, int format, int n, int extra) {
  static const int kSize[] = {20, 28, 26, 34, 57, 63, 30, 36, 38, 59, 67};
  const std::size_t header = minor <= 2 ? 227 : minor == 3 ? 235 : 375;
  const std::string vlr_data = "vlr payload";
  const std::size_t point_offset = header + 54 + vlr_data.size();
  const std::size_t record = static_cast<std::size_t>(kSize[format] + extra);
  std::string s(point_offset + record * n, '\0');
  std::memcpy(&s[0], "LASF", 4);
  s[24] = 1;
  s[25] = static_cast<char>(minor);
  put<std::uint16_t>(s, 94, static_cast<std::uint16_t>(header));
  put<std::uint32_t>(s, 96, static_cast<std::uint32_t>(point_offset));
  put<std::uint32_t>(s, 100, 1);
  s[104] = static_cast<char>(format);
  put<std::uint16_t>(s, 105, static_cast<std::uint16_t>(record));
  put<std::uint32_t>(s, 107, format >= 6 ? 0u : static_cast<std::uint32_t>(n));
  const double scale[3] = {0.001, 0.001, 0.001}, offset[3] = {600000, 5000000, 100};
  std::memcpy(&s[131], scale, 24);
  std::memcpy(&s[155], offset, 24);
  if (minor >= 4) put<std::uint64_t>(s, 247, static_cast<std::uint64_t>(n));
  // The VLR: user "arena-test", record 7.
  std::memcpy(&s[header + 2], "arena-test", 10);
  put<std::uint16_t>(s, header + 18, 7);
  put<std::uint16_t>(s, header + 20, static_cast<std::uint16_t>(vlr_data.size()));
  std::memcpy(&s[header + 54], vlr_data.data(), vlr_data.size());
  for (int i = 0; i < n; ++i) {
    const std::size_t at = point_offset + record * i;
    put<std::int32_t>(s, at, 1000 + 7 * i);
    put<std::int32_t>(s, at + 4, -500 + 3 * i);
    put<std::int32_t>(s, at + 8, 11 * i);
    const int ret = i % 3 + 1;
    if (format >= 6) {
      s[at + 14] = static_cast<char>(ret | (3 << 4));
      s[at + 16] = static_cast<char>(i % 19);
    } else {
      s[at + 14] = static_cast<char>(ret | (3 << 3));
      s[at + 15] = static_cast<char>(i % 19);
    }
    for (int k = kSize[format]; k < kSize[format] + extra; ++k) s[at + k] = static_cast<char>(0xEE);
  }
  if (minor >= 4) {
    const std::string evlr_data = "evlr payload";
    std::string evlr(60 + evlr_data.size(), '\0');
    std::memcpy(&evlr[2], "arena-test", 10);
    put<std::uint64_t>(evlr, 20, evlr_data.size());
    std::memcpy(&evlr[60], evlr_data.data(), evlr_data.size());
    put<std::uint64_t>(s, 235, s.size());
    put<std::uint32_t>(s, 243, 1);
    s += evlr;
  }
  return s;
}

TEST(Las, EveryPointFormatAndVersion) {
  for (int format = 0; format <= 10; ++format) {
    for (int minor : {2, 3, 4}) {
      if (format > 5 && minor < 4) continue;
      for (int extra : {0, 5}) {
        const std::string name = "f" + std::to_string(format) + "_v" + std::to_string(minor) + "_e" + std::to_string(extra) + ".las";
        const Read r = readAll(writeScratch(name, makeLas(minor, format, 40, extra)));
        ASSERT_EQ(r.points.size(), 40u) << name;
        EXPECT_EQ(r.info.las_point_format, format);
        for (int i = 0; i < 40; ++i) {
          const Point& p = r.points[i];
          EXPECT_NEAR(p.x, 600000 + (1000 + 7 * i) * 0.001, 1e-9) << name << " " << i;
          EXPECT_NEAR(p.y, 5000000 + (-500 + 3 * i) * 0.001, 1e-8) << name << " " << i;
          EXPECT_NEAR(p.z, 100 + 11 * i * 0.001, 1e-9) << name << " " << i;
          EXPECT_EQ(p.classification, i % 19) << name;
          EXPECT_EQ(p.return_number, i % 3 + 1) << name;
          EXPECT_EQ(p.number_of_returns, 3) << name;
        }
      }
    }
  }
}

TEST(Las, BadHeadersAreRefusedWithTheirByte) {
  const std::string good = makeLas(4, 6, 10, 2);
  auto variant = [&](const std::string& name, auto change) {
    std::string s = good;
    change(s);
    return writeScratch(name, s);
  };
  expectError(variant("sig.las", [](std::string& s) { s[0] = 'X'; }), "byte 0: not a LAS file");
  expectError(variant("ver.las", [](std::string& s) { s[25] = 9; }), "byte 24: LAS version 1.9");
  expectError(variant("hsize.las", [](std::string& s) { put<std::uint16_t>(s, 94, 300); }), "byte 94: header size 300");
  expectError(variant("laz.las", [](std::string& s) { s[104] = static_cast<char>(6 | 0x80); }), "laszip -i in.laz");
  expectError(variant("fmt.las", [](std::string& s) { s[104] = 11; }), "byte 104: point data format 11");
  expectError(variant("reclen.las", [](std::string& s) { put<std::uint16_t>(s, 105, 29); }),
              "byte 105: point data record length 29 is below point format 6's 30 bytes");
  expectError(variant("offset.las", [](std::string& s) { put<std::uint32_t>(s, 96, 1u << 30); }), "byte 96: offset to point data");
  expectError(variant("legacy.las", [](std::string& s) { put<std::uint32_t>(s, 107, 9); }),
              "byte 107: the legacy point count 9 disagrees with the 64-bit count 10");
  expectError(variant("more.las", [](std::string& s) { put<std::uint64_t>(s, 247, 11); }), "byte 247: the header counts 11 points");
  expectError(variant("fewer.las", [](std::string& s) { put<std::uint64_t>(s, 247, 9); }), "the point data holds 10");
  expectError(variant("huge.las", [](std::string& s) { put<std::uint64_t>(s, 247, ~std::uint64_t{0} / 2); }), "room for 10");
  expectError(variant("scale.las", [](std::string& s) { put<double>(s, 139, 0.0); }), "byte 139: scale factor y = 0");
  expectError(variant("nanoffset.las", [](std::string& s) { put<double>(s, 171, NAN); }), "byte 171: offset z = nan");
  expectError(variant("vlr.las", [](std::string& s) { put<std::uint16_t>(s, 375 + 20, 500); }), "runs past the point data");
  expectError(variant("vlrcount.las", [](std::string& s) { put<std::uint32_t>(s, 100, 3); }), "VLR 2 of 3 does not fit");
  expectError(variant("evlr.las", [](std::string& s) { put<std::uint64_t>(s, s.size() - 72 + 20, 1000); }), "EVLR 1");
  expectError(variant("zero.las", [](std::string& s) {
                put<std::uint64_t>(s, 247, 0);
                s.resize(375 + 54 + 11);
                put<std::uint32_t>(s, 243, 0);
              }),
              "holds no point");
  expectError(variant("format6v12.las", [](std::string& s) { s[25] = 2; }), "needs LAS 1.4");
  const std::string laz = writeScratch("cloud.laz", good);
  expectError(laz, "decompress it to LAS first");
}

TEST(Las, EveryTruncationIsRefusedWithItsByte) {
  const std::string bytes = bytesOf(kData + "simple.las");
  // Every cut inside the header and a spread of cuts through the points.
  std::vector<std::size_t> cuts;
  for (std::size_t c = 0; c < 240; ++c) cuts.push_back(c);
  for (std::size_t c = 240; c < bytes.size(); c += 997) cuts.push_back(c);
  cuts.push_back(bytes.size() - 1);
  for (const std::size_t cut : cuts) {
    const std::string path = writeScratch("cut.las", bytes.substr(0, cut));
    const std::string message = errorOf(path);
    ASSERT_FALSE(message.empty()) << "cut at " << cut;
    EXPECT_NE(message.find("byte"), std::string::npos) << message;
  }
}

TEST(Las, RandomDamageGivesPointsOrInvalidInput) {
  // Flipped bytes in the header and the VLRs: either a cloud that passes every check or InvalidInput, never
  // another exception (ASan and UBSan watch the rest in the sanitizer build).
  const std::string bytes = bytesOf(kData + "autzen.las");
  std::mt19937 random(7);
  for (int trial = 0; trial < 400; ++trial) {
    std::string s = bytes;
    for (int k = 0; k < 3; ++k) s[random() % 400] = static_cast<char>(random());
    const std::string path = writeScratch("damaged.las", s);
    try {
      const Read r = readAll(path);
      EXPECT_EQ(r.points.size(), r.info.declared_points);
    } catch (const InvalidInput&) {
    }
  }
}

// --- PLY ------------------------------------------------------------------------------------------------------

TEST(Ply, Open3dAndCloudCompareFiles) {
  for (const char* name : {"open3d_ascii.ply", "open3d_binary.ply", "cloudcompare_be.ply"}) {
    const Read r = readAll(kData + name);
    EXPECT_EQ(r.info.format, Format::ply) << name;
    expectGeneratedPoints(r.points);
  }
  EXPECT_EQ(readAll(kData + "cloudcompare_be.ply").info.version, "binary_big_endian");
}

TEST(Ply, ListsAndOtherElementsAreSkipped) {
  std::string s = "ply\nformat binary_little_endian 1.0\ncomment hand-made\nelement camera 1\nproperty float f\n"
                  "element vertex 2\nproperty list uchar int ids\nproperty short x\nproperty uint16 y\n"
                  "property int8 z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const auto add = [&](const void* p, std::size_t n) { s.append(static_cast<const char*>(p), n); };
  const float f = 1.5f;
  add(&f, 4);
  for (int i = 0; i < 2; ++i) {
    const unsigned char count = static_cast<unsigned char>(i + 1);
    add(&count, 1);
    for (int k = 0; k < count; ++k) add(&k, 4);
    const std::int16_t x = static_cast<std::int16_t>(-300 + i);
    const std::uint16_t y = static_cast<std::uint16_t>(60000 + i);
    const std::int8_t z = static_cast<std::int8_t>(-5 - i);
    add(&x, 2);
    add(&y, 2);
    add(&z, 1);
  }
  const unsigned char three = 3;
  add(&three, 1);
  for (int k = 0; k < 3; ++k) add(&k, 4);
  const Read r = readAll(writeScratch("lists.ply", s));
  ASSERT_EQ(r.points.size(), 2u);
  EXPECT_EQ(r.points[1].x, -299);
  EXPECT_EQ(r.points[1].y, 60001);
  EXPECT_EQ(r.points[1].z, -6);
  // One byte short, one byte over.
  expectError(writeScratch("short.ply", s.substr(0, s.size() - 1)), "list vertex_indices counts 3 items, 11 bytes remain");
  expectError(writeScratch("over.ply", s + "x"), "1 bytes after the last declared record");
}

TEST(Ply, BadFilesAreRefused) {
  const std::string bin = bytesOf(kData + "open3d_binary.ply");
  const std::size_t data = bin.find("end_header\n") + 11;
  expectError(writeScratch("cut.ply", bin.substr(0, data + 500)), "byte " + std::to_string(data) + ": truncated");
  std::string more = bin;
  more.replace(more.find("vertex 100"), 10, "vertex 101");
  expectError(writeScratch("more.ply", more), "truncated: the header declares 101 'vertex' records");
  std::string fewer = bin;
  fewer.replace(fewer.find("vertex 100"), 10, "vertex 099");
  expectError(writeScratch("fewer.ply", fewer), "bytes after the last declared record");
  std::string huge = bin;
  huge.replace(huge.find("vertex 100"), 10, "vertex 18446744073709551615");
  expectError(writeScratch("huge.ply", huge), "truncated");

  const std::string ascii = bytesOf(kData + "open3d_ascii.ply");
  std::string nan = ascii;
  const std::size_t first = nan.find("end_header\n") + 11;
  nan.replace(first, 1, "nan");
  const std::size_t header_lines = static_cast<std::size_t>(std::count(ascii.begin(), ascii.begin() + first, '\n'));
  expectError(writeScratch("nan.ply", nan), "line " + std::to_string(header_lines + 1) + ": vertex 0 has a non-finite");
  std::size_t cut = ascii.size() - 1;
  for (int k = 0; k < 8; ++k) cut = ascii.rfind('\n', cut - 1);  // the last 8 vertex lines gone
  expectError(writeScratch("cutascii.ply", ascii.substr(0, cut + 1)), "truncated: the file ends after 92 of the 100 'vertex' records");
  expectError(writeScratch("noheader.ply", "ply\nformat ascii 1.0\nelement vertex 1\n"), "no 'end_header'");
  expectError(writeScratch("novertex.ply", "ply\nformat ascii 1.0\nelement face 0\nend_header\n"), "no 'vertex' element");
  expectError(writeScratch("noz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 2\n"),
              "no property z");
  expectError(writeScratch("empty.ply", "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
                                        "property float z\nend_header\n"),
              "holds no point");
  expectError(writeScratch("type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n"), "bad property");
  expectError(writeScratch("ascii-extra.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                                              "property float z\nend_header\n1 2 3\n4 5 6\n"),
              "line 9: data after the last declared record");
}

// --- PCD ------------------------------------------------------------------------------------------------------

TEST(Pcd, Open3dFilesInEveryEncoding) {
  for (const char* name : {"open3d_ascii.pcd", "open3d_binary.pcd", "open3d_compressed.pcd"}) {
    const Read r = readAll(kData + name);
    EXPECT_EQ(r.info.format, Format::pcd) << name;
    EXPECT_FALSE(r.info.sensor_origin.has_value()) << name;  // VIEWPOINT 0 0 0 1 0 0 0
    expectGeneratedPoints(r.points);
  }
}

TEST(Pcd, ViewpointPlacesThePointsAndIsTheSensorOrigin) {
  // make_files.py: VIEWPOINT 10 20 30, 90 degrees about z.
  const Read r = readAll(kData + "viewpoint_ascii.pcd");
  expectGeneratedPoints(r.points, 10, 20, 30, true);
  ASSERT_TRUE(r.info.sensor_origin.has_value());
  EXPECT_EQ((*r.info.sensor_origin)[0], 10);
  EXPECT_EQ((*r.info.sensor_origin)[2], 30);
}

TEST(Pcd, BadFilesAreRefused) {
  const std::string compressed = bytesOf(kData + "open3d_compressed.pcd");
  const std::size_t data = compressed.find("DATA binary_compressed\n") + 23;
  expectError(writeScratch("cut.pcd", compressed.substr(0, compressed.size() - 10)), "truncated: the compressed size");
  std::string points = compressed;
  points.replace(points.find("POINTS 100"), 10, "POINTS 101");
  expectError(writeScratch("points.pcd", points), "POINTS 101 differs from WIDTH x HEIGHT");
  std::string both = points;
  both.replace(both.find("WIDTH 100"), 9, "WIDTH 101");
  expectError(writeScratch("both.pcd", both), "byte " + std::to_string(data + 4) + ": the uncompressed size 2800 is not POINTS 101");
  // Damage inside the LZF stream: a back reference before the start, or a short output.
  int refused = 0;
  for (std::size_t at = data + 8; at < std::min(compressed.size(), data + 308); ++at) {
    std::string s = compressed;
    s[at] = static_cast<char>(s[at] ^ 0xA5);
    const std::string message = errorOf(writeScratch("lzf.pcd", s));
    if (!message.empty()) {
      ++refused;
      EXPECT_NE(message.find("LZF"), std::string::npos) << message;
    }
  }
  EXPECT_GT(refused, 0);

  const std::string binary = bytesOf(kData + "open3d_binary.pcd");
  expectError(writeScratch("cut-binary.pcd", binary.substr(0, binary.size() - 1)), "truncated: POINTS 100 of 28 bytes");
  expectError(writeScratch("long-binary.pcd", binary + "xx"), "2 bytes after the declared points");

  const std::string ascii = bytesOf(kData + "open3d_ascii.pcd");
  std::string nan = ascii;
  nan.replace(nan.find("DATA ascii\n") + 11, 1, "nan");
  expectError(writeScratch("nan.pcd", nan), "line 12: point 0 has a non-finite coordinate");
  expectError(writeScratch("cut-ascii.pcd", ascii.substr(0, ascii.size() - 40)), "the file ends after 99 of the 100 points");
  expectError(writeScratch("nofields.pcd", "VERSION 0.7\nWIDTH 1\nDATA ascii\n1 2 3\n"), "no FIELDS line");
  expectError(writeScratch("noz.pcd", "VERSION 0.7\nFIELDS x y\nSIZE 4 4\nTYPE F F\nCOUNT 1 1\nWIDTH 1\nPOINTS 1\nDATA ascii\n1 2\n"),
              "FIELDS has no z");
  expectError(writeScratch("type.pcd", "FIELDS x y z\nSIZE 4 4 2\nTYPE F F F\nWIDTH 1\nPOINTS 1\nDATA binary\n"),
              "field z has TYPE F with SIZE 2");
  expectError(writeScratch("quat.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 1\nVIEWPOINT 0 0 0 2 0 0 0\nPOINTS 1\nDATA ascii\n1 2 3\n"),
              "has norm 2");
  expectError(writeScratch("empty.pcd", "FIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nWIDTH 0\nPOINTS 0\nDATA ascii\n"), "holds no point");
}

TEST(Pcd, OrganisedCloudsSkipPixelsWithoutAReturn) {
  const std::string s = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 8\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 2\nPOINTS 4\n"
                        "DATA ascii\n1 2 3\nnan nan nan\n4 5 6\n7 8 9\n";
  const Read r = readAll(writeScratch("organised.pcd", s));
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(r.info.skipped, 1u);
  EXPECT_EQ(r.points[2].z, 9);
  // One NaN coordinate of three is damage, not a missing return.
  std::string half = s;
  half.replace(half.find("nan nan nan"), 11, "1 nan 2");
  expectError(writeScratch("half.pcd", half), "line 11: point 1 has a non-finite coordinate");
}

TEST(Lzf, LiteralsAndOverlappingBackReferences) {
  // "abc" literal, then a back reference of length 7 at distance 3 (ctrl (7-2) << 5, offset byte 2), then a
  // long reference (len 7 + extra 1 + 2 = 10) at distance 1.
  const unsigned char in[] = {2, 'a', 'b', 'c', (5 << 5), 2, (7 << 5), 1, 0};
  const std::vector<unsigned char> out = lzfDecompress(in, sizeof in, 3 + 7 + 10, "test");
  EXPECT_EQ(std::string(out.begin(), out.end()), "abcabcabca" "aaaaaaaaaa");
  EXPECT_THROW(lzfDecompress(in, sizeof in, 19, "test"), InvalidInput);  // output would exceed
  EXPECT_THROW(lzfDecompress(in, sizeof in, 21, "test"), InvalidInput);  // output short
  const unsigned char before[] = {0, 'a', (1 << 5), 5};
  EXPECT_THROW(lzfDecompress(before, sizeof before, 4, "test"), InvalidInput);
  const unsigned char cut[] = {5, 'a'};
  EXPECT_THROW(lzfDecompress(cut, sizeof cut, 6, "test"), InvalidInput);
}

// --- XYZ / CSV ------------------------------------------------------------------------------------------------

TEST(Xyz, CloudCompareCsvAndHandWrittenText) {
  const Read cc = readAll(kData + "cloudcompare.csv");
  EXPECT_EQ(cc.info.format, Format::xyz);
  expectGeneratedPoints(cc.points);
  const Read r = readAll(writeScratch("points.xyz", "x y z intensity\n# a comment\n\n1 2 3 9\n4;5;6\n+7,\t8e0, -9.5\n"));
  ASSERT_EQ(r.points.size(), 3u);
  EXPECT_EQ(r.points[2].x, 7);
  EXPECT_EQ(r.points[2].z, -9.5);
  expectError(writeScratch("bad.xyz", "1 2 3\n4 5\n"), "line 2: expected x y z");
  // A line of separators only is blank (found by fuzz_xyz: "//\377\0\0+/\n,").
  EXPECT_EQ(readAll(writeScratch("commas.xyz", ",\n1,2,3\n ; ,\n")).points.size(), 1u);
  expectError(writeScratch("late-header.xyz", "1 2 3\nx y z\n"), "line 2: expected x y z");
  expectError(writeScratch("nan.txt", "1 2 3\n4 nan 6\n"), "line 2: a non-finite coordinate");
  expectError(writeScratch("inf.csv", "1,2,1e999\n"), "line 1: expected x y z");
  expectError(writeScratch("empty.xyz", "x,y,z\n"), "holds no point");
  expectError(writeScratch("cloud.bin", "1 2 3\n"), "none of the text formats");
}

}  // namespace
}  // namespace arena::pointcloud
