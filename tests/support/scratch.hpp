// Scratch paths for tests. ctest runs every test case as its own process and in parallel (-j), so a
// fixed name under /tmp is shared between concurrently running cases (and between the Release and the
// sanitizer builds): every path here carries the process id.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

namespace arena::test {

/// A path `<tmp>/arena_test_<pid>/<name>` private to this test process; its directory exists.
inline std::string scratchPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("arena_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

}  // namespace arena::test
