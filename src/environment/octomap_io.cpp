#include "arena/environment/octomap_io.hpp"

#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <octomap/OcTree.h>

#include "arena/core/error.hpp"

namespace arena {

namespace {

// Octomap's own parsers trust their input: a truncated stream leaves the child bytes uninitialised and the reader
// recurses on garbage, an empty .ot tree is read past its end, and failures only print to stderr. So the file is
// read into memory and its header and node structure are checked here first; Octomap only ever parses input that
// is known to be complete and consistent.

const char* const kBinaryHeader = "# Octomap OcTree binary file";  // AbstractOccupancyOcTree::binaryFileHeader
const char* const kFullHeader = "# Octomap OcTree file";          // AbstractOcTree::fileHeader
constexpr int kTreeDepth = 16;                                   // OcTree keys are 16 bits per axis
constexpr int kKeyOffset = 32768;                                 // Octomap's tree_max_val for depth 16

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw InvalidInput("octomap file '" + path + "': " + why);
}

struct Header {
  std::string id;
  double resolution = 0.0;
  unsigned long size = 0;
  bool has_id = false;
  bool has_resolution = false;
  bool has_size = false;
  std::size_t data_offset = 0;  ///< first byte of the tree data
};

/// The header grammar of AbstractOcTree::readHeader: keyword lines "id", "size", "res", comment lines starting
/// with '#', ending with a line "data".
Header parseHeader(const std::string& path, const std::string& bytes, std::size_t first_line_end) {
  Header header;
  std::size_t pos = first_line_end;
  const auto skipLine = [&]() {
    const std::size_t nl = bytes.find('\n', pos);
    pos = nl == std::string::npos ? bytes.size() : nl + 1;
  };
  const auto nextToken = [&]() {
    while (pos < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    const std::size_t start = pos;
    while (pos < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[pos]))) ++pos;
    return bytes.substr(start, pos - start);
  };
  // Keyword lines are short; a header that runs on for long is not an Octomap header.
  constexpr std::size_t kMaxHeaderBytes = 1 << 16;
  while (true) {
    if (pos >= bytes.size() || pos > kMaxHeaderBytes) fail(path, "truncated or malformed header (no 'data' line)");
    const std::string token = nextToken();
    if (token.empty()) fail(path, "truncated header (no 'data' line)");
    if (token == "data") {
      skipLine();
      break;
    }
    if (token[0] == '#') {
      skipLine();
    } else if (token == "id") {
      header.id = nextToken();
      header.has_id = !header.id.empty();
    } else if (token == "res") {
      const std::string value = nextToken();
      char* end = nullptr;
      header.resolution = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !std::isfinite(header.resolution) || header.resolution <= 0.0) {
        fail(path, "header res = '" + value + "': must be a positive number");
      }
      header.has_resolution = true;
    } else if (token == "size") {
      const std::string value = nextToken();
      char* end = nullptr;
      header.size = std::strtoul(value.c_str(), &end, 10);
      if (value.empty() || *end != '\0' || value[0] == '-' || header.size > 0xFFFFFFFFUL) {
        fail(path, "header size = '" + value + "': must be a node count");
      }
      header.has_size = true;
    } else {
      skipLine();  // Octomap skips unknown keywords too
    }
  }
  header.data_offset = pos;
  if (!header.has_id) fail(path, "header has no 'id' line");
  if (header.id == "1") header.id = "OcTree";  // deprecated id, accepted by Octomap
  if (header.id != "OcTree") fail(path, "holds an octree of type '" + header.id + "', not an OcTree");
  if (!header.has_resolution) fail(path, "header has no 'res' line");
  if (!header.has_size) fail(path, "header has no 'size' line");
  return header;
}

