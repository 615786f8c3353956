#pragma once
// A file read once from start to end through a fixed buffer, with the byte offset and the line number at hand
// for the messages of the point cloud readers (format/point_cloud.hpp).

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

namespace arena::pointcloud::detail {

class FileStream {
 public:
  /// Opens `path`; `kind` ("las", "ply", ...) starts every message: "las file 'a.las': ...".
  FileStream(const std::string& path, const std::string& kind);
  ~FileStream();
  FileStream(const FileStream&) = delete;
  FileStream& operator=(const FileStream&) = delete;

  const std::string& path() const { return path_; }
  std::uint64_t size() const { return size_; }
  /// Offset of the next byte to be read.
  std::uint64_t offset() const { return file_offset_ - (end_ - begin_); }
  std::uint64_t remaining() const { return size_ - offset(); }
  /// The line number of the last line readLine returned (1 for the first).
  std::uint64_t line() const { return line_; }

  /// The next `n` bytes, consumed; throws "truncated at byte <offset>: <what> needs n bytes, k remain".
  const unsigned char* read(std::size_t n, const char* what);
  /// Moves to `offset` (forwards or backwards); throws when it is past the end.
  void seek(std::uint64_t offset, const char* what);
  void skip(std::uint64_t n, const char* what) { seek(offset() + n, what); }
  /// The next line without its "\n" or "\r\n"; false at the end of the file. Throws for a line over 1 MiB.
  bool readLine(std::string& line);

  [[noreturn]] void fail(const std::string& why) const;
  [[noreturn]] void failAtByte(std::uint64_t offset, const std::string& why) const;
  [[noreturn]] void failAtLine(const std::string& why) const;

 private:
  /// Makes `n` bytes available from begin_ (n at most the buffer's capacity, grown when needed); false at the end.
  bool fill(std::size_t n);

  std::string path_;
  std::string kind_;
  std::FILE* file_ = nullptr;
  std::uint64_t size_ = 0;
  std::uint64_t file_offset_ = 0;  ///< offset of buffer_[end_]
  std::vector<unsigned char> buffer_;
  std::size_t begin_ = 0, end_ = 0;
  std::uint64_t line_ = 0;
};

}  // namespace arena::pointcloud::detail
