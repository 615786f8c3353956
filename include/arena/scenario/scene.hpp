#pragma once
/// @file A procedural scene: labelled objects with their voxels, the semantic non-insertion zones around them
/// (paper Sec. IV-A: oriented boxes around cables and pylons), planning bounds, and a start and a goal with
/// clearance. The generators (powerline.hpp, construction.hpp) build one; toScenarioDocument() turns it into
/// the scenario file of docs/scenario-schema.md.

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "arena/core/geometry.hpp"
#include "arena/environment/occupancy_grid.hpp"
#include "arena/environment/oriented_box.hpp"
#include "arena/environment/voxel_map.hpp"
#include "arena/io/scenario_writer.hpp"
#include "arena/scenario/voxel_set.hpp"

namespace arena::scenario {

enum class ObjectKind {
  ground,
  pylon,
  conductor,
  ground_wire,
  tree,
  building,
  frame,  ///< a building under construction: slabs and columns
  scaffold,
  crane,
  hoist_line,
  fence,
  material,
};

/// The lower-case name of a kind ("ground_wire", ...), as used in labels and docs.
std::string kindName(ObjectKind kind);

struct SceneObject {
  std::string label;
  ObjectKind kind = ObjectKind::ground;
  VoxelSet voxels{1.0};
  /// Volumes no start or goal may lie in although their inside is free in the map (a LiDAR sees a closed
  /// building's walls, not its inside): buildings, containers, material stacks, tree crowns.
  std::vector<OrientedBox> solids;
  /// Conductors and cables: the analytic curve, densely sampled (the voxels are its supercover).
  std::vector<Vec3> curve;
  int zone = -1;  ///< index into Scene::zones of the zone that encloses this object, -1 for none
};

struct Scene {
  std::string name;
  std::string description;
  double resolution = 0.5;
  std::vector<SceneObject> objects;
  std::vector<OrientedBox> zones;
  Box3 bounds;
  double robot_radius = 0.5;
  Waypoint start;
  Waypoint goal;
  std::uint64_t seed = 1;
  std::vector<std::string> parameters;  ///< "option value" lines, written into the scenario's header

  /// Every occupied voxel of every object, sorted (byte-identical maps for equal scenes).
  VoxelMap map() const;
  /// Index of the first object with this label, -1 if none.
  int find(const std::string& label) const;
};

/// Options every generator shares.
struct CommonOptions {
  std::uint64_t seed = 1;
  double resolution = 0.5;     ///< m, voxel edge, in [0.25, 1]
  double robot_radius = 0.5;   ///< m, written into the scenario
  double clearance = 3.0;      ///< m, clearance of a generated start and goal (>= 2 robot radii)
  double zone_margin = 1.0;    ///< m, free space between an object's voxels and the faces of its zone
  std::optional<Vec3> start;   ///< overrides the generated start (checked: see checkWaypoint)
  std::optional<Vec3> goal;
  std::string name;            ///< scenario name; empty: the generator's default

  /// Throws InvalidInput naming the option (--resolution, --robot-radius, --clearance, --zone-margin).
  void validate() const;
};

/// Seeded random numbers with a fixed algorithm (std::mt19937_64 and explicit conversions, not the
/// implementation-defined std distributions), so that a seed gives the same scene on every platform.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [lo, hi].
  int integer(int lo, int hi);

 private:
  std::mt19937_64 engine_;
};

/// The smallest box of the frame R = Rz(yaw) Ry(pitch) that holds every voxel cube of `objects`, grown by
/// `margin`; its centre is rounded to the millimetre and its half extents rounded up to the millimetre plus one,
/// so the written box still holds every cube. Each object's `zone` is set to `zone_index`.
OrientedBox enclosingZone(const std::string& label, std::vector<SceneObject*> objects, double yaw_deg,
                          double pitch_deg, double margin, int zone_index);

/// Why `p` cannot be a start or goal of `scene` (empty when it can): outside the bounds shrunk by one robot
/// radius, inside a solid, inside a zone or closer than `zone_margin` to one, or clearance (exact, against the
/// voxel cubes of `grid`) below `min_clearance`.
std::string waypointProblem(const Scene& scene, const OccupancyGrid& grid, const Vec3& p, double min_clearance,
                            double zone_margin);

/// The lattice point nearest `preferred` (vertical offsets count double, so the height is kept when it can be)
/// with no waypointProblem, searched up to `search_radius` metres away. Throws InvalidInput naming `what` if
/// there is none.
Vec3 placeWaypoint(const Scene& scene, const OccupancyGrid& grid, const Vec3& preferred, double min_clearance,
                   double zone_margin, double search_radius, const std::string& what);

/// Sets scene.start and scene.goal: the user's points when given (a problem is an InvalidInput naming
/// --start or --goal; the clearance asked is 2 robot radii), else the points nearest the preferred ones with
/// the options' clearance.
void placeStartAndGoal(Scene& scene, const CommonOptions& options, const Vec3& preferred_start,
                       const Vec3& preferred_goal);

/// `value` rounded to a multiple of `step` (1, 0.1, 0.001, ...) as the double nearest k / (1 / step), so that it
/// prints short ("12.3", not "12.300000000000001").
double roundTo(double value, double step);

/// `word` as one POSIX shell word: as is when it holds only safe characters, else single-quoted.
std::string shellWord(const std::string& word);

/// The scenario file of the scene; `map_file` is the map's path relative to the scenario file.
ScenarioDocument toScenarioDocument(const Scene& scene, const std::string& map_file,
                                    const std::vector<std::string>& header_comments);

}  // namespace arena::scenario
