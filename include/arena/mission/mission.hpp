#pragma once
/// @file A simulated mission that adapts in flight (beyond the paper; docs/mission.md): fly the selected
/// trajectory in simulated time, feed the telemetry at its timestamps, estimate the risks, and replan from the
/// current state (position, speed, velocity direction) every `replan_period_s` or when a risk moved by more
/// than `risk_threshold`, each replan warm-started from the previous front shifted to the current state and
/// voted with the current risks.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "arena/mission/risk_estimator.hpp"
#include "arena/planner/planner.hpp"

namespace arena {

struct MissionSettings {
  double control_step_s = 0.1;   ///< simulated control step (s): the flown path's resolution, risks per step
  double replan_period_s = 10.0; ///< replan at least this often (s of mission time); 0: only on risk changes
  double risk_threshold = 0.1;   ///< replan when a risk moved by more than this since the last plan
  double min_remaining_m = 10.0; ///< no replan closer than this to the goal (straight-line distance, m)
  bool warm_start = true;        ///< seed replans with the previous front (besides RRT-Rope)
  /// The replans' optimiser budget (the first plan uses the scenario's settings): N_gen and an early stop
  /// once the front's extremes stop improving (PlannerSettings::stall_generations / stall_tolerance).
  int replan_generations = 400;
  int stall_generations = 25;
  double stall_tolerance = 1e-3;
  double return_speed = 0.0;     ///< m/s of the return home in the energy still needed; <= 0: max_speed
  RiskEstimatorSettings risks;
  VotingCoefficients base_coefficients;
  SelectionMethod selection = SelectionMethod::arena;  ///< the rule that picks each plan's trajectory
};

/// The vehicle at one control step.
struct FlownState {
  double t = 0.0;             ///< mission time, s
  Vec3 position = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
  double speed = 0.0;
  int plan = 0;               ///< index into MissionResult::replans of the trajectory being flown
  MissionRisks risks;         ///< estimated at this step
  double energy_needed_J = 0; ///< rest of the trajectory + return home
};

struct MissionReplan {
  double t = 0.0;                  ///< mission time of the replan
  std::string trigger;             ///< "start", "period" or "risk:<name>"
  MissionRisks risks;
  VotingCoefficients coefficients;
  Waypoint start;                  ///< where the plan starts (the vehicle's position and speed)
  Vec3 start_direction = Vec3::Zero();
  PlanStatus status = PlanStatus::no_path;
  std::string reason;
  bool adopted = false;            ///< a front came back and its vote replaced the trajectory being flown
  bool warm = false;               ///< warm-started from the previous front
  int warm_designs = 0;
  std::size_t front_size = 0;
  std::size_t selected = 0;
  std::optional<PlannedTrajectory> chosen;  ///< set when adopted
  /// The same front voted with zero risks: what a planner without risk estimation would have flown.
  TrajectoryMetrics calm_choice;
  /// The front's range of minimum clearance (m) and duration (s): the alternatives the selection had.
  std::array<double, 2> front_min_clearance_m{}, front_duration_s{};
  int generations_run = 0;
  PlanTiming timing;               ///< of the plan (planning time: timing.total_ms)
};

struct MissionSummary {
  bool arrived = false;
  double duration_s = 0, length_m = 0, energy_J = 0;  ///< of the flown path
  int replans = 0, adopted = 0;                       ///< replans after the first plan
  double max_step_m = 0;         ///< largest distance between two consecutive flown states
  double max_step_ratio = 0;     ///< the largest of that distance / (speed bound over the step × step)
  /// Largest turn of the velocity between two consecutive states both faster than v_max / 4.
  double max_direction_change_deg = 0;
  double return_home_J = 0;      ///< energy of the return home (goal -> start) in the energy still needed
  /// The flown path's exact distance to the nearest occupied voxel: its minimum over the path's segments and its
  /// mean over the states, each capped at the distance field's max_distance.
  double min_clearance_m = 0, mean_clearance_m = 0;
  double mean_planning_ms = 0, median_replan_ms = 0;
};

struct MissionResult {
  PlanResult first_plan;               ///< the first plan in full (its front, timing, seed path)
  Selection first_selection;           ///< its vote with the risks at the start
  std::vector<FlownState> flown;
  std::vector<MissionReplan> replans;  ///< replans[0] is the first plan
  MissionSummary summary;
};

/// Energy (J) along a polyline flown at constant `speed` with the power model: Σ P(chord, speed) |chord| / speed.
double polylineEnergy(const std::vector<Vec3>& points, const EnergyModel& energy, double speed);

/// The warm start of a replan: the previous front shifted to the current state `here`. Each member from its
/// sample nearest to `here` on, that sample replaced by `here`; the trajectory being flown (`chosen`) first;
/// at most `max_count` paths (PlannerSettings::warm_start).
std::vector<std::vector<ControlPoint>> warmStartPaths(const std::vector<PlannedTrajectory>& front, std::size_t chosen,
                                                      const Waypoint& here, double speed_floor, std::size_t max_count);

/// Flies the mission. `problem` is the first plan's problem (its start is home), `first` the first plan's
/// settings; the replans use them with the MissionSettings budget. The telemetry is held between samples
/// (the sample in force at t is the last one at or before t; the first one before it). Throws InvalidInput
/// on bad settings or an empty telemetry; a first plan without a front is a result with no flown path.
MissionResult flyMission(const PlanningProblem& problem, const PlannerSettings& first,
                         const std::vector<TelemetrySample>& telemetry, const MissionSettings& settings);

}  // namespace arena
