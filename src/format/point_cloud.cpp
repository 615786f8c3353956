#include "arena/format/point_cloud.hpp"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>

#include "arena/core/error.hpp"
#include "format/point_batch.hpp"

namespace arena::pointcloud {

std::string formatName(Format format) {
  switch (format) {
    case Format::las: return "las";
    case Format::ply: return "ply";
    case Format::pcd: return "pcd";
    case Format::xyz: return "xyz";
  }
  return "?";
}

namespace detail {

std::size_t scalarSize(Scalar type) {
  switch (type) {
    case Scalar::int8:
    case Scalar::uint8: return 1;
    case Scalar::int16:
    case Scalar::uint16: return 2;
    case Scalar::int32:
    case Scalar::uint32:
    case Scalar::float32: return 4;
    case Scalar::int64:
    case Scalar::uint64:
    case Scalar::float64: return 8;
  }
  return 0;
}

double loadScalar(Scalar type, const unsigned char* p, bool big) {
  switch (type) {
    case Scalar::int8: return static_cast<double>(static_cast<std::int8_t>(p[0]));
    case Scalar::uint8: return static_cast<double>(p[0]);
    case Scalar::int16: return big ? loadBig<std::int16_t>(p) : loadLittle<std::int16_t>(p);
    case Scalar::uint16: return big ? loadBig<std::uint16_t>(p) : loadLittle<std::uint16_t>(p);
    case Scalar::int32: return big ? loadBig<std::int32_t>(p) : loadLittle<std::int32_t>(p);
    case Scalar::uint32: return big ? loadBig<std::uint32_t>(p) : loadLittle<std::uint32_t>(p);
    case Scalar::int64: return static_cast<double>(big ? loadBig<std::int64_t>(p) : loadLittle<std::int64_t>(p));
    case Scalar::uint64: return static_cast<double>(big ? loadBig<std::uint64_t>(p) : loadLittle<std::uint64_t>(p));
    case Scalar::float32: return big ? loadBig<float>(p) : loadLittle<float>(p);
    case Scalar::float64: return big ? loadBig<double>(p) : loadLittle<double>(p);
  }
  return 0.0;
}

std::string describePoint(const Point& p) {
  return "(" + describe(p.x) + ", " + describe(p.y) + ", " + describe(p.z) + ")";
}

}  // namespace detail

std::vector<unsigned char> lzfDecompress(const unsigned char* input, std::size_t input_size, std::size_t output_size,
                                         const std::string& what) {
  const auto fail = [&](std::size_t at, const std::string& why) {
    throw InvalidInput(what + ": corrupt LZF data at compressed byte " + std::to_string(at) + ": " + why);
  };
  std::vector<unsigned char> out(output_size);
  std::size_t ip = 0, op = 0;
  while (ip < input_size) {
    const std::size_t at = ip;
    const unsigned ctrl = input[ip++];
    if (ctrl < 32) {  // a literal run of ctrl + 1 bytes
      const std::size_t len = ctrl + 1;
      if (len > input_size - ip) fail(at, "a literal run of " + std::to_string(len) + " bytes passes the end of the input");
      if (len > output_size - op) fail(at, "the output would exceed the declared " + std::to_string(output_size) + " bytes");
      std::copy(input + ip, input + ip + len, out.begin() + static_cast<std::ptrdiff_t>(op));
      ip += len;
      op += len;
    } else {  // a back reference: length (ctrl >> 5) + 2, 7 meaning one more length byte; distance 13 bits + 1
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= input_size) fail(at, "a back reference ends early");
        len += input[ip++];
      }
      if (ip >= input_size) fail(at, "a back reference ends early");
      const std::size_t distance = ((ctrl & 0x1fU) << 8) + input[ip++] + 1;
      len += 2;
      if (distance > op) fail(at, "a back reference points before the start of the output");
      if (len > output_size - op) fail(at, "the output would exceed the declared " + std::to_string(output_size) + " bytes");
      for (std::size_t i = 0; i < len; ++i, ++op) out[op] = out[op - distance];  // may overlap: byte by byte
    }
  }
  if (op != output_size) {
    throw InvalidInput(what + ": LZF data decompress to " + std::to_string(op) + " bytes, the header declares " +
                       std::to_string(output_size));
  }
  return out;
}

namespace {

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

[[noreturn]] void refuseLaz(const std::string& path) {
  throw InvalidInput("point cloud file '" + path +
                     "': is LAZ (compressed LAS), which arena does not read; decompress it to LAS first, e.g. "
                     "`laszip -i in.laz -o out.las` (LAStools / laszip) or `pdal translate in.laz out.las`");
}

}  // namespace

Format detectFormat(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InvalidInput("point cloud file '" + path + "': does not exist");
  if (std::filesystem::is_directory(status)) {
    throw InvalidInput("point cloud file '" + path + "': is a directory, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InvalidInput("point cloud file '" + path + "': cannot be opened for reading");
  std::string head(4096, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  const std::string ext = lowerExtension(path);
  if (ext == ".laz") refuseLaz(path);
  if (head.compare(0, 4, "LASF") == 0) {
    // Point format byte 104: LAZ sets bit 7 (and 6) on the LAS header it keeps.
    if (head.size() > 104 && (static_cast<unsigned char>(head[104]) & 0xC0U) != 0) refuseLaz(path);
    return Format::las;
  }
  if (head.compare(0, 4, "ply\n") == 0 || head.compare(0, 5, "ply\r\n") == 0) return Format::ply;
  // PCD: comment lines, then a keyword line.
  std::size_t pos = 0;
  while (pos < head.size()) {
    const std::size_t nl = head.find('\n', pos);
    const std::string line = head.substr(pos, nl == std::string::npos ? std::string::npos : nl - pos);
    if (!line.empty() && line[0] == '#') {
      if (nl == std::string::npos) break;
      pos = nl + 1;
      continue;
    }
    if (line.compare(0, 8, "VERSION ") == 0 || line.compare(0, 7, "FIELDS ") == 0) return Format::pcd;
    break;
  }
  if (ext == ".pcd") return Format::pcd;
  if (ext == ".las") return Format::las;  // its reader names what is wrong with the signature
  if (ext == ".ply") return Format::ply;
  if (ext == ".xyz" || ext == ".csv" || ext == ".txt" || ext == ".asc" || ext == ".pts") return Format::xyz;
  throw InvalidInput("point cloud file '" + path +
                     "': not LAS, PLY or PCD (by its first bytes), and its extension '" + ext +
                     "' is none of the text formats' (.xyz, .csv, .txt, .asc, .pts)");
}

CloudInfo readPointCloud(const std::string& path, const PointSink& sink) {
  switch (detectFormat(path)) {
    case Format::las: return readLas(path, sink);
    case Format::ply: return readPly(path, sink);
    case Format::pcd: return readPcd(path, sink);
    case Format::xyz: return readXyz(path, sink);
  }
  throw InvalidInput("point cloud file '" + path + "': unknown format");
}

}  // namespace arena::pointcloud
