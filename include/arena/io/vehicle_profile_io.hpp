#pragma once
/// @file Reading and writing vehicle profiles (YAML). Schema, keys exactly (unknown keys are rejected):
///
///   name: linedrone                      # required, [A-Za-z0-9_.-]+
///   description: ...                     # optional free text
///   mass_kg: 20                          # required, > 0
///   max_speed: 2.0                       # required, v_max in m/s, > 0
///   max_acceleration: 2.2                # required, a_max in m/s², > 0
///   cruise_speed: 2.0                    # required, speed of the axis flights in m/s, > 0
///   axis_powers: {positive_x: 3102, negative_x: 3102, positive_y: 3102, negative_y: 3102,
///                 ascent: 3475, descent: 3080}      # W, each > 0
///   # or, instead of axis_powers:  power_model: {a: ..., b: ..., c: ..., g: ..., h: ..., k: ...}
///   speed_dependent:                     # optional, beyond the paper
///     hover_power: 168.5                 # W, > 0
///     cruise:                            # one entry per cruise speed (distinct, > 0)
///       - {speed: 1.0, axis_powers: {...}}   # or power_model: {...}
///
/// Every error is an arena::InvalidInput naming the file (source name), the line and the key.

#include <string>
#include <vector>

#include "arena/power/vehicle_profile.hpp"

namespace arena {

/// Loads a profile. `name_or_path` is either a path to a .yaml/.yml file (anything containing '/' or
/// ending in .yaml/.yml), or a name looked up as <dir>/<name>.yaml in vehicleProfileDirectories().
VehicleProfile loadVehicleProfile(const std::string& name_or_path);

/// Parses a profile from YAML text; `source_name` (a file name, or e.g. "scenario.yaml: vehicle") prefixes
/// the errors.
VehicleProfile parseVehicleProfile(const std::string& yaml_text, const std::string& source_name);

/// The profile as YAML in the schema above. The quadric is written as axis_powers (a one-to-one form of
/// any valid quadric: six positive powers, which read better than coefficients), every number in its
/// shortest round-trip form: parsing the text gives back a model whose powers and coefficients agree with
/// the original's to rounding (about 1e-15 relative).
std::string vehicleProfileYaml(const VehicleProfile& profile);

/// Where profiles are looked up by name: <data>/vehicles for each data folder of the library, in order:
/// $ARENA_DATA_DIR when set (and then only it), the installed <prefix>/share/arena next to the installed library,
/// and the build tree's share/arena beside its libarena.so (the build copies share/ there).
std::vector<std::string> vehicleProfileDirectories();

/// Names of the profiles found in vehicleProfileDirectories(), sorted, without duplicates.
std::vector<std::string> availableVehicleProfiles();

}  // namespace arena
