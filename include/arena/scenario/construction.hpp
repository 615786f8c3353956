#pragma once
/// @file A procedural construction site (the paper's two "industrial construction site" environments): a
/// building under construction (floor slabs on columns, its top storey open) with scaffolding on some faces, a
/// tower crane (lattice mast on a concrete base, triangular jib, counter-jib with its counterweight, tower head
/// with pendant ties, cab, and a hoist line carrying a load), closed buildings, stacks of materials (containers,
/// pallets) and a perimeter fence with a gate, on flat ground.
///
/// Layout, all from the seed: the site is [0, site_length] x [0, site_width]; the building under construction
/// stands near its centre and the crane beside it; the closed buildings and the stacks are placed by
/// rejection sampling with corridors of at least 7 m (buildings) and 4 m (stacks) between footprints, 4 m
/// inside the fence, and away from the spots kept for the start and the goal.
///
/// Zones: the crane is the site's critical moving structure, so it gets the non-insertion zones (paper Sec.
/// IV-A): one box around the mast and its base, one along the jib (jib, counter-jib, counterweight, tower
/// head, pendants, cab), one around the hoist line and its load. Buildings, scaffolding, stacks and the fence
/// are obstacles of the distance field only.
///
/// Start and goal: near the two short ends of the site (x ~ 8 % and 92 % of its length), the start 3 m above
/// the ground, the goal higher, on a line through the building under construction, so that a path goes over it,
/// around it, or under the crane's jib past the hoist line.

#include <cmath>
#include <string>

#include "arena/scenario/scene.hpp"

namespace arena::scenario {

struct ConstructionOptions {
  CommonOptions common;
  double site_length = 80.0;   ///< m along x, 40..300
  double site_width = 60.0;    ///< m along y, 30..300
  int buildings = 3;           ///< closed buildings, 0..20
  int storeys = 5;             ///< storeys (3.5 m) of the building under construction, 0 (none)..12
  int scaffolds = 1;           ///< faces of that building with scaffolding, 0..4
  bool crane = true;
  double crane_height = 35.0;  ///< m, height of the jib above the ground, 15..80
  double jib_length = 35.0;    ///< m, 10..80
  double jib_yaw_deg = NAN;    ///< jib direction, degrees from +x; NaN: from the seed
  bool fence = true;
  int stacks = 4;              ///< stacks of materials, 0..30

  /// Throws InvalidInput naming the option (--site-length, --storeys, ...) and the value.
  void validate() const;
};

/// Builds the site. Throws InvalidInput naming the option for impossible parameters (a building taller than
/// the crane's jib allows, more buildings than fit, a start inside a building, ...).
Scene generateConstruction(const ConstructionOptions& options);

}  // namespace arena::scenario
