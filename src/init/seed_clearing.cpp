#include "arena/init/seed_clearing.hpp"

#include <algorithm>

#include "arena/environment/environment.hpp"

namespace arena {

double pushNodesToClearance(const Environment& env, std::vector<Vec3>& nodes, double clearance) {
  const DistanceField& field = env.field();
  double largest = 0.0;
  for (std::size_t i = 1; i + 1 < nodes.size(); ++i) {
    Vec3 gradient;
    const double d = field.distance(nodes[i], gradient);
    const double norm = gradient.norm();
    if (d >= clearance || !(norm > 1e-9)) continue;
    const Vec3 moved = nodes[i] + ((clearance - d) / norm) * gradient;
    if (!env.bounds().contains(moved)) continue;
    largest = std::max(largest, (moved - nodes[i]).norm());
    nodes[i] = moved;
  }
  return largest;
}

}  // namespace arena
