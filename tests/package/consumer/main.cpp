// A downstream project using the installed arena package: builds the paper's power model from the
// LineDrone's axis powers and prints the power it predicts for a forward flight; then finds the installed data
// (a vehicle profile by name, the report's page template) under the install prefix given as argv[1].
#include <cstdio>
#include <string>

#include <arena/io/report.hpp>
#include <arena/io/vehicle_profile_io.hpp>
#include <arena/power/quadric_power_model.hpp>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const std::string prefix = argv[1];
  arena::AxisPowers powers{3102, 3102, 3102, 3102, 3475, 3080};
  const auto model = arena::QuadricPowerModel::fromAxisPowers(powers);
  const double forward = model.power(arena::Vec3(1, 0, 0));
  std::printf("forward power %.3f W\n", forward);
  if (!(forward > 3101.999 && forward < 3102.001)) return 1;

  const auto dirs = arena::vehicleProfileDirectories();
  if (dirs.empty() || dirs.front() != prefix + "/share/arena/vehicles") {
    std::printf("vehicle profiles looked up in %s, not under the prefix\n", dirs.empty() ? "nothing" : dirs.front().c_str());
    return 1;
  }
  const arena::VehicleProfile quad = arena::loadVehicleProfile("quad2650g");
  std::printf("vehicle %s: v_max %.2f m/s\n", quad.name.c_str(), quad.max_speed);
  if (quad.name != "quad2650g") return 1;
  const std::string web = arena::findReportWebDir();
  std::printf("report template in %s\n", web.c_str());
  return web == prefix + "/share/arena/web" ? 0 : 1;
}
