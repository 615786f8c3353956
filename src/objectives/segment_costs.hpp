#pragma once
// Internal to the evaluator: the per-segment terms of eq. time_cost and eq. energy_cost.

#include "arena/core/geometry.hpp"
#include "arena/power/quadric_power_model.hpp"

namespace arena::detail {

/// For each of the N - 1 chords between consecutive samples: its duration by the one time rule
/// (segmentDuration) and its energy, QuadricPowerModel::power along the chord times that duration. Equal, bit
/// for bit, to those functions called segment by segment (segment_costs.cpp says how).
void quadricSegmentCosts(const Vec3* positions, const double* speeds, int N, double floor_speed,
                         const QuadricPowerModel& model, double* durations, double* energies);

}  // namespace arena::detail
