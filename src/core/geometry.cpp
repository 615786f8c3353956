#include "arena/core/geometry.hpp"

#include <algorithm>
#include <cmath>

#include "arena/core/error.hpp"

namespace arena {

std::string toString(const Box3& box) { return "[" + toString(box.min) + ", " + toString(box.max) + "]"; }

std::string toString(const Vec3& point) {
  return "(" + shortestDecimal(point.x()) + ", " + shortestDecimal(point.y()) + ", " + shortestDecimal(point.z()) + ")";
}

double polylineLength(const std::vector<Vec3>& path) {
  double length = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

double distanceToSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 d = b - a;
  const double length2 = d.squaredNorm();
  const double t = length2 > 0.0 ? std::clamp((p - a).dot(d) / length2, 0.0, 1.0) : 0.0;
  return (p - (a + t * d)).norm();
}

namespace {

double distanceToPolyline(const Vec3& p, const std::vector<Vec3>& path) {
  double best = (p - path.front()).norm();
  for (std::size_t i = 1; i < path.size(); ++i) best = std::min(best, distanceToSegment(p, path[i - 1], path[i]));
  return best;
}

/// The largest distance from a sample of `from` to `to`.
double directedHausdorff(const std::vector<Vec3>& from, const std::vector<Vec3>& to, double step) {
  double worst = distanceToPolyline(from.front(), to);
  for (std::size_t i = 1; i < from.size(); ++i) {
    const Vec3 d = from[i] - from[i - 1];
    const int parts = std::max(1, static_cast<int>(std::ceil(d.norm() / step)));
    for (int k = 1; k <= parts; ++k) worst = std::max(worst, distanceToPolyline(from[i - 1] + d * (static_cast<double>(k) / parts), to));
  }
  return worst;
}

}  // namespace

double hausdorffDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b, double sample_step) {
  require(!a.empty() && !b.empty(), "polyline", a.empty() ? "a" : "b", "must have at least one point");
  require(std::isfinite(sample_step) && sample_step > 0.0, "sample_step", sample_step, "must be positive and finite");
  return std::max(directedHausdorff(a, b, sample_step), directedHausdorff(b, a, sample_step));
}

}  // namespace arena
