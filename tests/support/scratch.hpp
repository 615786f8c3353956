// Scratch paths for tests. ctest runs every test case as its own process and in parallel (-j), so a
// fixed name under /tmp is shared between concurrently running cases (and between the Release and the
// sanitizer builds): every path here carries the process id. The directory and everything in it are
// removed when the test process exits, so a suite run leaves nothing behind in /tmp.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>

namespace arena::test {

/// `<tmp>/arena_test_<pid>`, private to this test process; removed, with its contents, at exit.
inline const std::filesystem::path& scratchDirectory() {
  struct Directory {
    std::filesystem::path path =
        std::filesystem::temp_directory_path() / ("arena_test_" + std::to_string(::getpid()));
    ~Directory() {
      std::error_code ignored;  // nothing to report at exit; a leftover directory is harmless
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Directory directory;
  return directory.path;
}

/// A path `<tmp>/arena_test_<pid>/<name>` private to this test process; its directory exists.
inline std::string scratchPath(const std::string& name) {
  std::filesystem::create_directories(scratchDirectory());
  return (scratchDirectory() / name).string();
}

}  // namespace arena::test
