#pragma once
/// @file The result file (JSON; schema in docs/result-schema.md) and the selected trajectory as CSV.

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "arena/io/scenario_io.hpp"
#include "arena/planner/planner.hpp"

namespace arena {

constexpr int kResultSchemaVersion = 1;

/// Everything written about one plan.
struct PlanRecord {
  const Scenario* scenario = nullptr;
  const PlanResult* result = nullptr;
  std::string map_file;          ///< absolute
  double map_resolution = 0;
  double field_resolution = 0;   ///< the distance field's, as built (the scenario's or the map's default)
  std::size_t occupied_voxels = 0;
  Box3 bounds;
  double map_load_ms = 0, distance_field_ms = 0;
  Selection selection;           ///< meaningful when the front is not empty
  double vote_ms = 0;
};

/// The record of `result`, planned on `scenario` with `loaded`: the map (absolute path, resolution, voxels), the
/// bounds and the load and field timings filled in; the selection and vote time are the caller's.
PlanRecord planRecord(const Scenario& scenario, const LoadedEnvironment& loaded, const PlanResult& result);

/// The result document as JSON text.
std::string resultJson(const PlanRecord& record);

/// A study's parameters as JSON text: {"study", "scenario", "seed", "plans": {...}, "benchmarks": {...}}, where
/// "plans" and "benchmarks" are result.json's `parameters` object (planner, objectives, limits, distance field,
/// map) with the planner settings of the study's plans and of its benchmark runs (docs/studies.md).
std::string studyParametersJson(const std::string& study, const Scenario& scenario, std::uint64_t seed,
                                const PlannerSettings& plans, const PlannerSettings& benchmarks,
                                double field_resolution);

/// Writes `text` to `path` atomically (a temporary file renamed), so that a failed run leaves no file that
/// looks valid. Throws InvalidInput naming the path on failure.
void writeFileAtomically(const std::string& path, const std::string& text);

/// The sampled trajectory as CSV: t, x, y, z, vx, vy, vz, ax, ay, az, speed (SI units).
std::string trajectoryCsv(const SampledTrajectory& samples);

/// What `arena vote` needs from a saved result.
struct SavedFront {
  std::string file;
  std::vector<VoteCandidate> members;  ///< objectives {time, safety, energy} and metrics per pareto entry
  SelectionMethod selection = SelectionMethod::paper;  ///< `selection` (absent in older results: paper)
  MissionRisks risks;
  VotingCoefficients base_coefficients;
  int selected = -1;
};

/// One trajectory of a saved front as its NURBS block describes it (docs/result-schema.md).
struct SavedNurbs {
  int degree = 0;
  std::vector<double> knots;
  std::vector<std::array<double, 5>> control_points;  ///< x, y, z, v, w
};

/// What `arena check` needs from a saved result: the front and what its trajectories must obey.
struct SavedResult {
  SavedFront front;
  std::string map_file;            ///< `map.file`, as written (absolute)
  double robot_radius = 0;
  Waypoint start, goal;            ///< the query: every trajectory must join them at their speeds
  Box3 bounds;
  double max_speed = 0, max_acceleration = 0, min_speed = 0;  ///< `parameters.limits`
  VotingCoefficients coefficients;                            ///< as written
  std::vector<SavedNurbs> nurbs;                              ///< per pareto entry
};

/// Reads a result file for checking; errors name the file and the missing or bad field.
SavedResult readSavedResult(const std::string& path);
/// The same from the text of a result file; `source_name` names it in the errors.
SavedResult parseSavedResult(const std::string& json_text, const std::string& source_name);

/// The sampled positions of a saved front, for drawing it: the x, y, z of each pareto entry's `samples` rows.
struct SavedSamplePaths {
  std::vector<std::vector<Vec3>> paths;  ///< per pareto entry
  int selected = -1;                     ///< `selected`, -1 without a front
};

/// Reads a result file's sampled paths; errors name the file and the missing or bad field.
SavedSamplePaths readSavedSamplePaths(const std::string& path);

/// The result file with `risks`, `selection`, `coefficients`, `selected` and the per-trajectory `vote_score`
/// replaced.
std::string revoteResultJson(const std::string& path, const MissionRisks& risks, const Selection& selection);

}  // namespace arena
