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
  const Trajectory& trajectory() const { return trajectory_; }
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

}  // namespace

MissionResult flyMission(const PlanningProblem& problem, const PlannerSettings& first,
                         const std::vector<TelemetrySample>& telemetry, const MissionSettings& settings) {
  validate(settings);
  require(!telemetry.empty(), "telemetry", "empty", "a mission needs at least one telemetry sample");
  require(problem.environment != nullptr, "environment", "null", "a mission needs an environment");
  const VehicleLimits& limits = problem.limits;
  const double floor = limits.min_speed;
  MissionResult out;

  // The return home (goal -> start) for the energy still needed: a rope path flown at the return speed.
  const double return_speed = settings.return_speed > 0 ? settings.return_speed : limits.max_speed;
  {
    RopeSettings rope;
    rope.node_spacing = first.node_spacing;
    rope.seed = first.seed;
    const RopePath home = planRopePath(*problem.environment, problem.goal.position, problem.start.position, rope);
    const std::vector<Vec3> path = home.status == SeedStatus::ok
                                       ? home.nodes
                                       : std::vector<Vec3>{problem.goal.position, problem.start.position};
    out.summary.return_home_J = polylineEnergy(path, problem.energy, return_speed);
  }

  // The first plan. Its battery risk needs the selected trajectory, which needs the vote: vote with the state
  // of charge alone, then once more with the selection's energy.
  MissionReplan start;
  start.t = 0;
  start.trigger = "start";
  start.start = problem.start;
  const TelemetrySample& sample0 = sampleAt(telemetry, 0.0);
  start.risks = estimateRisks(sample0, settings.risks);
  PlanResult result = plan(problem, first);
  start.status = result.status;
  start.reason = result.reason;
  start.generations_run = result.generations_run;
  start.timing = result.timing;
  start.front_size = result.pareto.size();
  if (result.pareto.empty()) {
    out.replans.push_back(start);
    out.first_plan = std::move(result);
    return out;
  }
  Selection sel = selectTrajectory(result.pareto, start.risks, settings.base_coefficients, settings.selection);
  start.risks = estimateRisks(sample0, settings.risks,
                              result.pareto[sel.index].metrics.energy_J + out.summary.return_home_J);
  sel = selectTrajectory(result.pareto, start.risks, settings.base_coefficients, settings.selection);
  start.adopted = true;
  start.selected = sel.index;
  start.coefficients = sel.coefficients;
  start.chosen = result.pareto[sel.index];
  out.first_selection = sel;
  // What a planner without risk estimation would have flown: the same front selected with zero risks.
  const auto calmChoice = [&](const std::vector<PlannedTrajectory>& front) {
    return front[selectTrajectory(front, {}, settings.base_coefficients, settings.selection).index].metrics;
  };
  recordSpread(result.pareto, start);
  start.calm_choice = calmChoice(result.pareto);
  out.replans.push_back(start);

  out.first_plan = result;
  std::vector<PlannedTrajectory> front = std::move(result.pareto);
  std::size_t chosen = sel.index;
  auto flying = std::make_unique<TimedTrajectory>(front[chosen].trajectory, floor, problem.energy);
  int plan_index = 0;
  double plan_start_t = 0;  // mission time at which the flown trajectory started
  double last_attempt_t = 0;
  MissionRisks last_risks = start.risks;

  auto record = [&](double t, const TrajectorySample& s, const MissionRisks& risks, double needed) {
    FlownState f;
    f.t = t;
    f.position = s.position;
    f.velocity = s.velocity;
    f.speed = s.speed;
    f.plan = plan_index;
    f.risks = risks;
    f.energy_needed_J = needed;
    out.flown.push_back(f);
  };
  record(0.0, flying->at(0.0), start.risks, flying->restEnergy(0.0) + out.summary.return_home_J);

  const double dt = settings.control_step_s;
  const double max_time = 100.0 * flying->duration() + 3600.0;  // a guard: every plan ends at the goal
  double t = 0;
  for (int step = 1;; ++step) {
    double t_next = step * dt;
    double tau = t_next - plan_start_t;
    const bool arriving = tau >= flying->duration();
    if (arriving) {
      tau = flying->duration();
      t_next = plan_start_t + tau;
    }
    t = t_next;
    const TrajectorySample state = flying->at(tau);
    const double needed = flying->restEnergy(tau) + out.summary.return_home_J;
    const MissionRisks risks = estimateRisks(sampleAt(telemetry, t), settings.risks, needed);
    record(t, state, risks, needed);
    if (arriving) {
      out.summary.arrived = true;
      break;
    }
    if (t > max_time) break;

    // Replan? Periodically, or when a risk moved by more than the threshold since the last plan.
    std::string trigger = riskTrigger(risks, last_risks, settings.risk_threshold);
    if (trigger.empty() && settings.replan_period_s > 0 && t - last_attempt_t >= settings.replan_period_s - 1e-9)
      trigger = "period";
    if (trigger.empty()) continue;
    if ((state.position - problem.goal.position).norm() < settings.min_remaining_m) continue;

    MissionReplan r;
    r.t = t;
    r.trigger = trigger;
    r.risks = risks;
    r.start = {state.position, std::clamp(state.speed, 0.0, limits.max_speed)};
    if (state.velocity.norm() > 1e-6) r.start_direction = state.velocity.normalized();
    PlanningProblem p = problem;
    p.start = r.start;
    p.start_direction = r.start_direction;
    PlannerSettings s = first;
    s.generations = settings.replan_generations;
    s.stall_generations = settings.stall_generations;
    s.stall_tolerance = settings.stall_tolerance;
    s.seed = first.seed + static_cast<std::uint64_t>(out.replans.size());
    if (settings.warm_start)
      s.warm_start = warmStartPaths(front, chosen, r.start, floor, static_cast<std::size_t>(std::max(0, s.population - 1)));
    r.warm = !s.warm_start.empty();
    r.warm_designs = static_cast<int>(s.warm_start.size());
    last_attempt_t = t;
    last_risks = risks;
    try {
      PlanResult replanned = plan(p, s);
      r.status = replanned.status;
      r.reason = replanned.reason;
      r.generations_run = replanned.generations_run;
      r.timing = replanned.timing;
      r.front_size = replanned.pareto.size();
      if (!replanned.pareto.empty()) {
        const Selection vote = selectTrajectory(replanned.pareto, risks, settings.base_coefficients, settings.selection);
        r.adopted = true;
        r.selected = vote.index;
        r.coefficients = vote.coefficients;
        r.chosen = replanned.pareto[vote.index];
        recordSpread(replanned.pareto, r);
        r.calm_choice = calmChoice(replanned.pareto);
        front = std::move(replanned.pareto);
        chosen = vote.index;
        flying = std::make_unique<TimedTrajectory>(front[chosen].trajectory, floor, problem.energy);
        plan_start_t = t;
        plan_index = static_cast<int>(out.replans.size());
      }
    } catch (const InvalidInput& e) {
      // The current state cannot start a plan (e.g. too few rope nodes near the goal): keep flying.
      r.status = PlanStatus::no_path;
      r.reason = e.what();
    }
    out.replans.push_back(std::move(r));
  }

  // Summary of the flown path.
  MissionSummary& m = out.summary;
  m.duration_s = out.flown.back().t;
  std::vector<double> replan_ms;
  double all_ms = 0;
  for (std::size_t i = 0; i < out.replans.size(); ++i) {
    all_ms += out.replans[i].timing.total_ms;
    if (i > 0) {
      ++m.replans;
      m.adopted += out.replans[i].adopted;
      replan_ms.push_back(out.replans[i].timing.total_ms);
    }
  }
  m.mean_planning_ms = all_ms / out.replans.size();
  m.median_replan_ms = median(replan_ms);
  recordFlownClearance(*problem.environment, out.flown, m);
  for (std::size_t k = 1; k < out.flown.size(); ++k) {
    const FlownState& a = out.flown[k - 1];
    const FlownState& b = out.flown[k];
    const Vec3 chord = b.position - a.position;
    const double step_dt = b.t - a.t;
    m.length_m += chord.norm();
    if (chord.squaredNorm() > 0) m.energy_J += problem.energy.power(chord, 0.5 * (a.speed + b.speed)) * step_dt;
    m.max_step_m = std::max(m.max_step_m, chord.norm());
    if (step_dt > 0) m.max_step_ratio = std::max(m.max_step_ratio, chord.norm() / (limits.max_speed * step_dt));
    // Turns at low speed (taking off, stopping at the goal) are not discontinuities: only above v_max / 4.
    const double fast = 0.25 * limits.max_speed;
    if (a.velocity.norm() >= fast && b.velocity.norm() >= fast) {
      const double c = std::clamp(a.velocity.normalized().dot(b.velocity.normalized()), -1.0, 1.0);
      m.max_direction_change_deg = std::max(m.max_direction_change_deg, std::acos(c) * 180.0 / 3.14159265358979323846);
    }
  }
  return out;
}

}  // namespace arena
