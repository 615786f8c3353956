#pragma once
/// @file Point clouds read as a stream: LAS 1.2-1.4 (ASPRS "LAS Specification" 1.4 R15), PLY (ascii, binary
/// little and big endian), PCD (PCL's format v0.7: ascii, binary, binary_compressed) and XYZ/CSV text.
///
/// Every reader goes through the file once with a fixed buffer and hands the points to a sink in batches of at
/// most kBatchSize; nothing proportional to the point count is held, except for PCD binary_compressed, whose
/// fields are stored one after another and must be decompressed whole (bounded: see readPcd).
///
/// Bad input (truncated or corrupt files, counts in a header that the file cannot hold, NaN or infinite
/// coordinates, an empty cloud, a compressed LAZ file) throws InvalidInput with one line naming the file and the
/// byte offset (binary data) or the line (text). Points already handed to the sink before the error stay with the
/// caller, which must discard them: a partial cloud is never a result.

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace arena::pointcloud {

enum class Format { las, ply, pcd, xyz };
/// "las", "ply", "pcd", "xyz".
std::string formatName(Format format);

/// One point in the file's own coordinates (LAS: scale and offset applied).
struct Point {
  double x = 0.0, y = 0.0, z = 0.0;
  std::uint8_t classification = 0;     ///< LAS class (0 "created, never classified" when the file has none)
  std::uint8_t return_number = 0;      ///< LAS return number, 0 when the file has none
  std::uint8_t number_of_returns = 0;  ///< LAS number of returns, 0 when the file has none
};

/// What a file says about its cloud, filled while it is read.
struct CloudInfo {
  std::string path;
  Format format = Format::xyz;
  std::string version;  ///< "1.2" (LAS), "ascii" / "binary_little_endian" / "binary_big_endian" (PLY),
                        ///< "ascii" / "binary" / "binary_compressed" (PCD), "text" (XYZ)
  int las_point_format = -1;          ///< 0..10 for LAS
  std::uint64_t declared_points = 0;  ///< the header's count (XYZ: the points read)
  std::uint64_t points = 0;           ///< points handed to the sink
  std::uint64_t skipped = 0;          ///< organised PCD points without a return (NaN x, y, z)
  bool has_classification = false;    ///< LAS
  std::string crs_wkt;                ///< OGC WKT of the coordinate reference system, when the file declares it
  std::optional<int> epsg;            ///< EPSG code from GeoTIFF keys (LAS GeoKeyDirectoryTag)
  /// The sensor's position in the cloud's frame (PCD VIEWPOINT: its translation, the points unchanged).
  std::optional<std::array<double, 3>> sensor_origin;
  /// The bounds the header declares (LAS), [min x, min y, min z, max x, max y, max z].
  std::optional<std::array<double, 6>> declared_bounds;
};

inline constexpr std::size_t kBatchSize = 65536;
/// Receives consecutive points; `count` is at least 1 and at most kBatchSize.
using PointSink = std::function<void(const Point* points, std::size_t count)>;

/// The format of the file at `path`, from its first bytes ("LASF", "ply", a PCD header keyword), else from its
/// extension (.xyz, .csv, .txt, .asc, .pts: text). A LAZ file (.laz, or a LAS header whose point format has the
/// compression bit) throws InvalidInput saying how to decompress it; anything else unknown throws too.
Format detectFormat(const std::string& path);

/// Reads the file in the format detectFormat finds.
CloudInfo readPointCloud(const std::string& path, const PointSink& sink);

/// LAS 1.2, 1.3, 1.4, point formats 0-10. Checked before any point is read: the signature, the version, the
/// header size against the version's, the point data record length against the format's (the difference is
/// extra bytes per point, skipped), the VLRs inside the header-to-points gap, the offset to the point data, the
/// point count (1.4's 64-bit count, agreeing with the legacy one when that is non-zero) against the file size;
/// EVLRs (1.4) after the points are read for a CRS. Classification and return numbers are kept.
CloudInfo readLas(const std::string& path, const PointSink& sink);

/// PLY: the `vertex` element's x, y, z of any numeric type (char .. double, int8 .. float64); other properties
/// and elements are skipped (lists included). Binary files must hold the declared vertices.
CloudInfo readPly(const std::string& path, const PointSink& sink);

/// PCD v0.5-0.7: FIELDS x y z of any SIZE/TYPE (I 1/2/4/8, U 1/2/4/8, F 4/8), other fields skipped; POINTS
/// (or WIDTH x HEIGHT); VIEWPOINT kept as the sensor origin. binary_compressed: LZF, decompressed into a buffer
/// of exactly the declared size, which must be POINTS times the record size and at most what the compressed
/// size can expand to (LZF's largest ratio) and 4 GiB.
CloudInfo readPcd(const std::string& path, const PointSink& sink);

/// Text: one point per line, x y z first, separated by spaces, tabs, commas or semicolons, further columns
/// ignored; blank lines and lines starting with '#' or '//' skipped; the first other line may be a header (it
/// does not start with a number).
CloudInfo readXyz(const std::string& path, const PointSink& sink);

/// LZF decompression (liblzf's format, as PCL's binary_compressed uses): exactly `output_size` bytes from
/// `input`; throws InvalidInput (naming `what`) when the stream is corrupt, ends early, or does not fill the
/// output exactly.
std::vector<unsigned char> lzfDecompress(const unsigned char* input, std::size_t input_size, std::size_t output_size,
                                         const std::string& what);

}  // namespace arena::pointcloud

namespace arena::pointcloud {

/// Writes a LAS 1.2 file of point format 0 (x, y, z, return numbers, classification) as points arrive; close()
/// writes the header's count, returns and bounds. Coordinates are stored as round((v - offset) / scale) and must
/// fit a 32-bit integer (InvalidInput otherwise, naming the point).
class LasWriter {
 public:
  LasWriter(const std::string& path, const std::array<double, 3>& scale, const std::array<double, 3>& offset);
  ~LasWriter();
  LasWriter(const LasWriter&) = delete;
  LasWriter& operator=(const LasWriter&) = delete;
  void add(const Point& p);
  /// Finishes the file (also done by the destructor, which swallows errors).
  void close();
  std::uint64_t count() const { return count_; }

 private:
  std::string path_;
  std::array<double, 3> scale_, offset_;
  std::FILE* file_ = nullptr;
  std::vector<unsigned char> buffer_;
  std::uint64_t count_ = 0;
  std::array<std::uint64_t, 5> by_return_{};
  std::array<double, 3> lo_{}, hi_{};
};

}  // namespace arena::pointcloud