/// Walks the node structure of OccupancyOcTreeBase::writeBinaryNode (two bytes per node holding 2-bit codes for
/// its 8 children: 01 occupied leaf, 10 free leaf, 11 inner node, 00 none) and returns the node count.
std::size_t countBinaryNodes(const std::string& path, const std::string& bytes, std::size_t& pos, int depth) {
  if (pos + 2 > bytes.size()) fail(path, "truncated (the tree data ends early)");
  const auto c1 = static_cast<unsigned char>(bytes[pos]);
  const auto c2 = static_cast<unsigned char>(bytes[pos + 1]);
  pos += 2;
  std::size_t count = 1;
  for (int i = 0; i < 8; ++i) {
    const unsigned code = ((i < 4 ? c1 : c2) >> (2 * (i % 4))) & 3U;
    if (code == 0) continue;
    if (code == 3) {
      if (depth + 1 >= kTreeDepth) fail(path, "corrupt (tree data deeper than 16 levels)");
      count += countBinaryNodes(path, bytes, pos, depth + 1);
    } else {
      count += 1;
    }
  }
  return count;
}

/// Walks the node structure of OcTreeBaseImpl::writeNodesRecurs for OcTreeNode (a float log-odds value, then one
/// byte whose bits mark the existing children) and returns the node count.
std::size_t countFullNodes(const std::string& path, const std::string& bytes, std::size_t& pos, int depth) {
  if (pos + sizeof(float) + 1 > bytes.size()) fail(path, "truncated (the tree data ends early)");
  float value;
  std::memcpy(&value, bytes.data() + pos, sizeof(float));
  if (!std::isfinite(value)) fail(path, "corrupt (a node holds a non-finite occupancy value)");
  const auto children = static_cast<unsigned char>(bytes[pos + sizeof(float)]);
  pos += sizeof(float) + 1;
  std::size_t count = 1;
  for (int i = 0; i < 8; ++i) {
    if (((children >> i) & 1U) == 0) continue;
    if (depth + 1 > kTreeDepth) fail(path, "corrupt (tree data deeper than 16 levels)");
    count += countFullNodes(path, bytes, pos, depth + 1);
  }
  return count;
}

VoxelMap expandLeaves(const std::string& path, const octomap::OcTree& tree, double max_voxels) {
  VoxelMap map;
  map.resolution = tree.getResolution();
  map.source = path;
  double occupied_count = 0.0;
  double free_count = 0.0;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    const int depth = static_cast<int>(it.getDepth());
    const int span = 1 << (kTreeDepth - depth);  // leaf edge in finest voxels
    const bool occupied = tree.isNodeOccupied(*it);
    double& count = occupied ? occupied_count : free_count;
    count += static_cast<double>(span) * span * span;
    if (count > max_voxels) {
      fail(path, std::string("its ") + (occupied ? "occupied" : "free") + " leaves expand to more than " +
                     (max_voxels == kMaxOctomapVoxels ? std::string("2^25") : describe(max_voxels)) + " voxels of " +
                     describe(map.resolution) + " m");
    }
    // The key of the leaf's lower corner voxel; a coarse leaf covers span^3 finest voxels from there.
    const octomap::OcTreeKey key = it.getIndexKey();
    const Index3 base(static_cast<int>(key[0]) - kKeyOffset, static_cast<int>(key[1]) - kKeyOffset,
                      static_cast<int>(key[2]) - kKeyOffset);
    std::vector<Index3>& out = occupied ? map.occupied : map.known_free;
    for (int dz = 0; dz < span; ++dz)
      for (int dy = 0; dy < span; ++dy)
        for (int dx = 0; dx < span; ++dx) out.emplace_back(base + Index3(dx, dy, dz));
  }
  return map;
}

}  // namespace

VoxelMap loadOctomap(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) fail(path, "does not exist");
  if (std::filesystem::is_directory(status)) fail(path, "is a directory, not a file");
  // A device or a pipe (/dev/zero) would be read without end.
  if (!std::filesystem::is_regular_file(status)) fail(path, "is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot be opened for reading");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "could not be read");
  return parseOctomap(bytes, path);
}

