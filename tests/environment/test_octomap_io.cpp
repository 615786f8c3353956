// Loading and saving Octomap files: the facts of map_test_3 and every kind of bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <set>
#include <string>
#include <tuple>

#include <octomap/OcTree.h>

#include "arena/core/error.hpp"
#include "arena/environment/octomap_io.hpp"
#include "support/scratch.hpp"

namespace arena {
namespace {

const std::string kMap = std::string(ARENA_TEST_DATA_DIR) + "/map_test_3.bt";

/// Scratch files private to this test process (tests/support/scratch.hpp), removed by the fixture.
class OctomapIo : public ::testing::Test {
 protected:
  void TearDown() override {
    for (const auto& p : created_) std::filesystem::remove(p);
  }
  std::string scratch(const std::string& name) {
    const std::string path = arena::test::scratchPath(name);
    created_.push_back(path);
    return path;
  }
  static std::string readAll(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  }
  static void writeAll(const std::string& path, const std::string& bytes) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes;
  }
  /// Expects InvalidInput whose message names `path` and contains `why`.
  static void expectRejected(const std::string& path, const std::string& why) {
    try {
      loadOctomap(path);
      FAIL() << "no exception for " << path;
    } catch (const InvalidInput& e) {
      const std::string message = e.what();
      EXPECT_NE(message.find(path), std::string::npos) << message;
      EXPECT_NE(message.find(why), std::string::npos) << message;
    }
  }
  std::vector<std::string> created_;
};

using Key = std::tuple<int, int, int>;
std::set<Key> asSet(const std::vector<Index3>& voxels) {
  std::set<Key> s;
  for (const auto& v : voxels) s.emplace(v.x(), v.y(), v.z());
  return s;
}

TEST_F(OctomapIo, MapTest3HasThePublishedFacts) {
  // Given the scan of tests/data (README: 19,363 occupied leaves at 1 m, x in [-36, 130], y in [-34, 73],
  // z in [-2, 50]). Octomap itself, as the oracle, counts the leaves: 19,080 at the finest depth 16 and 283
  // pruned leaves at depth 15 (2 m cubes), so the map expands to 19,080 + 8 x 283 = 21,344 voxels of 1 m.
  octomap::OcTree tree(1.0);
  ASSERT_TRUE(tree.readBinary(kMap));
  std::size_t leaves = 0;
  std::size_t fine = 0;
  std::size_t coarse = 0;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs(); ++it) {
    ASSERT_TRUE(tree.isNodeOccupied(*it));
    ++leaves;
    fine += it.getDepth() == 16;
    coarse += it.getDepth() == 15;
  }
  EXPECT_EQ(leaves, 19363u);
  EXPECT_EQ(fine, 19080u);
  EXPECT_EQ(coarse, 283u);

  const VoxelMap map = loadOctomap(kMap);
  EXPECT_DOUBLE_EQ(map.resolution, 1.0);
  EXPECT_EQ(map.occupied.size(), 21344u);
  EXPECT_TRUE(map.known_free.empty());
  EXPECT_EQ(asSet(map.occupied).size(), 21344u);  // no voxel twice
  // Every expanded voxel lies in an occupied leaf of the tree (Octomap's search at the voxel centre).
  for (const Index3& v : map.occupied) {
    const Vec3 c = map.voxelCenter(v);
    const octomap::OcTreeNode* node = tree.search(c.x(), c.y(), c.z());
    ASSERT_NE(node, nullptr);
    ASSERT_TRUE(tree.isNodeOccupied(node));
  }
  EXPECT_EQ(map.source, kMap);
  const Box3 extent = map.occupiedExtent();
  EXPECT_DOUBLE_EQ(extent.min.x(), -36.0);
  EXPECT_DOUBLE_EQ(extent.max.x(), 130.0);
  EXPECT_DOUBLE_EQ(extent.min.y(), -34.0);
  EXPECT_DOUBLE_EQ(extent.max.y(), 73.0);
  EXPECT_DOUBLE_EQ(extent.min.z(), -2.0);
  EXPECT_DOUBLE_EQ(extent.max.z(), 50.0);
}

