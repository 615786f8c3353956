#include "arena/mission/mission.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "arena/core/error.hpp"
#include "arena/init/rrt_rope.hpp"

namespace arena {
namespace {

constexpr int kTimingSamples = 2000;  // rows of a flown trajectory's time table (as the dense check)
constexpr int kGuideSamples = 200;    // rows of a warm-start guide path

/// A trajectory being flown: its time rule tabulated, with the cumulative energy (eq. energy_cost).
class TimedTrajectory {
 public:
  TimedTrajectory(const Trajectory& trajectory, double speed_floor, const EnergyModel& energy)
      : trajectory_(trajectory), speed_floor_(speed_floor) {
    const SampledTrajectory s = trajectory.sample(kTimingSamples, speed_floor);
    t_.reserve(s.samples.size());
    for (std::size_t j = 0; j < s.samples.size(); ++j) {
      const auto& x = s.samples[j];
      t_.push_back(x.t);
      u_.push_back(x.u);
      double e = 0;
      if (j > 0) {
        const auto& w = s.samples[j - 1];
        const Vec3 chord = x.position - w.position;
        if (chord.squaredNorm() > 0) e = energy.power(chord, 0.5 * (w.speed + x.speed)) * (x.t - w.t);
      }
      energy_.push_back((j ? energy_.back() : 0.0) + e);
    }
  }
  double duration() const { return t_.back(); }

  /// The state at local time tau (clamped to the trajectory), t = tau.
  TrajectorySample at(double tau) const {
    const auto [j, f] = locate(tau);
    TrajectorySample s = trajectory_.state(u_[j] + f * (u_[j + 1] - u_[j]), speed_floor_);
    s.t = std::clamp(tau, 0.0, duration());
    return s;
  }
  /// Energy from local time tau to the end (J).
  double restEnergy(double tau) const {
    const auto [j, f] = locate(tau);
    return energy_.back() - (energy_[j] + f * (energy_[j + 1] - energy_[j]));
  }

