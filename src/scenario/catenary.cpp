#include "arena/scenario/catenary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "arena/core/error.hpp"

namespace arena::scenario {

namespace {

/// Vertex position s0 of the catenary of parameter a through (0, 0) and (L, h):
/// z(L) - z(0) = 2 a sinh(u) sinh(L / 2a) with u = (L/2 - s0) / a.
double vertexFor(double a, double span, double rise) {
  const double u = std::asinh(rise / (2.0 * a * std::sinh(span / (2.0 * a))));
  return 0.5 * span - a * u;
}

/// z(s) - z(0) = a [cosh((s - s0)/a) - cosh(s0/a)] = 2 a sinh((s - 2 s0) / 2a) sinh(s / 2a), the form without
/// cancellation for large a.
double riseAt(double s, double a, double s0) { return 2.0 * a * std::sinh((s - 2.0 * s0) / (2.0 * a)) * std::sinh(s / (2.0 * a)); }

/// Mid-span sag below the chord of the catenary of parameter a.
double sagFor(double a, double span, double rise) {
  const double s0 = vertexFor(a, span, rise);
  return 0.5 * rise - riseAt(0.5 * span, a, s0);
}

}  // namespace

Catenary Catenary::throughPoints(const Vec3& a, const Vec3& b, double sag, const std::string& field) {
  require(a.allFinite() && b.allFinite(), field, "non-finite attachment point", "attachment points must be finite");
  require(std::isfinite(sag) && sag >= 0.0, field, sag, "must be a finite number of metres >= 0");
  Catenary c;
  c.a_ = a;
  c.b_ = b;
  c.span_ = (b - a).head<2>().norm();
  c.sag_ = sag;
  require(c.span_ >= 1e-3, field + " (span)", c.span_, "the attachment points are less than 1 mm apart horizontally");
  const double rise = b.z() - a.z();
  const double lo_limit = c.span_ / 200.0;  // cosh(100): the steepest catenary considered
  const double hi_limit = c.span_ * 1e9;    // sag ~ span / 8e9: straight for every practical purpose
  if (sag == 0.0 || sag <= sagFor(hi_limit, c.span_, rise)) {
    c.parameter_ = std::numeric_limits<double>::infinity();
    return c;
  }
  require(sag <= sagFor(lo_limit, c.span_, rise), field, sag,
          "is too large for a span of " + describe(c.span_) + " m");
  // The sag decreases monotonically with a: bisection on log a.
  double lo = std::log(lo_limit);
  double hi = std::log(hi_limit);
  for (int it = 0; it < 200 && hi - lo > 1e-15 * std::max(1.0, std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    if (sagFor(std::exp(mid), c.span_, rise) > sag) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  c.parameter_ = std::exp(0.5 * (lo + hi));
  c.vertex_ = vertexFor(c.parameter_, c.span_, rise);
  return c;
}

double Catenary::heightAt(double s) const {
  if (!std::isfinite(parameter_)) return a_.z() + (b_.z() - a_.z()) * (s / span_);
  return a_.z() + riseAt(s, parameter_, vertex_);
}

Vec3 Catenary::point(double t) const {
  t = std::clamp(t, 0.0, 1.0);
  if (t == 0.0) return a_;
  if (t == 1.0) return b_;
  Vec3 p = a_ + (b_ - a_) * t;
  p.z() = heightAt(t * span_);
  return p;
}

std::vector<Vec3> Catenary::sample(double max_spacing) const {
  require(std::isfinite(max_spacing) && max_spacing > 0.0, "sample spacing", max_spacing, "must be positive");
  // The curve is never steeper than its steepest end, so chord length / spacing bounds the arc steps from
  // below; a 1.5 safety factor plus one keeps every step under the spacing for any practical sag.
  const double chord = (b_ - a_).norm();
  int n = std::max(2, static_cast<int>(std::ceil(1.5 * (chord + 4.0 * sag_) / max_spacing)));
  n += n % 2;  // even, so that mid-span is a sample
  std::vector<Vec3> points;
  points.reserve(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) points.push_back(point(static_cast<double>(i) / n));
  return points;
}


}  // namespace arena::scenario
