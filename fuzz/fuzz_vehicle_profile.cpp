// libFuzzer harness: a vehicle profile (YAML, include/arena/io/vehicle_profile_io.hpp) as `arena` reads one,
// its power evaluated along the axes, and the profile written back, which must read again.

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "arena/io/vehicle_profile_io.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text;
  if (!arena::fuzz::input(data, size, 1 << 16, text)) return -1;
  arena::fuzz::expectInvalidInputOnly([&] {
    const arena::VehicleProfile profile = arena::parseVehicleProfile(text, "profile.yaml");
    for (int axis = 0; axis < 6; ++axis) {
      arena::Vec3 direction = arena::Vec3::Zero();
      direction[axis / 2] = axis % 2 ? -1.0 : 1.0;
      for (const double speed : {profile.cruise_speed, profile.max_speed}) {
        const double power = profile.power(direction, speed);
        if (!std::isfinite(power)) {
          std::fprintf(stderr, "an accepted profile gives a power of %g W\n", power);
          std::abort();
        }
      }
    }
    const std::string written = arena::vehicleProfileYaml(profile);
    try {
      arena::parseVehicleProfile(written, "written profile");
    } catch (const arena::InvalidInput& e) {
      std::fprintf(stderr, "the written profile does not read back: %s\n%s", e.what(), written.c_str());
      std::abort();
    }
  });
  return 0;
}
