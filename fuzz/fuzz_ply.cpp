// libFuzzer harness: a PLY file (ascii, binary little and big endian) as `arena map import` reads one
// (include/arena/format/point_cloud.hpp): the reader either hands over finite points, as many as it reports,
// or throws InvalidInput.

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "arena/format/point_cloud.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string bytes;
  if (!arena::fuzz::input(data, size, 1 << 18, bytes)) return -1;
  const std::string path = arena::fuzz::writeScratch("cloud.ply", bytes);
  arena::fuzz::expectInvalidInputOnly([&] {
    std::uint64_t received = 0;
    const arena::pointcloud::CloudInfo info =
        arena::pointcloud::readPly(path, [&](const arena::pointcloud::Point* points, std::size_t count) {
          for (std::size_t i = 0; i < count; ++i) {
            if (!std::isfinite(points[i].x) || !std::isfinite(points[i].y) || !std::isfinite(points[i].z)) {
              std::fprintf(stderr, "a non-finite point was handed over\n");
              std::abort();
            }
          }
          received += count;
        });
    if (received != info.points || received == 0) {
      std::fprintf(stderr, "%llu points handed over, %llu reported\n", static_cast<unsigned long long>(received),
                   static_cast<unsigned long long>(info.points));
      std::abort();
    }
  });
  return 0;
}