TEST_F(OctomapIo, SaveThenLoadGivesTheSameVoxels) {
  VoxelMap map;
  map.resolution = 0.25;
  // A block of 2x2x2 (prunable into one coarser leaf), a lone voxel far away, negative indices, free voxels.
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j)
      for (int k = 0; k < 2; ++k) map.occupied.emplace_back(4 + i, -6 + j, 2 + k);
  map.occupied.emplace_back(-100, 37, -3);
  map.occupied.emplace_back(32767, -32768, 0);
  map.known_free.emplace_back(1, 1, 1);
  map.known_free.emplace_back(-2, 0, 5);
  const std::string path = scratch("roundtrip.bt");
  saveOctomap(map, path);
  const VoxelMap back = loadOctomap(path);
  EXPECT_DOUBLE_EQ(back.resolution, 0.25);
  EXPECT_EQ(asSet(back.occupied), asSet(map.occupied));
  EXPECT_EQ(asSet(back.known_free), asSet(map.known_free));
  EXPECT_EQ(back.occupied.size(), map.occupied.size());
}

TEST_F(OctomapIo, CoarseLeavesExpandToFinestVoxels) {
  // 8^3 voxels aligned on an 8-voxel boundary prune into a single leaf three levels above the finest.
  VoxelMap map;
  map.resolution = 0.5;
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 8; ++j)
      for (int k = 0; k < 8; ++k) map.occupied.emplace_back(8 + i, -16 + j, k);
  const std::string path = scratch("coarse.bt");
  saveOctomap(map, path);
  // The pruned tree is tiny: 16 levels of one inner node, a leaf at depth 13 (2 bytes per inner node).
  EXPECT_LT(readAll(path).size(), 300u);
  const VoxelMap back = loadOctomap(path);
  EXPECT_EQ(back.occupied.size(), 512u);
  EXPECT_EQ(asSet(back.occupied), asSet(map.occupied));
  const Box3 extent = back.occupiedExtent();
  EXPECT_DOUBLE_EQ(extent.min.x(), 4.0);
  EXPECT_DOUBLE_EQ(extent.max.x(), 8.0);
  EXPECT_DOUBLE_EQ(extent.min.y(), -8.0);
  EXPECT_DOUBLE_EQ(extent.max.z(), 4.0);
}

TEST_F(OctomapIo, MissingFileIsRejected) {
  expectRejected(std::string(ARENA_TEST_DATA_DIR) + "/no_such_map.bt", "does not exist");
}

TEST_F(OctomapIo, DirectoryIsRejected) { expectRejected(std::string(ARENA_TEST_DATA_DIR), "directory"); }

TEST_F(OctomapIo, TruncatedCopiesAreRejected) {
  const std::string bytes = readAll(kMap);
  ASSERT_GT(bytes.size(), 1000u);
  // Cut in the tree data (several places), in the header, and just one byte short.
  for (std::size_t length : {bytes.size() - 1, bytes.size() / 2, std::size_t{200}, std::size_t{60}, std::size_t{10}}) {
    const std::string path = scratch("truncated_" + std::to_string(length) + ".bt");
    writeAll(path, bytes.substr(0, length));
    const std::string why = length > 150 ? "truncated (the tree data ends early)" : "truncated";
    expectRejected(path, why);
  }
}

TEST_F(OctomapIo, TextFileIsRejected) {
  const std::string path = scratch("notes.bt");
  writeAll(path, "start: [0, 0, 0]\ngoal: [1, 2, 3]\n");
  expectRejected(path, "is not an Octomap file");
}

TEST_F(OctomapIo, EmptyFileIsRejected) {
  const std::string path = scratch("zero_bytes.bt");
  writeAll(path, "");
  expectRejected(path, "is empty");
}

TEST_F(OctomapIo, EmptyTreeIsRejected) {
  VoxelMap empty;
  empty.resolution = 1.0;
  const std::string path = scratch("empty_tree.bt");
  saveOctomap(empty, path);
  expectRejected(path, "empty tree");
}

TEST_F(OctomapIo, TreeWithOnlyFreeVoxelsIsRejected) {
  VoxelMap free_only;
  free_only.resolution = 1.0;
  free_only.known_free.emplace_back(0, 0, 0);
  const std::string path = scratch("free_only.bt");
  saveOctomap(free_only, path);
  expectRejected(path, "holds no occupied voxel");
}

TEST_F(OctomapIo, HeaderLiesAboutTheNodeCount) {
  std::string bytes = readAll(kMap);
  const std::size_t at = bytes.find("size ");
  ASSERT_NE(at, std::string::npos);
  const std::size_t end = bytes.find('\n', at);
  bytes.replace(at, end - at, "size 12");
  const std::string path = scratch("wrong_size.bt");
  writeAll(path, bytes);
  expectRejected(path, "the header announces 12 nodes");
}