 private:
  std::pair<std::size_t, double> locate(double tau) const {
    tau = std::clamp(tau, 0.0, duration());
    std::size_t j = std::upper_bound(t_.begin(), t_.end(), tau) - t_.begin();
    j = std::clamp<std::size_t>(j, 1, t_.size() - 1) - 1;
    const double span = t_[j + 1] - t_[j];
    return {j, span > 0 ? std::clamp((tau - t_[j]) / span, 0.0, 1.0) : 0.0};
  }
  Trajectory trajectory_;
  double speed_floor_;
  std::vector<double> t_, u_, energy_;
};

/// The telemetry sample in force at t: the last at or before t, the first before it.
const TelemetrySample& sampleAt(const std::vector<TelemetrySample>& telemetry, double t) {
  auto it = std::upper_bound(telemetry.begin(), telemetry.end(), t,
                             [](double v, const TelemetrySample& s) { return v < s.time_s; });
  return it == telemetry.begin() ? telemetry.front() : *(it - 1);
}

void validate(const MissionSettings& s) {
  require(s.control_step_s > 0 && std::isfinite(s.control_step_s), "mission.control_step_s", s.control_step_s,
          "must be positive");
  require(s.replan_period_s >= 0 && std::isfinite(s.replan_period_s), "mission.replan_period_s", s.replan_period_s,
          "must be >= 0");
  require(s.risk_threshold > 0 && std::isfinite(s.risk_threshold), "mission.risk_threshold", s.risk_threshold,
          "must be positive");
  require(s.min_remaining_m >= 0 && std::isfinite(s.min_remaining_m), "mission.min_remaining_m", s.min_remaining_m,
          "must be >= 0");
  require(s.replan_generations >= 1, "mission.replan_generations", s.replan_generations, "must be >= 1");
  require(std::isfinite(s.return_speed), "mission.return_speed", s.return_speed, "must be finite");
}

/// The risk that moved most since `last`, if by more than `threshold`; empty otherwise.
std::string riskTrigger(const MissionRisks& now, const MissionRisks& last, double threshold) {
  const std::pair<double, const char*> moves[] = {{std::abs(now.wind - last.wind), "wind"},
                                                  {std::abs(now.communication - last.communication), "communication"},
                                                  {std::abs(now.localization - last.localization), "localization"},
                                                  {std::abs(now.battery - last.battery), "battery"}};
  const auto* most = std::max_element(std::begin(moves), std::end(moves),
                                      [](const auto& a, const auto& b) { return a.first < b.first; });
  return most->first > threshold ? std::string("risk:") + most->second : std::string();
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

std::vector<std::vector<ControlPoint>> warmStartPaths(const std::vector<PlannedTrajectory>& front, std::size_t chosen,
                                                    const Waypoint& here, double speed_floor, std::size_t max_count) {
  std::vector<std::size_t> order{chosen};
  for (std::size_t i = 0; i < front.size(); ++i)
    if (i != chosen) order.push_back(i);
  std::vector<std::vector<ControlPoint>> guides;
  for (std::size_t i : order) {
    if (guides.size() >= max_count) break;
    const SampledTrajectory s = front[i].trajectory.sample(kGuideSamples, speed_floor);
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t j = 0; j < s.samples.size(); ++j) {
      const double d = (s.samples[j].position - here.position).squaredNorm();
      if (d < best) best = d, nearest = j;
    }
    std::vector<ControlPoint> guide{{here.position, here.speed, 1.0}};
    for (std::size_t j = nearest + 1; j < s.samples.size(); ++j)
      guide.push_back({s.samples[j].position, s.samples[j].speed, 1.0});
    if (guide.size() >= 2) guides.push_back(std::move(guide));
  }
  return guides;
}

double polylineEnergy(const std::vector<Vec3>& points, const EnergyModel& energy, double speed) {
  require(speed > 0 && std::isfinite(speed), "return speed", speed, "must be positive");
  double e = 0;
  for (std::size_t k = 1; k < points.size(); ++k) {
    const Vec3 chord = points[k] - points[k - 1];
    if (chord.norm() > 0) e += energy.power(chord, speed) * chord.norm() / speed;
  }
  return e;
}

namespace {

void recordSpread(const std::vector<PlannedTrajectory>& front, MissionReplan& r) {
  const TrajectoryMetrics& first = front.front().metrics;
  std::array<double, 2>& clearance = r.front_min_clearance_m;
  std::array<double, 2>& duration = r.front_duration_s;
  clearance = {first.min_clearance_m, first.min_clearance_m};
  duration = {first.duration_s, first.duration_s};
  for (const PlannedTrajectory& t : front) {
    clearance = {std::min(clearance[0], t.metrics.min_clearance_m), std::max(clearance[1], t.metrics.min_clearance_m)};
    duration = {std::min(duration[0], t.metrics.duration_s), std::max(duration[1], t.metrics.duration_s)};
  }
}

/// The flown path's exact distance to the nearest occupied voxel, capped at the field's reach: its minimum over
/// the path's segments and its mean over the states.
void recordFlownClearance(const Environment& env, const std::vector<FlownState>& flown, MissionSummary& m) {
  const double cap = env.settings().field_max_distance;
  m.min_clearance_m = flown.size() == 1 ? env.exactClearance(flown[0].position, cap) : cap;
  for (std::size_t k = 1; k < flown.size(); ++k)
    m.min_clearance_m = std::min(m.min_clearance_m, env.exactSegmentClearance(flown[k - 1].position, flown[k].position, cap));
  m.mean_clearance_m = 0;
  for (const FlownState& f : flown) m.mean_clearance_m += env.exactClearance(f.position, cap);
  m.mean_clearance_m /= static_cast<double>(flown.size());
}

/// The return home (goal -> start) for the energy still needed: a rope path (a straight line without one) flown
/// at the return speed.
double returnHomeEnergy(const PlanningProblem& problem, const PlannerSettings& first, const MissionSettings& settings) {
  const double return_speed = settings.return_speed > 0 ? settings.return_speed : problem.limits.max_speed;
  RopeSettings rope;
  rope.node_spacing = first.node_spacing;
  rope.seed = first.seed;
  const RopePath home = planRopePath(*problem.environment, problem.goal.position, problem.start.position, rope);
  const std::vector<Vec3> path =
      home.status == SeedStatus::ok ? home.nodes : std::vector<Vec3>{problem.goal.position, problem.start.position};
  return polylineEnergy(path, problem.energy, return_speed);
}

/// What a planner without risk estimation would have flown: the same front selected with zero risks.
TrajectoryMetrics calmChoice(const std::vector<PlannedTrajectory>& front, const MissionSettings& settings) {
  return front[selectTrajectory(front, {}, settings.base_coefficients, settings.selection).index].metrics;
}

/// A replan's outcome copied from its plan.
void recordPlan(const PlanResult& result, MissionReplan& r) {
  r.status = result.status;
  r.reason = result.reason;
  r.generations_run = result.generations_run;
  r.timing = result.timing;
  r.front_size = result.pareto.size();
}

/// The simulated flight: the trajectory being flown, its front, and when the last plan was made.
class MissionFlight {
 public:
  MissionFlight(const PlanningProblem& problem, const PlannerSettings& first,
                const std::vector<TelemetrySample>& telemetry, const MissionSettings& settings, MissionResult& out)
      : problem_(problem), first_(first), telemetry_(telemetry), settings_(settings), out_(out),
        floor_(problem.limits.min_speed) {}

