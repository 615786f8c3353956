#include "format/file_stream.hpp"

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "arena/core/error.hpp"

namespace arena::pointcloud::detail {

namespace {
constexpr std::size_t kBufferBytes = std::size_t{1} << 20;
constexpr std::size_t kMaxLineBytes = std::size_t{1} << 20;
}  // namespace

FileStream::FileStream(const std::string& path, const std::string& kind) : path_(path), kind_(kind) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) fail("does not exist");
  if (std::filesystem::is_directory(status)) fail("is a directory, not a file");
  file_ = std::fopen(path.c_str(), "rb");
  if (file_ == nullptr) fail("cannot be opened for reading");
  const auto bytes = std::filesystem::file_size(path, ec);
  if (ec) fail("has no size (not a regular file?)");
  size_ = bytes;
  buffer_.resize(static_cast<std::size_t>(std::min<std::uint64_t>(kBufferBytes, std::max<std::uint64_t>(bytes, 1))));
}

FileStream::~FileStream() {
  if (file_ != nullptr) std::fclose(file_);
}

bool FileStream::fill(std::size_t n) {
  if (end_ - begin_ >= n) return true;
  if (n > remaining()) return false;
  if (n > buffer_.size()) buffer_.resize(n);  // bounded by the file's size (checked above)
  // Keep the unread bytes, at the front.
  std::memmove(buffer_.data(), buffer_.data() + begin_, end_ - begin_);
  end_ -= begin_;
  begin_ = 0;
  while (end_ < n) {
    const std::size_t want = buffer_.size() - end_;
    const std::size_t got = std::fread(buffer_.data() + end_, 1, want, file_);
    if (got == 0) {
      if (std::ferror(file_)) fail("could not be read at byte " + std::to_string(file_offset_));
      return false;  // shorter than its size said (the file shrank while read)
    }
    end_ += got;
    file_offset_ += got;
  }
  return true;
}

const unsigned char* FileStream::read(std::size_t n, const char* what) {
  if (!fill(n)) {
    failAtByte(offset(), std::string("truncated: ") + what + " needs " + std::to_string(n) + " bytes, " +
                             std::to_string(remaining()) + " remain");
  }
  const unsigned char* p = buffer_.data() + begin_;
  begin_ += n;
  return p;
}

void FileStream::seek(std::uint64_t target, const char* what) {
  if (target > size_) {
    failAtByte(offset(), std::string("truncated: ") + what + " at byte " + std::to_string(target) +
                             " lies past the end of the file (" + std::to_string(size_) + " bytes)");
  }
  const std::uint64_t buffer_start = file_offset_ - end_;
  if (target >= buffer_start && target <= file_offset_) {
    begin_ = static_cast<std::size_t>(target - buffer_start);
    return;
  }
  if (std::fseek(file_, static_cast<long>(target), SEEK_SET) != 0) fail("cannot seek to byte " + std::to_string(target));
  file_offset_ = target;
  begin_ = end_ = 0;
}

bool FileStream::readLine(std::string& line) {
  line.clear();
  if (remaining() == 0) return false;
  ++line_;
  while (true) {
    if (begin_ == end_ && !fill(1)) return true;  // last line without '\n'
    const unsigned char* start = buffer_.data() + begin_;
    const auto* nl = static_cast<const unsigned char*>(std::memchr(start, '\n', end_ - begin_));
    const std::size_t take = nl != nullptr ? static_cast<std::size_t>(nl - start) : end_ - begin_;
    if (line.size() + take > kMaxLineBytes) failAtLine("longer than " + std::to_string(kMaxLineBytes) + " bytes");
    line.append(reinterpret_cast<const char*>(start), take);
    begin_ += take;
    if (nl != nullptr) {
      ++begin_;
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return true;
    }
  }
}

void FileStream::fail(const std::string& why) const {
  throw InvalidInput(kind_ + " file '" + path_ + "': " + why);
}

void FileStream::failAtByte(std::uint64_t at, const std::string& why) const {
  fail("byte " + std::to_string(at) + ": " + why);
}

void FileStream::failAtLine(const std::string& why) const { fail("line " + std::to_string(line_) + ": " + why); }

}  // namespace arena::pointcloud::detail
