#include "arena/trajectory/design_vector.hpp"

#include <string>

#include "arena/core/error.hpp"

namespace arena {

DesignVectorLayout::DesignVectorLayout(int interior_points) : interior_(interior_points) {
  require(interior_points >= 1, "interior control points", interior_points, "need at least one");
}

std::vector<double> DesignVectorLayout::encode(const std::vector<ControlPoint>& points) const {
  require(static_cast<int>(points.size()) == controlPointCount(), "control point count", points.size(),
          "this layout holds " + std::to_string(controlPointCount()));
  std::vector<double> z(dimension());
  z[startWeightIndex()] = points.front().weight;
  for (int i = 1; i <= interior_; ++i) {
    const std::size_t b = interiorIndex(i);
    z[b + 0] = points[i].position.x();
    z[b + 1] = points[i].position.y();
    z[b + 2] = points[i].position.z();
    z[b + 3] = points[i].speed;
    z[b + 4] = points[i].weight;
  }
  z[goalWeightIndex()] = points.back().weight;
  return z;
}

std::vector<ControlPoint> DesignVectorLayout::decode(const double* z, const Waypoint& start,
                                                     const Waypoint& goal) const {
  std::vector<ControlPoint> points(controlPointCount());
  points.front() = {start.position, start.speed, z[startWeightIndex()]};
  for (int i = 1; i <= interior_; ++i) {
    const double* c = z + interiorIndex(i);
    points[i] = {Vec3(c[0], c[1], c[2]), c[3], c[4]};
  }
  points.back() = {goal.position, goal.speed, z[goalWeightIndex()]};
  return points;
}

void DesignVectorLayout::bounds(const DesignBounds& b, std::vector<double>& lower, std::vector<double>& upper) const {
  require(b.position.valid(), "bounds", "min >= max", "the planning bounds must have min < max on every axis");
  require(b.min_speed > 0.0 && b.min_speed <= b.max_speed, "min_speed", b.min_speed,
          "must be positive and at most max_speed");
  require(b.min_weight > 0.0 && b.min_weight <= b.max_weight, "weight_bounds", b.min_weight,
          "weights must be positive with min <= max");
  lower.assign(dimension(), 0.0);
  upper.assign(dimension(), 0.0);
  lower[startWeightIndex()] = lower[goalWeightIndex()] = b.min_weight;
  upper[startWeightIndex()] = upper[goalWeightIndex()] = b.max_weight;
  for (int i = 1; i <= interior_; ++i) {
    const std::size_t k = interiorIndex(i);
    for (int a = 0; a < 3; ++a) {
      lower[k + a] = b.position.min[a];
      upper[k + a] = b.position.max[a];
    }
    lower[k + 3] = b.min_speed;
    upper[k + 3] = b.max_speed;
    lower[k + 4] = b.min_weight;
    upper[k + 4] = b.max_weight;
  }
}

}  // namespace arena