  /// The first plan. Its battery risk needs the selected trajectory, which needs the vote: vote with the state of
  /// charge alone, then once more with the selection's energy. False when the plan has no front.
  bool planFirst() {
    MissionReplan start;
    start.t = 0;
    start.trigger = "start";
    start.start = problem_.start;
    const TelemetrySample& sample0 = sampleAt(telemetry_, 0.0);
    start.risks = estimateRisks(sample0, settings_.risks);
    PlanResult result = plan(problem_, first_);
    recordPlan(result, start);
    if (result.pareto.empty()) {
      out_.replans.push_back(start);
      out_.first_plan = std::move(result);
      return false;
    }
    Selection sel = selectTrajectory(result.pareto, start.risks, settings_.base_coefficients, settings_.selection);
    start.risks = estimateRisks(sample0, settings_.risks,
                                result.pareto[sel.index].metrics.energy_J + out_.summary.return_home_J);
    sel = selectTrajectory(result.pareto, start.risks, settings_.base_coefficients, settings_.selection);
    start.adopted = true;
    start.selected = sel.index;
    start.coefficients = sel.coefficients;
    start.chosen = result.pareto[sel.index];
    out_.first_selection = sel;
    recordSpread(result.pareto, start);
    start.calm_choice = calmChoice(result.pareto, settings_);
    out_.replans.push_back(start);

    out_.first_plan = result;
    front_ = std::move(result.pareto);
    chosen_ = sel.index;
    flying_ = std::make_unique<TimedTrajectory>(front_[chosen_].trajectory, floor_, problem_.energy);
    last_risks_ = start.risks;
    record(0.0, flying_->at(0.0), start.risks, flying_->restEnergy(0.0) + out_.summary.return_home_J);
    return true;
  }

  /// Flies the trajectory at the control step, replanning on the way, until the goal (or a guard time: every plan
  /// ends at the goal).
  void fly() {
    const double dt = settings_.control_step_s;
    const double max_time = 100.0 * flying_->duration() + 3600.0;
    for (int step = 1;; ++step) {
      double t = step * dt;
      double tau = t - plan_start_t_;
      const bool arriving = tau >= flying_->duration();
      if (arriving) {
        tau = flying_->duration();
        t = plan_start_t_ + tau;
      }
      const TrajectorySample state = flying_->at(tau);
      const double needed = flying_->restEnergy(tau) + out_.summary.return_home_J;
      const MissionRisks risks = estimateRisks(sampleAt(telemetry_, t), settings_.risks, needed);
      record(t, state, risks, needed);
      if (arriving) {
        out_.summary.arrived = true;
        break;
      }
      if (t > max_time) break;
      const std::string trigger = replanTrigger(t, state, risks);
      if (!trigger.empty()) replan(t, state, risks, trigger);
    }
  }

 private:
  void record(double t, const TrajectorySample& s, const MissionRisks& risks, double needed) {
    FlownState f;
    f.t = t;
    f.position = s.position;
    f.velocity = s.velocity;
    f.speed = s.speed;
    f.plan = plan_index_;
    f.risks = risks;
    f.energy_needed_J = needed;
    out_.flown.push_back(f);
  }

  /// Why to replan now, empty for not: a risk moved by more than the threshold since the last plan, or the
  /// period is over; never closer to the goal than min_remaining_m.
  std::string replanTrigger(double t, const TrajectorySample& state, const MissionRisks& risks) const {
    std::string trigger = riskTrigger(risks, last_risks_, settings_.risk_threshold);
    if (trigger.empty() && settings_.replan_period_s > 0 && t - last_attempt_t_ >= settings_.replan_period_s - 1e-9)
      trigger = "period";
    if (trigger.empty()) return trigger;
    if ((state.position - problem_.goal.position).norm() < settings_.min_remaining_m) return std::string();
    return trigger;
  }

