#pragma once
// Internal: certifying that an arc of a curve keeps the robot radius from every voxel.
//
// A point p with exact clearance e (distance to the nearest occupied cube) leaves a free ball of radius
// c = e - r around it for the robot's centre. An arc from p_a to p_b that stays within ρ of its chord (of
// length L) is covered by the balls of its ends when c_a + c_b >= L + 2ρ: a point q of the arc is within ρ of
// a point of the chord at distance s from p_a, so within s + ρ of p_a and L - s + ρ of p_b. ρ comes from
// SpanPolynomials::chordDeviationBound (the arc's rational Bézier hull), and shrinks as the square of the
// arc under bisection. Arcs that are not covered are bisected.
//
// An arc that grazes a voxel (its clearance a hair above r) defeats the balls: they are as small as the gap,
// and covering an arc of length L takes about L / (2 gap) exact clearances. Such an arc is certified instead
// by its capsule: it is free when the chord's exact distance to the voxels is at least r + ρ. The capsule is
// tried from kCapsuleFromDepth on.
//
// The optimiser's evaluations skip the deviation bound in the ball test (CurveArcs<false>): it would
// fail many more arcs, each then bisected with exact checks. They take 2ρ = (kArcToChord - 1) L, which holds for the
// short, gently curved arcs between samples but is not a proof (it fails on long, curved arcs: see
// ArcCertification.NeverCertifiesAnArcThatDenseSamplesFindInCollision). The front the planner returns is
// verified by the dense check with the bound (CurveArcs<true>), which rejects a member the estimate let
// through. The capsule always uses the bound.

#include <algorithm>
#include <cmath>

#include "trajectory/curve_kernel.hpp"
#include "arena/core/geometry.hpp"
#include "arena/environment/environment.hpp"

namespace arena::detail {

constexpr double kArcToChord = 1.05;
constexpr int kMaxBisections = 14;
/// From this bisection depth on, a midpoint's margin must cover half its arc (below: only its sign matters).
/// Asking it of every midpoint calls the exact clearance for most points within a metre of a voxel; two
/// bisections in, only the arcs that hug a voxel are left.
constexpr int kExactFromDepth = 2;
/// From this bisection depth on, an arc the balls do not cover is tried by its capsule before it is bisected.
/// Depth 1 was the fastest on an env6 plan whose fastest members graze a voxel, with the same front from depth 0
/// to 5 (arena plan examples/env6/scenario.yaml --seed 991810576943308785 --threads 1), and next to no
/// difference on the real map (callgrind bench_plan --runs 1).
constexpr int kCapsuleFromDepth = 1;
/// Added to every deviation bound: the rounding of the Bézier extraction and of the distances (metres).
constexpr double kDeviationRounding = 1e-9;
/// Violation charged for an arc that could not be certified at the finest bisection (no collision found,
/// but no proof either): small, so such a trajectory is infeasible but close to the feasible ones.
constexpr double kUncertifiedViolation = 1e-3;

/// The arcs of one curve, for certifyArc: its points, the bound of an arc's deviation from its chord, and the
/// capsule test. With `Bounded` the ball test uses the bound (a proof); without, the estimate kArcToChord (a
/// template parameter, so that the optimiser's evaluations test nothing for it).
template <bool Bounded>
class CurveArcs {
 public:
  CurveArcs(const Environment& env, SpanPolynomials& curve) : env_(env), curve_(curve) {}
  Vec3 point(double u) const { return evaluatePosition(curve_, u); }
  /// ρ for the ball test (certifyArc's c_a + c_b >= L + 2ρ).
  double ballDeviation(double ua, const Vec3& pa, double ub, const Vec3& pb, double chord) const {
    if constexpr (Bounded) {
      return deviation(ua, pa, ub, pb);
    } else {
      return 0.5 * (kArcToChord - 1.0) * chord;
    }
  }
  /// True when the capsule proves the arc free: the chord's exact distance to the voxels is at least r + ρ.
  bool capsuleFree(double ua, const Vec3& pa, double ub, const Vec3& pb) const {
    const double need = env_.robotRadius() + deviation(ua, pa, ub, pb);
    return std::isfinite(need) && env_.exactSegmentClearance(pa, pb, need) >= need;
  }

 private:
  double deviation(double ua, const Vec3& pa, double ub, const Vec3& pb) const {
    return curve_.chordDeviationBound(ua, ub, pa, pb) + kDeviationRounding;
  }
  const Environment& env_;
  SpanPolynomials& curve_;
};

/// The margin certifyArc asks for at x: the distance field's lower bound of the clearance minus the robot
/// radius, or the exact clearance (capped at r + the field's resolution) minus r wherever that bound is below
/// `need` (always where it is negative).
inline double clearanceMargin(const Environment& env, const Vec3& x, double need) {
  const DistanceField& field = env.field();
  const double r = env.robotRadius();
  const double c = field.lowerBound(x) - r;
  return c < need ? std::max(c, env.exactClearance(x, r + field.resolution()) - r) : c;
}

/// Returns 0 when the arc (ua, pa, ca) .. (ub, pb, cb) of `arcs` (CurveArcs or a model of it) is certified
/// free, else the worst collision depth found (r - e > 0) or kUncertifiedViolation. `margin(p, need)` returns
/// a lower bound of the clearance minus the robot radius, exact wherever the cheap bound is below `need` (and
/// always where it is negative). A midpoint from depth kExactFromDepth on asks for half the arc's estimated
/// length: with less, a half arc can only be certified by bisecting it further. Without `need`, a point whose
/// cheap bound was barely positive (the field's lower bound can sit centimetres under the exact clearance) left
/// balls of micrometres, and a free arc 13 mm from a voxel went uncertified at the finest bisection.
template <class Arcs, class MarginFn>
double certifyArc(const Arcs& arcs, const MarginFn& margin, double ua, const Vec3& pa, double ca, double ub,
                  const Vec3& pb, double cb, int depth = 0) {
  const double chord = (pb - pa).norm();
  if (ca + cb >= chord + 2.0 * arcs.ballDeviation(ua, pa, ub, pb, chord)) return 0.0;
  if (depth >= kCapsuleFromDepth && arcs.capsuleFree(ua, pa, ub, pb)) return 0.0;
  if (depth >= kMaxBisections) return kUncertifiedViolation;
  const double um = 0.5 * (ua + ub);
  const Vec3 pm = arcs.point(um);
  const double cm = margin(pm, depth >= kExactFromDepth ? 0.5 * kArcToChord * chord : 0.0);
  if (cm < 0.0) return -cm;
  const double left = certifyArc(arcs, margin, ua, pa, ca, um, pm, cm, depth + 1);
  if (left > 0.0) return left;
  return certifyArc(arcs, margin, um, pm, cm, ub, pb, cb, depth + 1);
}

}  // namespace arena::detail
