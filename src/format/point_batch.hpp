#pragma once
// What the point cloud readers share: byte order, the batch handed to the sink, and the checks every point passes.

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "arena/format/point_cloud.hpp"

namespace arena::pointcloud::detail {

template <typename T>
T loadLittle(const unsigned char* p) {
  T value;
  std::memcpy(&value, p, sizeof(T));  // this library targets little-endian machines (x86-64, AArch64)
  return value;
}

template <typename T>
T loadBig(const unsigned char* p) {
  unsigned char bytes[sizeof(T)];
  for (std::size_t i = 0; i < sizeof(T); ++i) bytes[i] = p[sizeof(T) - 1 - i];
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

/// A numeric scalar type of PLY or PCD.
enum class Scalar : std::uint8_t { int8, uint8, int16, uint16, int32, uint32, int64, uint64, float32, float64 };
std::size_t scalarSize(Scalar type);
/// The value at `p` as a double.
double loadScalar(Scalar type, const unsigned char* p, bool big_endian);

/// Collects points and hands them to the sink kBatchSize at a time; counts them into `info.points`.
class PointBatch {
 public:
  PointBatch(const PointSink& sink, CloudInfo& info) : sink_(sink), info_(info) {}
  /// False when a coordinate is NaN or infinite (the caller names the byte or line).
  bool add(const Point& p) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) return false;
    points_.push_back(p);
    if (points_.size() == kBatchSize) flush();
    return true;
  }
  void flush() {
    if (points_.empty()) return;
    sink_(points_.data(), points_.size());
    info_.points += points_.size();
    points_.clear();
  }

 private:
  const PointSink& sink_;
  CloudInfo& info_;
  std::vector<Point> points_;
};

/// "(x, y, z)" of a point for messages.
std::string describePoint(const Point& p);

}  // namespace arena::pointcloud::detail
