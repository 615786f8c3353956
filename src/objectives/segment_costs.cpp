// Compiled with -ffp-contract=off -fno-math-errno -fno-trapping-math (CMakeLists.txt): no fused multiply-adds,
// so that the AVX2 clone rounds exactly as the scalar functions it replaces, and square roots and divisions
// that may be computed for every lane, so that the loop vectorises (errno and the floating-point exception
// flags are all these flags give up; no value changes).
#include "objectives/segment_costs.hpp"

#include <cmath>

#include "arena/trajectory/time_parametrisation.hpp"
#include "core/target_clones.hpp"

namespace arena::detail {

// Cloned per instruction set (ARENA_TARGET_CLONES; the vector builds take four segments at a time: the two
// square roots and two divisions per segment dominate the loop).
ARENA_TARGET_CLONES
void quadricSegmentCosts(const Vec3* positions, const double* speeds, int N, double floor_speed,
                         const QuadricPowerModel& model, double* durations, double* energies) {
  const auto& c = model.coefficients();
  const double zero_length_power = model.power(Vec3::UnitX(), 0.0);
  for (int i = 0; i + 1 < N; ++i) {
    const double dx = positions[i + 1].x() - positions[i].x(), dy = positions[i + 1].y() - positions[i].y(),
                 dz = positions[i + 1].z() - positions[i].z();
    const double length = std::sqrt(dx * dx + dy * dy + dz * dz);  // Vec3::norm()
    const double mean_speed = 0.5 * (speeds[i] + speeds[i + 1]);
    const double dt = length / (mean_speed < floor_speed ? floor_speed : mean_speed);  // segmentDuration
    // QuadricPowerModel::power(chord, length), computed for every segment and selected, without a branch.
    const double A = c[0] * dx * dx + c[1] * dy * dy + c[2] * dz * dz, B = c[3] * dx + c[4] * dy + c[5] * dz;
    const double along = 2.0 * length / (-B + std::sqrt(B * B - 4.0 * A));
    durations[i] = dt;
    energies[i] = (length > 0.0 ? along : zero_length_power) * dt;
  }
}

}  // namespace arena::detail
