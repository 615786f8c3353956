// LAS 1.2, point format 0, written as a stream (the reader's tests and benchmarks, the example clouds).
#include <cmath>
#include <cstring>
#include <limits>

#include "arena/core/error.hpp"
#include "arena/format/point_cloud.hpp"

namespace arena::pointcloud {

namespace {
constexpr std::size_t kHeaderBytes = 227;
constexpr std::size_t kRecordBytes = 20;

template <typename T>
void put(unsigned char* p, T value) {
  std::memcpy(p, &value, sizeof(T));
}
}  // namespace

LasWriter::LasWriter(const std::string& path, const std::array<double, 3>& scale, const std::array<double, 3>& offset)
    : path_(path), scale_(scale), offset_(offset) {
  for (int a = 0; a < 3; ++a) {
    require(std::isfinite(scale[a]) && scale[a] > 0, "LAS scale", scale[a], "must be a positive number");
    require(std::isfinite(offset[a]), "LAS offset", offset[a], "must be finite");
  }
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw InvalidInput("las file '" + path + "': cannot be opened for writing");
  const std::vector<unsigned char> header(kHeaderBytes, 0);
  std::fwrite(header.data(), 1, header.size(), file_);  // the real header at close()
  buffer_.reserve(kRecordBytes * 65536);
  lo_.fill(std::numeric_limits<double>::infinity());
  hi_.fill(-std::numeric_limits<double>::infinity());
}

LasWriter::~LasWriter() {
  try {
    close();
  } catch (const std::exception&) {
  }
}

void LasWriter::add(const Point& p) {
  unsigned char record[kRecordBytes] = {};
  const double v[3] = {p.x, p.y, p.z};
  for (int a = 0; a < 3; ++a) {
    const double stored = std::round((v[a] - offset_[a]) / scale_[a]);
    if (!(std::abs(stored) <= 2147483647.0)) {
      throw InvalidInput("las file '" + path_ + "': point " + std::to_string(count_) + " coordinate " + describe(v[a]) +
                         " does not fit LAS's 32-bit integers at this scale and offset");
    }
    put<std::int32_t>(record + 4 * a, static_cast<std::int32_t>(stored));
    const double actual = stored * scale_[a] + offset_[a];
    lo_[a] = std::min(lo_[a], actual);
    hi_[a] = std::max(hi_[a], actual);
  }
  const unsigned ret = std::min<unsigned>(p.return_number, 7), returns = std::min<unsigned>(p.number_of_returns, 7);
  record[14] = static_cast<unsigned char>(ret | (returns << 3));
  record[15] = static_cast<unsigned char>(p.classification & 0x1FU);
  if (ret >= 1 && ret <= 5) ++by_return_[ret - 1];
  buffer_.insert(buffer_.end(), record, record + kRecordBytes);
  ++count_;
  if (buffer_.size() >= kRecordBytes * 65536) {
    std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
    buffer_.clear();
  }
}

void LasWriter::close() {
  if (file_ == nullptr) return;
  std::fwrite(buffer_.data(), 1, buffer_.size(), file_);
  buffer_.clear();
  unsigned char h[kHeaderBytes] = {};
  std::memcpy(h, "LASF", 4);
  h[24] = 1;
  h[25] = 2;
  std::memcpy(h + 26, "arena", 5);
  std::memcpy(h + 58, "arena LasWriter", 15);
  put<std::uint16_t>(h + 94, kHeaderBytes);
  put<std::uint32_t>(h + 96, kHeaderBytes);
  put<std::uint32_t>(h + 100, 0);
  h[104] = 0;
  put<std::uint16_t>(h + 105, kRecordBytes);
  if (count_ > 0xFFFFFFFFULL) throw InvalidInput("las file '" + path_ + "': more than 2^32 - 1 points for LAS 1.2");
  put<std::uint32_t>(h + 107, static_cast<std::uint32_t>(count_));
  for (int r = 0; r < 5; ++r) put<std::uint32_t>(h + 111 + 4 * r, static_cast<std::uint32_t>(by_return_[r]));
  for (int a = 0; a < 3; ++a) {
    put<double>(h + 131 + 8 * a, scale_[a]);
    put<double>(h + 155 + 8 * a, offset_[a]);
    put<double>(h + 179 + 16 * a, count_ ? hi_[a] : 0.0);
    put<double>(h + 187 + 16 * a, count_ ? lo_[a] : 0.0);
  }
  std::fseek(file_, 0, SEEK_SET);
  std::fwrite(h, 1, kHeaderBytes, file_);
  const bool failed = std::ferror(file_) != 0;
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (failed || !closed) throw InvalidInput("las file '" + path_ + "': writing failed");
}

}  // namespace arena::pointcloud
