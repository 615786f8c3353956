#pragma once
/// @file Beyond RRT-Rope: pushing the rope's nodes off the obstacles it was pulled tight around, so that the
/// NURBS they control (which cuts the rope's corners) keeps the robot radius (docs/seeding.md, "Clearing the
/// rope").

#include <vector>

#include "arena/core/geometry.hpp"

namespace arena {

class Environment;

/// Moves every interior node of `nodes` whose distance-field value is below `clearance` away from the nearest
/// obstacle, along the field's gradient, by the missing distance (the field is signed: a node inside an
/// obstacle is moved out of it). A node stays where the gradient vanishes (beyond the field's range, where its
/// values are clamped) or where the move would leave env.bounds(). The first and the last node (start and
/// goal) always stay. Returns the largest move (m).
double pushNodesToClearance(const Environment& env, std::vector<Vec3>& nodes, double clearance);

}  // namespace arena
