#pragma once
// Internal: certifying that an arc of a curve keeps the robot radius from every voxel.
//
// A point p with exact clearance e (distance to the nearest occupied cube) leaves a free ball of radius
// c = e - r around it for the robot's centre. Every point q of an arc of length L from p_a to p_b is within
// arc distance s of p_a and L - s of p_b, so the arc is free when c_a + c_b >= L. L is estimated by the chord
// times kArcToChord (exact in the limit of short arcs); arcs that are not covered are bisected.

#include <algorithm>

#include "arena/core/geometry.hpp"
#include "arena/environment/environment.hpp"

namespace arena::detail {

constexpr double kArcToChord = 1.05;
constexpr int kMaxBisections = 14;
/// From this bisection depth on, a midpoint's margin must cover half its arc (below: only its sign matters).
/// Asking it of every midpoint calls the exact clearance for most points within a metre of a voxel, which
/// cost 30-50 % more optimisation time on the real map and env2; two bisections in, only the arcs that hug a
/// voxel are left.
constexpr int kExactFromDepth = 2;
/// Violation charged for an arc that could not be certified at the finest bisection (no collision found,
/// but no proof either): small, so such a trajectory is infeasible but close to the feasible ones.
constexpr double kUncertifiedViolation = 1e-3;

/// The margin certifyArc asks for at x: the distance field's lower bound of the clearance minus the robot
/// radius, or the exact clearance (capped at r + the field's resolution) minus r wherever that bound is below
/// `need` (always where it is negative).
inline double clearanceMargin(const Environment& env, const Vec3& x, double need) {
  const DistanceField& field = env.field();
  const double r = env.robotRadius();
  const double c = field.lowerBound(x) - r;
  return c < need ? std::max(c, env.exactClearance(x, r + field.resolution()) - r) : c;
}

/// Returns 0 when the arc (ua, pa, ca) .. (ub, pb, cb) is certified free, else the worst collision depth
/// found (r - e > 0) or kUncertifiedViolation. `point(u)` evaluates the curve; `margin(p, need)` returns a
/// lower bound of the clearance minus the robot radius, exact wherever the cheap bound is below `need` (and
/// always where it is negative). A midpoint from depth kExactFromDepth on asks for half the arc's estimated
/// length: with less, a half arc can only be certified by bisecting it further. Without `need`, a point whose
/// cheap bound was barely positive (the field's lower bound can sit centimetres under the exact clearance) left
/// balls of micrometres, and a free arc 13 mm from a voxel went uncertified at the finest bisection.
template <class PointFn, class MarginFn>
double certifyArc(const PointFn& point, const MarginFn& margin, double ua, const Vec3& pa, double ca, double ub,
                  const Vec3& pb, double cb, int depth = 0) {
  const double chord = (pb - pa).norm();
  if (ca + cb >= kArcToChord * chord) return 0.0;
  if (depth >= kMaxBisections) return kUncertifiedViolation;
  const double um = 0.5 * (ua + ub);
  const Vec3 pm = point(um);
  const double cm = margin(pm, depth >= kExactFromDepth ? 0.5 * kArcToChord * chord : 0.0);
  if (cm < 0.0) return -cm;
  const double left = certifyArc(point, margin, ua, pa, ca, um, pm, cm, depth + 1);
  if (left > 0.0) return left;
  return certifyArc(point, margin, um, pm, cm, ub, pb, cb, depth + 1);
}

}  // namespace arena::detail