TEST_F(OctomapIo, CorruptedCopiesNeverCrash) {
  // Seeded random damage to the tree data of map_test_3 (flipped bytes, garbage tails, cuts): every copy either
  // loads or is rejected with InvalidInput naming the file. Under the sanitizer build this also checks that no
  // damaged input reaches undefined behaviour in Octomap's readers.
  const std::string bytes = readAll(kMap);
  const std::size_t data = bytes.find("data\n") + 5;
  ASSERT_GT(bytes.size(), data + 100);
  std::mt19937_64 rng(8128);
  std::uniform_int_distribution<std::size_t> where(data, bytes.size() - 1);
  std::uniform_int_distribution<int> byte(0, 255);
  int rejected = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::string damaged = bytes;
    switch (trial % 3) {
      case 0:  // a few flipped bytes
        for (int n = 0; n < 1 + trial % 5; ++n) damaged[where(rng)] = static_cast<char>(byte(rng));
        break;
      case 1:  // garbage from some point on
        for (std::size_t i = where(rng); i < damaged.size(); ++i) damaged[i] = static_cast<char>(byte(rng));
        break;
      default:  // cut and padded with garbage
        damaged.resize(where(rng));
        for (int n = 0; n < 64; ++n) damaged.push_back(static_cast<char>(byte(rng)));
    }
    const std::string path = scratch("damaged_" + std::to_string(trial) + ".bt");
    writeAll(path, damaged);
    try {
      const VoxelMap map = loadOctomap(path);
      EXPECT_FALSE(map.occupied.empty());
    } catch (const InvalidInput& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 30);
}

TEST_F(OctomapIo, OtherTreeTypeIsRejected) {
  const std::string path = scratch("color.ot");
  writeAll(path, "# Octomap OcTree file\nid ColorOcTree\nsize 1\nres 0.1\ndata\n0123456789");
  expectRejected(path, "not an OcTree");
}

TEST_F(OctomapIo, FullFormatIsRead) {
  // A hand-written .ot: root (log-odds 2) with one child (bit 0) that is a leaf of log-odds 2, ... down to
  // depth 16, i.e. a single occupied voxel at the lowest key of the root's child 0 chain.
  std::string data;
  const float occupied = 2.0f;
  for (int depth = 0; depth <= 16; ++depth) {
    data.append(reinterpret_cast<const char*>(&occupied), sizeof(float));
    data.push_back(depth < 16 ? '\x01' : '\x00');
  }
  const std::string path = scratch("one_voxel.ot");
  writeAll(path, "# Octomap OcTree file\n# comment\nid OcTree\nsize 17\nres 0.5\ndata\n" + data);
  const VoxelMap map = loadOctomap(path);
  ASSERT_EQ(map.occupied.size(), 1u);
  EXPECT_DOUBLE_EQ(map.resolution, 0.5);
  // Child 0 at every level takes the lower half on each axis: key 0, index -32768.
  EXPECT_EQ(map.occupied[0], Index3(-32768, -32768, -32768));

  // Cut one byte off: truncated.
  const std::string cut = scratch("one_voxel_cut.ot");
  writeAll(cut, readAll(path).substr(0, readAll(path).size() - 1));
  expectRejected(cut, "truncated");
  // Empty full-format tree (Octomap itself would read past the end here).
  const std::string empty = scratch("empty.ot");
  writeAll(empty, "# Octomap OcTree file\nid OcTree\nsize 0\nres 0.5\ndata\n");
  expectRejected(empty, "empty tree");
}

TEST_F(OctomapIo, SaveRejectsBadInput) {
  VoxelMap map;
  map.resolution = 1.0;
  map.occupied.emplace_back(40000, 0, 0);
  EXPECT_THROW(saveOctomap(map, scratch("range.bt")), InvalidInput);
  map.occupied = {Index3(0, 0, 0)};
  map.resolution = -1.0;
  EXPECT_THROW(saveOctomap(map, scratch("res.bt")), InvalidInput);
  map.resolution = 1.0;
  try {
    saveOctomap(map, "/nonexistent_dir_arena/x.bt");
    FAIL();
  } catch (const InvalidInput& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent_dir_arena/x.bt"), std::string::npos);
  }
}

}  // namespace
}  // namespace arena