VoxelMap parseOctomap(const std::string& bytes, const std::string& path, double max_voxels) {
  if (bytes.empty()) fail(path, "is empty");

  const std::size_t nl = bytes.find('\n');
  const std::string first_line = bytes.substr(0, nl == std::string::npos ? bytes.size() : nl);
  const bool binary = first_line.compare(0, std::strlen(kBinaryHeader), kBinaryHeader) == 0;
  const bool full = first_line.compare(0, std::strlen(kFullHeader), kFullHeader) == 0;
  if (!binary && !full) {
    fail(path, "is not an Octomap file (its first line is not '" + std::string(kBinaryHeader) + "' or '" +
                   kFullHeader + "'; the pre-2012 binary format is not supported)");
  }
  if (nl == std::string::npos) fail(path, "truncated header (no 'data' line)");
  const Header header = parseHeader(path, bytes, nl + 1);
  if (header.size == 0) fail(path, "holds an empty tree (no occupied voxel)");

  std::size_t pos = header.data_offset;
  const std::size_t nodes =
      binary ? countBinaryNodes(path, bytes, pos, 0) : countFullNodes(path, bytes, pos, 0);
  if (nodes != header.size) {
    fail(path, "corrupt (the header announces " + std::to_string(header.size) + " nodes, the data holds " +
                   std::to_string(nodes) + ")");
  }

  try {
    // The header is already parsed and checked (an OcTree), so the tree data goes straight to the OcTree readers
    // that AbstractOccupancyOcTree::readBinary (.bt) and AbstractOcTree::read (.ot, via createTree("OcTree"))
    // would call; this also keeps Octomap's debug chatter about the header off stderr.
    std::istringstream stream(bytes);
    stream.seekg(static_cast<std::streamoff>(header.data_offset));
    octomap::OcTree tree(header.resolution);
    if (binary) {
      tree.readBinaryData(stream);
    } else {
      tree.readData(stream);
    }
    if (stream.fail()) fail(path, "truncated (Octomap's reader ran past the end)");
    if (tree.size() != header.size) fail(path, "corrupt (Octomap read a different number of nodes)");
    VoxelMap map = expandLeaves(path, tree, max_voxels);
    if (map.occupied.empty()) fail(path, "holds no occupied voxel");
    return map;
  } catch (const InvalidInput&) {
    throw;
  } catch (const std::exception& e) {
    fail(path, std::string("could not be parsed: ") + e.what());
  }
}

void saveOctomap(const VoxelMap& map, const std::string& path) {
  require(std::isfinite(map.resolution) && map.resolution > 0.0, "map resolution", map.resolution,
          "must be a positive number of metres");
  octomap::OcTree tree(map.resolution);
  const auto toKey = [&](const Index3& v) {
    for (int a = 0; a < 3; ++a) {
      if (v[a] < -kKeyOffset || v[a] >= kKeyOffset) {
        throw InvalidInput("octomap file '" + path + "': voxel (" + std::to_string(v.x()) + ", " +
                           std::to_string(v.y()) + ", " + std::to_string(v.z()) +
                           ") lies outside the Octomap key range [-32768, 32767]");
      }
    }
    return octomap::OcTreeKey(static_cast<octomap::key_type>(v.x() + kKeyOffset),
                              static_cast<octomap::key_type>(v.y() + kKeyOffset),
                              static_cast<octomap::key_type>(v.z() + kKeyOffset));
  };
  // Free first, then occupied: a voxel listed in both ends with log-odds -0.4 + 0.85 > 0, i.e. occupied.
  for (const Index3& v : map.known_free) tree.updateNode(toKey(v), false, true);
  for (const Index3& v : map.occupied) tree.updateNode(toKey(v), true, true);
  tree.updateInnerOccupancy();
  tree.prune();

  // What AbstractOccupancyOcTree::writeBinary writes (maximum-likelihood values, pruned, its header), without its
  // debug output on stderr.
  tree.toMaxLikelihood();
  tree.prune();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw InvalidInput("octomap file '" + path + "': cannot be opened for writing");
  out << kBinaryHeader << "\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n";
  out << "id " << tree.getTreeType() << "\n";
  out << "size " << tree.size() << "\n";
  out.precision(17);
  out << "res " << tree.getResolution() << "\n";
  out << "data\n";
  tree.writeBinaryData(out);
  out.close();
  if (out.fail()) throw InvalidInput("octomap file '" + path + "': writing failed");
}

}  // namespace arena
