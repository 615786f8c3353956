#pragma once
/// @file A conductor hanging between two attachment points: the catenary z(s) = c + a cosh((s - s0) / a), with s
/// the horizontal distance from the first point and a = H / w (horizontal tension over weight per metre).

#include <string>
#include <vector>

#include "arena/core/geometry.hpp"

namespace arena::scenario {

class Catenary {
 public:
  /// The catenary through `a` and `b` whose sag at mid-span is `sag` metres: the vertical distance, at the
  /// horizontal midpoint, from the chord between the two points down to the curve. sag = 0 gives the straight
  /// chord. Throws InvalidInput naming `field` for a negative or non-finite sag, or for points less than 1 mm
  /// apart horizontally (a vertical span has no catenary).
  static Catenary throughPoints(const Vec3& a, const Vec3& b, double sag, const std::string& field = "sag");

  /// The point at horizontal fraction t in [0, 1] of the span (t = 0: a, t = 1: b).
  Vec3 point(double t) const;
  /// Points at t = i / n, both ends included, with n large enough that consecutive points lie at most about
  /// `max_spacing` apart along the curve (n = ceil(1.5 (chord + 4 sag) / max_spacing), rounded up to an even
  /// number so that t = 1/2 is the sample n / 2).
  std::vector<Vec3> sample(double max_spacing) const;

  /// The catenary parameter a in metres (+infinity for a straight span).
  double parameter() const { return parameter_; }
  double span() const { return span_; }  ///< horizontal distance between the two points

 private:
  Vec3 a_ = Vec3::Zero();
  Vec3 b_ = Vec3::Zero();
  double span_ = 0.0;
  double sag_ = 0.0;
  double parameter_ = 0.0;  ///< a
  double vertex_ = 0.0;     ///< s0, horizontal position of the vertex from point a

  double heightAt(double s) const;
};

}  // namespace arena::scenario