  /// A replan from the current state with the replan budget, warm-started from the front being flown; a front
  /// that comes back is voted with the current risks and its choice flown from now on.
  void replan(double t, const TrajectorySample& state, const MissionRisks& risks, const std::string& trigger) {
    MissionReplan r;
    r.t = t;
    r.trigger = trigger;
    r.risks = risks;
    r.start = {state.position, std::clamp(state.speed, 0.0, problem_.limits.max_speed)};
    if (state.velocity.norm() > 1e-6) r.start_direction = state.velocity.normalized();
    PlanningProblem p = problem_;
    p.start = r.start;
    p.start_direction = r.start_direction;
    PlannerSettings s = first_;
    s.generations = settings_.replan_generations;
    s.stall_generations = settings_.stall_generations;
    s.stall_tolerance = settings_.stall_tolerance;
    s.seed = first_.seed + static_cast<std::uint64_t>(out_.replans.size());
    if (settings_.warm_start)
      s.warm_start =
          warmStartPaths(front_, chosen_, r.start, floor_, static_cast<std::size_t>(std::max(0, s.population - 1)));
    r.warm = !s.warm_start.empty();
    r.warm_designs = static_cast<int>(s.warm_start.size());
    last_attempt_t_ = t;
    last_risks_ = risks;
    try {
      PlanResult replanned = plan(p, s);
      recordPlan(replanned, r);
      if (!replanned.pareto.empty()) {
        const Selection vote =
            selectTrajectory(replanned.pareto, risks, settings_.base_coefficients, settings_.selection);
        r.adopted = true;
        r.selected = vote.index;
        r.coefficients = vote.coefficients;
        r.chosen = replanned.pareto[vote.index];
        recordSpread(replanned.pareto, r);
        r.calm_choice = calmChoice(replanned.pareto, settings_);
        front_ = std::move(replanned.pareto);
        chosen_ = vote.index;
        flying_ = std::make_unique<TimedTrajectory>(front_[chosen_].trajectory, floor_, problem_.energy);
        plan_start_t_ = t;
        plan_index_ = static_cast<int>(out_.replans.size());
      }
    } catch (const InvalidInput& e) {
      // The current state cannot start a plan (e.g. too few rope nodes near the goal): keep flying.
      r.status = PlanStatus::no_path;
      r.reason = e.what();
    }
    out_.replans.push_back(std::move(r));
  }

  const PlanningProblem& problem_;
  const PlannerSettings& first_;
  const std::vector<TelemetrySample>& telemetry_;
  const MissionSettings& settings_;
  MissionResult& out_;
  const double floor_;
  std::vector<PlannedTrajectory> front_;
  std::size_t chosen_ = 0;
  std::unique_ptr<TimedTrajectory> flying_;
  int plan_index_ = 0;
  double plan_start_t_ = 0;  ///< mission time at which the flown trajectory started
  double last_attempt_t_ = 0;
  MissionRisks last_risks_;
};

/// The planning times: the mean over every plan, the median over the replans after the first.
void recordPlanningTimes(const std::vector<MissionReplan>& replans, MissionSummary& m) {
  std::vector<double> replan_ms;
  double all_ms = 0;
  for (std::size_t i = 0; i < replans.size(); ++i) {
    all_ms += replans[i].timing.total_ms;
    if (i > 0) {
      ++m.replans;
      m.adopted += replans[i].adopted;
      replan_ms.push_back(replans[i].timing.total_ms);
    }
  }
  m.mean_planning_ms = all_ms / replans.size();
  m.median_replan_ms = median(replan_ms);
}

/// The flown path's length, energy (eq. energy_cost over the flown states), largest step and largest turn.
void recordFlownPath(const std::vector<FlownState>& flown, const EnergyModel& energy, const VehicleLimits& limits,
                     MissionSummary& m) {
  for (std::size_t k = 1; k < flown.size(); ++k) {
    const FlownState& a = flown[k - 1];
    const FlownState& b = flown[k];
    const Vec3 chord = b.position - a.position;
    const double step_dt = b.t - a.t;
    m.length_m += chord.norm();
    if (chord.squaredNorm() > 0) m.energy_J += energy.power(chord, 0.5 * (a.speed + b.speed)) * step_dt;
    m.max_step_m = std::max(m.max_step_m, chord.norm());
    if (step_dt > 0) m.max_step_ratio = std::max(m.max_step_ratio, chord.norm() / (limits.max_speed * step_dt));
    // Turns at low speed (taking off, stopping at the goal) are not discontinuities: only above v_max / 4.
    const double fast = 0.25 * limits.max_speed;
    if (a.velocity.norm() >= fast && b.velocity.norm() >= fast) {
      const double c = std::clamp(a.velocity.normalized().dot(b.velocity.normalized()), -1.0, 1.0);
      m.max_direction_change_deg = std::max(m.max_direction_change_deg, std::acos(c) * 180.0 / 3.14159265358979323846);
    }
  }
}

}  // namespace

MissionResult flyMission(const PlanningProblem& problem, const PlannerSettings& first,
                         const std::vector<TelemetrySample>& telemetry, const MissionSettings& settings) {
  validate(settings);
  require(!telemetry.empty(), "telemetry", "empty", "a mission needs at least one telemetry sample");
  require(problem.environment != nullptr, "environment", "null", "a mission needs an environment");
  MissionResult out;
  out.summary.return_home_J = returnHomeEnergy(problem, first, settings);
  MissionFlight flight(problem, first, telemetry, settings, out);
  if (!flight.planFirst()) return out;
  flight.fly();

  MissionSummary& m = out.summary;
  m.duration_s = out.flown.back().t;
  recordPlanningTimes(out.replans, m);
  recordFlownClearance(*problem.environment, out.flown, m);
  recordFlownPath(out.flown, problem.energy, problem.limits, m);
  return out;
}

}  // namespace arena
