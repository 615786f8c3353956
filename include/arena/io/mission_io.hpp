#pragma once
/// @file The outputs of a simulated mission (docs/mission.md): mission.json (settings, every replan, the flown
/// path, the summary), flown.csv, and the result file of the first plan with the mission attached (what
/// `arena report` reads; the "mission" object is optional in docs/result-schema.md terms).

#include <string>

#include "arena/io/result_io.hpp"
#include "arena/mission/mission.hpp"

namespace arena {

struct MissionRecord {
  const Scenario* scenario = nullptr;
  const MissionResult* mission = nullptr;
  const MissionSettings* settings = nullptr;
  std::string telemetry_file;  ///< absolute
  int trajectory_samples = 50; ///< samples written per chosen trajectory
};

/// The "mission" object: {telemetry, settings, summary, replans[], flown{columns, rows}}.
std::string missionJson(const MissionRecord& record);

/// The first plan's result document (resultJson) with the "mission" object added.
std::string resultWithMissionJson(const PlanRecord& first_plan, const MissionRecord& mission);

/// The flown path as CSV: t, x, y, z, vx, vy, vz, speed, plan, wind, communication, localization, battery,
/// energy_needed_J (SI units).
std::string flownPathCsv(const MissionResult& mission);

}  // namespace arena
