#include "arena/io/scenario_writer.hpp"

#include <cmath>
#include <sstream>

#include "arena/core/error.hpp"
#include "arena/format/csv.hpp"

namespace arena {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::string number(double value, const std::string& field) {
  requireFinite(value, field);
  return formatNumber(value == 0.0 ? 0.0 : value);  // no "-0"
}

std::string vector3(const Vec3& v, const std::string& field) {
  return "[" + number(v.x(), field) + ", " + number(v.y(), field) + ", " + number(v.z(), field) + "]";
}

/// A double-quoted YAML scalar (escapes backslash, quote and control characters).
std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (ch == '\n') {
      out += "\\n";
    } else if (ch == '\t') {
      out += "\\t";
    } else if (c < 0x20) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 15];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string comments(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) {
    if (line.empty()) {
      out += "#\n";
      continue;
    }
    std::istringstream split(line);
    std::string part;
    while (std::getline(split, part)) out += part.empty() ? "#\n" : "# " + part + "\n";
  }
  return out;
}

/// Degrees rounded to 1e-9: generated zones use round angles, which then read as such ("30", not
/// "30.000000000000004"); the rotation this changes moves a corner 100 m away by less than 2e-9 m.
double roundedDegrees(double radians) { return std::round(radians * 180.0 / kPi * 1e9) / 1e9; }

/// One list entry of `zones:`, indented by `indent` spaces.
std::string zoneEntry(const OrientedBox& box, std::size_t index, const std::string& indent) {
  const std::string field = "zones[" + std::to_string(index) + "]";
  box.validate(field);
  std::string out = indent + "- label: " + quoted(box.label) + "\n";
  out += indent + "  center: " + vector3(box.center, field + ".center") + "\n";
  out += indent + "  half_extents: " + vector3(box.half_extents, field + ".half_extents") + "\n";
  // R = Rz(yaw) Ry(pitch) Rx(roll): R(2,0) = -sin(pitch), R(1,0)/R(0,0) = tan(yaw), R(2,1)/R(2,2) = tan(roll).
  const Eigen::Matrix3d& r = box.rotation;
  bool as_angles = std::abs(r(2, 0)) < 1.0 - 1e-9;
  if (as_angles) {
    const double yaw = roundedDegrees(std::atan2(r(1, 0), r(0, 0)));
    const double pitch = roundedDegrees(std::asin(-r(2, 0)));
    const double roll = roundedDegrees(std::atan2(r(2, 1), r(2, 2)));
    const OrientedBox back = OrientedBox::fromYawPitchRoll("", box.center, box.half_extents, yaw * kPi / 180.0,
                                                           pitch * kPi / 180.0, roll * kPi / 180.0);
    as_angles = (back.rotation - r).cwiseAbs().maxCoeff() < 1e-9;
    if (as_angles) {
      out += indent + "  yaw_pitch_roll_deg: [" + number(yaw, field) + ", " + number(pitch, field) + ", " +
             number(roll, field) + "]\n";
    }
  }
  if (!as_angles) {
    out += indent + "  rotation: [";
    for (int row = 0; row < 3; ++row) {
      out += (row ? ", " : "") + std::string("[") + number(r(row, 0), field) + ", " + number(r(row, 1), field) +
             ", " + number(r(row, 2), field) + "]";
    }
    out += "]\n";
  }
  return out;
}

std::string zoneList(const std::vector<OrientedBox>& zones, const std::string& indent) {
  std::string out;
  for (std::size_t i = 0; i < zones.size(); ++i) out += zoneEntry(zones[i], i, indent);
  return out;
}

}  // namespace

std::string scenarioToYaml(const ScenarioDocument& d) {
  require(!d.map_file.empty(), "map.file", d.map_file, "must name the map file");
  require(d.unknown_space == "free" || d.unknown_space == "occupied", "map.unknown_space", d.unknown_space,
          "must be \"free\" or \"occupied\"");
  require(!d.vehicle.empty(), "vehicle", d.vehicle, "must name a vehicle profile");
  std::string y = comments(d.header_comments);
  y += "schema_version: 1\n";
  if (!d.name.empty()) y += "name: " + quoted(d.name) + "\n";
  if (!d.description.empty()) y += "description: " + quoted(d.description) + "\n";
  y += "\nmap:\n";
  y += "  file: " + quoted(d.map_file) + "\n";
  y += "  unknown_space: " + d.unknown_space + "\n";
  if (d.bounds.valid()) {
    y += "\nbounds:                               # planning bounds (m)\n";
    y += "  min: " + vector3(d.bounds.min, "bounds.min") + "\n";
    y += "  max: " + vector3(d.bounds.max, "bounds.max") + "\n";
  }
  y += "robot_radius: " + number(d.robot_radius, "robot_radius") + "\n";
  y += "\ndistance_field:\n";
  y += "  resolution: " + number(d.field_resolution, "distance_field.resolution") + "\n";
  y += "  max_distance: " + number(d.field_max_distance, "distance_field.max_distance") + "\n";
  y += "\nvehicle: " + quoted(d.vehicle) + "\n";
  y += "\nstart: {position: " + vector3(d.start.position, "start.position") +
       ", speed: " + number(d.start.speed, "start.speed") + "}\n";
  y += "goal:  {position: " + vector3(d.goal.position, "goal.position") +
       ", speed: " + number(d.goal.speed, "goal.speed") + "}\n";
  if (d.zones.empty()) {
    y += "\nzones: []\n";
  } else {
    y += "\nzones:                                # non-insertion zones (paper Sec. IV-A)\n";
    y += zoneList(d.zones, "  ");
  }
  if (d.write_planner_defaults) {
    y += "\nobjectives:                           # the paper's values (Sec. V)\n";
    y += "  sdf_radius_min: 1.0\n";
    y += "  sdf_radius_max: 5.0\n";
    y += "  zone_radius: 2.0\n";
    y += "  sdf_weight: 0.5\n";
    y += "  zone_weight: 0.5\n";
    y += "\nplanner:                              # the paper's values (Sec. V)\n";
    y += "  degree: 3\n";
    y += "  node_spacing: 5.0\n";
    y += "  generations: 1000\n";
    y += "  population: 40\n";
    y += "  samples: 50\n";
  }
  y += "\nseed: " + std::to_string(d.seed) + "\n";
  y += "\nrisks: {wind: 0, communication: 0, localization: 0, battery: 0}\n";
  return y;
}

void writeScenarioFile(const ScenarioDocument& document, const std::string& path) {
  writeTextFileAtomically(path, scenarioToYaml(document));
}

}  // namespace arena
