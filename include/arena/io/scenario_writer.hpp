#pragma once
/// @file Writing scenario files (docs/scenario-schema.md) and zone lists. The text is emitted by hand, in the
/// layout and key order of the schema, with comments; every number is written as the shortest text that reads
/// back to the same double.

#include <cstdint>
#include <string>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/environment/oriented_box.hpp"

namespace arena {

/// What a generated scenario holds. Keys the document leaves out take the defaults of the schema.
struct ScenarioDocument {
  std::vector<std::string> header_comments;  ///< written first, one "# " line each
  std::string name;
  std::string description;
  std::string map_file;                 ///< map.file: relative to the scenario file
  std::string unknown_space = "free";   ///< map.unknown_space: free | occupied
  Box3 bounds;                          ///< written when valid(), else omitted (the map's extent)
  double robot_radius = 0.5;
  double field_resolution = 0.5;        ///< distance_field.resolution
  double field_max_distance = 6.0;      ///< distance_field.max_distance
  std::string vehicle = "linedrone";
  Waypoint start;
  Waypoint goal;
  std::vector<OrientedBox> zones;
  /// Also write the objectives and planner blocks with the paper's hyperparameters (Sec. V), so that a user
  /// sees and edits them in place; every value equals the schema's default.
  bool write_planner_defaults = true;
  std::uint64_t seed = 1;
};

/// The scenario as YAML text. Throws InvalidInput on a non-finite number, an empty map file, an unknown
/// unknown_space value or a zone that fails OrientedBox::validate.
std::string scenarioToYaml(const ScenarioDocument& document);


/// scenarioToYaml written atomically to `path` (no partial file on failure).
void writeScenarioFile(const ScenarioDocument& document, const std::string& path);

}  // namespace arena
