#pragma once
/// @file One evaluation: decision vector -> the paper's three objectives and two hard constraints.

#include <memory>
#include <vector>

#include "arena/environment/environment.hpp"
#include "arena/objectives/objective_settings.hpp"
#include "arena/trajectory/basis_table.hpp"
#include "arena/trajectory/design_vector.hpp"
#include "arena/trajectory/trajectory.hpp"

namespace arena {

/// Everything that defines one planning problem.
struct TrajectoryProblemDefinition {
  std::shared_ptr<const Environment> environment;
  Waypoint start, goal;
  int degree = 3;              ///< p
  int interior_points = 12;    ///< control points between start and goal (from the RRT-Rope nodes)
  int samples = 50;            ///< N_nurbs
  VehicleLimits limits;
  ObjectiveSettings objectives;
  EnergyModel energy;
  double min_weight = 0.5, max_weight = 2.0;  ///< bounds of the NURBS weights
};

/// How far evaluate() goes for an infeasible trajectory.
enum class EvaluationDepth {
  complete,          ///< every objective and both violations, always
  until_infeasible,  ///< stops once a violation is certain (see TrajectoryEvaluation::complete)
};

/// Objectives (minimised) and constraint values of one trajectory.
struct TrajectoryEvaluation {
  double time = 0.0;     ///< F_Time (s), eq. time_cost with arena's time rule
  double safety = 0.0;   ///< F_Safety, eq. safety_cost
  double energy = 0.0;   ///< F_Energy (J), eq. energy_cost
  double max_acceleration = 0.0;        ///< m/s², the acceleration search's maximum (how precise: evaluate())
  double acceleration_violation = 0.0;  ///< max(0, max_acceleration - a_max) / a_max
  double collision_violation = 0.0;     ///< 0 iff certified collision-free (see evaluate)
  /// False when EvaluationDepth::until_infeasible stopped early at an acceleration violation: the objectives
  /// are then +infinity, the collision violation is not computed (0), and violation() is positive;
  /// max_acceleration and acceleration_violation are lower bounds (the first tabulated row found above a_max,
  /// or the search's first point above it).
  bool complete = true;
  double violation() const { return acceleration_violation + collision_violation; }
  bool feasible() const { return violation() <= 0.0; }
};

/// Thread-safe; evaluate() does not allocate after the first call on a thread.
class TrajectoryEvaluator {
 public:
  /// The most control points a trajectory can have (start and goal included): the evaluation's scratch is
  /// on the stack.
  static constexpr int kMaxControlPoints = 128;

  /// Validates the definition; throws InvalidInput naming the bad field (start/goal outside the bounds or in
  /// collision, a speed above v_max, a degree outside 2..5, degree >= number of control points, ...).
  explicit TrajectoryEvaluator(TrajectoryProblemDefinition definition);

  const TrajectoryProblemDefinition& definition() const { return def_; }
  const DesignVectorLayout& layout() const { return layout_; }
  const std::vector<double>& lowerBounds() const { return lower_; }
  const std::vector<double>& upperBounds() const { return upper_; }

  /// The collision constraint is certified, not sampled: a sample's clearance (a rigorous lower bound from
  /// the distance field, or the exact distance to the voxels when the bound is too small) covers a ball
  /// around it, and the arc between two samples is free when the two balls cover its length; otherwise the
  /// arc is bisected with exact checks. collision_violation = Σ max(0, r - d_field) over the samples
  /// (a smooth measure for the search) + the depth of every exact collision found.
  /// With EvaluationDepth::until_infeasible a trajectory above a_max skips the objectives and the collision
  /// certification (about a quarter of NSGA-II's children late in a plan), and the acceleration search asks only
  /// whether a_max is exceeded (detail::AccelerationPurpose::feasibility): a feasible trajectory gets the
  /// complete evaluation's objectives and violations, but its max_acceleration is located precisely only from
  /// 0.9 a_max up (below, an estimate no higher than the complete one).
  TrajectoryEvaluation evaluate(const double* z, EvaluationDepth depth = EvaluationDepth::complete) const;
  TrajectoryEvaluation evaluate(const std::vector<double>& z) const { return evaluate(z.data()); }

  std::vector<ControlPoint> controlPoints(const double* z) const;
  Trajectory trajectory(const double* z) const;

 private:
  TrajectoryProblemDefinition def_;
  DesignVectorLayout layout_;
  std::shared_ptr<const BasisTable> table_;
  std::vector<double> lower_, upper_;
  double sdf_weight_, zone_weight_;  // normalised k_a, k_b
  std::vector<Box3> zone_reach_;     // each zone's bounds grown by zone_radius: outside, its cost is 0
  /// Each zone's frame for its signed distance (OrientedBox::signedDistance), 15 doubles per zone for the
  /// evaluator's vector lanes: the centre, the rotation's three columns, the half extents.
  std::vector<double> zone_frames_;
};

}  // namespace arena
