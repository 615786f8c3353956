#pragma once
// Internal (yaml-cpp stays in src/io): build a vehicle profile from an already parsed YAML node, for the
// scenario loader's inline `vehicle: {...}` map. Errors name `source_name`, the node's line and the key.

#include <string>

#include <yaml-cpp/yaml.h>

#include "arena/power/vehicle_profile.hpp"

namespace arena {

VehicleProfile vehicleProfileFromYaml(const YAML::Node& node, const std::string& source_name);

}  // namespace arena
