// Determinism across processes: the running test run again, alone, in a fresh process of the same test
// executable (another address-space layout, a heap in another state, every static initialised anew), which
// reports what it computed to this one. Two calls in one process share all of that and prove less.
//
//   const std::string here = dumpOf(compute());
//   if (arena::test::reportToParent(here)) return;  // in the other process: report and stop
//   EXPECT_EQ(arena::test::sameTestInAnotherProcess(), here);
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "arena/core/geometry.hpp"

#include "support/scratch.hpp"

namespace arena::test {

/// Names the file the test run in the other process writes its report to.
inline constexpr const char* kReportVariable = "ARENA_TEST_REPORT_TO";

/// In the other process: writes `report` to the file the parent named and returns true (the test then stops).
/// In the parent: returns false.
inline bool reportToParent(const std::string& report) {
  const char* path = std::getenv(kReportVariable);
  if (path == nullptr || *path == '\0') return false;
  std::ofstream(path, std::ios::binary) << report;
  return true;
}

/// Runs the current test alone in a fresh process of this executable and returns what it reported; a failed
/// run, or one that reported nothing, adds a failure and returns "".
inline std::string sameTestInAnotherProcess() {
  namespace fs = std::filesystem;
  const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::string name = std::string(info->test_suite_name()) + "." + info->name();
  std::string file = name;
  for (char& c : file)
    if (c == '/' || c == '.') c = '_';
  const std::string report = scratchPath("other_process_" + file + ".txt");
  const std::string log = report + ".log";
  fs::remove(report);
  const std::string executable = fs::read_symlink("/proc/self/exe").string();
  // Without this run's sharding, repetition and report file, which would drop the test or overwrite the file.
  const std::string command = "env -u GTEST_SHARD_INDEX -u GTEST_TOTAL_SHARDS -u GTEST_SHARD_STATUS_FILE "
                              "-u GTEST_REPEAT -u GTEST_OUTPUT " + std::string(kReportVariable) + "='" + report +
                              "' '" + executable + "' --gtest_filter='" + name + "' > '" + log + "' 2>&1";
  const int code = std::system(command.c_str());
  std::ifstream log_in(log);
  const std::string output((std::istreambuf_iterator<char>(log_in)), std::istreambuf_iterator<char>());
  std::ifstream in(report, std::ios::binary);
  if (code != 0 || !in) {
    ADD_FAILURE() << "the run in another process failed (" << command << "):\n" << output;
    return "";
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  fs::remove(report);
  fs::remove(log);
  return text;
}

/// Doubles written exactly (hexadecimal floating point), for reports compared byte for byte.
inline std::string exactly(double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", value);
  return buffer;
}

inline std::string exactly(const std::vector<Vec3>& points) {
  std::string text;
  for (const Vec3& p : points) text += exactly(p.x()) + " " + exactly(p.y()) + " " + exactly(p.z()) + "\n";
  return text;
}

inline std::string exactly(const std::vector<double>& values) {
  std::string text;
  for (double v : values) text += exactly(v) + "\n";
  return text;
}

}  // namespace arena::test
