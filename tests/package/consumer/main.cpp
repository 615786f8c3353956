// A downstream project using the installed arena package: builds the paper's power model from the
// LineDrone's axis powers and prints the power it predicts for a forward flight.
#include <cstdio>

#include <arena/power/quadric_power_model.hpp>

int main() {
  arena::AxisPowers powers{3102, 3102, 3102, 3102, 3475, 3080};
  const auto model = arena::QuadricPowerModel::fromAxisPowers(powers);
  const double forward = model.power(arena::Vec3(1, 0, 0));
  std::printf("forward power %.3f W\n", forward);
  return (forward > 3101.999 && forward < 3102.001) ? 0 : 1;
}
