#include "arena/io/mission_io.hpp"

#include <sstream>

#include <nlohmann/json.hpp>

#include "arena/format/csv.hpp"
#include "format/json_document.hpp"
#include "io/selection_json.hpp"

namespace arena {
namespace {

using nlohmann::json;

json vec(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
json risksJson(const MissionRisks& r) {
  return {{"wind", r.wind}, {"communication", r.communication}, {"localization", r.localization}, {"battery", r.battery}};
}
json coefficientsJson(const VotingCoefficients& k) {
  return {{"time", k.time}, {"safety", k.safety}, {"energy", k.energy}};
}
json metricsJson(const TrajectoryMetrics& m) {
  return {{"duration_s", m.duration_s}, {"length_m", m.length_m}, {"energy_J", m.energy_J},
          {"min_clearance_m", m.min_clearance_m}, {"mean_clearance_m", m.mean_clearance_m},
          {"max_speed_mps", m.max_speed_mps}, {"max_accel_mps2", m.max_accel_mps2},
          {"collision_free", m.collision_free}};
}
json mappingJson(const RiskMapping& m) {
  json points = json::array();
  for (const auto& [x, r] : m.breakpoints()) points.push_back({x, r});
  return points;
}

json missionObject(const MissionRecord& rec) {
  const MissionResult& r = *rec.mission;
  const MissionSettings& s = *rec.settings;
  const double floor = rec.scenario->limits.min_speed;
  const RiskEstimatorSettings& m = s.risks;
  json doc;
  doc["telemetry"] = rec.telemetry_file;
  doc["settings"] = {
      {"control_step_s", s.control_step_s}, {"replan_period_s", s.replan_period_s},
      {"risk_threshold", s.risk_threshold}, {"min_remaining_m", s.min_remaining_m}, {"warm_start", s.warm_start},
      {"replan_generations", s.replan_generations}, {"stall_generations", s.stall_generations},
      {"stall_tolerance", s.stall_tolerance}, {"return_speed", s.return_speed},
      {"mappings",
       {{"wind_speed", mappingJson(m.wind_speed)}, {"wind_gust", mappingJson(m.wind_gust)},
        {"motor_saturation", mappingJson(m.motor_saturation)}, {"link_rate", mappingJson(m.link_rate)},
        {"packet_loss", mappingJson(m.packet_loss)}, {"gps_satellites", mappingJson(m.gps_satellites)},
        {"hdop", mappingJson(m.hdop)}, {"battery_soc", mappingJson(m.battery_soc)},
        {"energy_ratio", mappingJson(m.energy_margin)}}},
      {"base_coefficients", coefficientsJson(s.base_coefficients)},
      {"selection", toString(s.selection)}};
  const MissionSummary& sum = r.summary;
  doc["summary"] = {{"arrived", sum.arrived}, {"duration_s", sum.duration_s}, {"length_m", sum.length_m},
                    {"energy_J", sum.energy_J}, {"replans", sum.replans}, {"adopted", sum.adopted},
                    {"max_step_m", sum.max_step_m}, {"max_step_ratio", sum.max_step_ratio},
                    {"max_direction_change_deg", sum.max_direction_change_deg},
                    {"return_home_J", sum.return_home_J}, {"min_clearance_m", sum.min_clearance_m},
                    {"mean_clearance_m", sum.mean_clearance_m}, {"mean_planning_ms", sum.mean_planning_ms},
                    {"median_replan_ms", sum.median_replan_ms}};
  json replans = json::array();
  for (const auto& p : r.replans) {
    json j = {{"t", p.t},
              {"trigger", p.trigger},
              {"risks", risksJson(p.risks)},
              {"coefficients", selectionCoefficientsJson(p.coefficients, s.selection)},
              {"start", {{"position", vec(p.start.position)}, {"speed", p.start.speed}}},
              {"start_direction", vec(p.start_direction)},
              {"status", toString(p.status)},
              {"reason", p.reason},
              {"adopted", p.adopted},
              {"warm", p.warm},
              {"warm_designs", p.warm_designs},
              {"front_size", p.front_size},
              {"front_spread",
               {{"min_clearance_m", {p.front_min_clearance_m[0], p.front_min_clearance_m[1]}},
                {"duration_s", {p.front_duration_s[0], p.front_duration_s[1]}}}},
              {"generations_run", p.generations_run},
              {"planning_ms", p.timing.total_ms},
              {"timing_ms",
               {{"seeding", p.timing.seeding_ms}, {"optimisation", p.timing.optimisation_ms},
                {"verification", p.timing.verification_ms}, {"total", p.timing.total_ms}}}};
    if (p.chosen) {
      json rows = json::array();
      for (const auto& x : p.chosen->trajectory.sample(rec.trajectory_samples, floor).samples)
        rows.push_back({x.t, x.position.x(), x.position.y(), x.position.z(), x.speed});
      json cps = json::array();
      for (const auto& c : p.chosen->trajectory.controlPoints())
        cps.push_back({c.position.x(), c.position.y(), c.position.z(), c.speed, c.weight});
      j["selected"] = p.selected;
      j["chosen"] = {{"objectives",
                      {{"time", p.chosen->evaluation.time}, {"safety", p.chosen->evaluation.safety},
                       {"energy", p.chosen->evaluation.energy}}},
                     {"metrics", metricsJson(p.chosen->metrics)},
                     {"nurbs",
                      {{"degree", p.chosen->trajectory.degree()}, {"knots", p.chosen->trajectory.curve().knots()},
                       {"control_points", cps}}},
                     {"samples", rows}};
      j["calm_choice"] = {{"metrics", metricsJson(p.calm_choice)}};
    }
    replans.push_back(std::move(j));
  }
  doc["replans"] = std::move(replans);
  json rows = json::array();
  for (const auto& f : r.flown)
    rows.push_back({f.t, f.position.x(), f.position.y(), f.position.z(), f.velocity.x(), f.velocity.y(),
                    f.velocity.z(), f.speed, f.plan, f.risks.wind, f.risks.communication, f.risks.localization,
                    f.risks.battery, f.energy_needed_J});
  doc["flown"] = {{"columns", {"t", "x", "y", "z", "vx", "vy", "vz", "speed", "plan", "wind", "communication",
                               "localization", "battery", "energy_needed_J"}},
                  {"rows", std::move(rows)}};
  return doc;
}

}  // namespace

std::string missionJson(const MissionRecord& record) { return missionObject(record).dump(1) + "\n"; }

std::string resultWithMissionJson(const PlanRecord& first_plan, const MissionRecord& mission) {
  json doc = json::parse(resultJson(first_plan));
  doc["mission"] = missionObject(mission);
  return doc.dump(1) + "\n";
}

std::string flownPathCsv(const MissionResult& mission) {
  std::ostringstream out;
  out << "t,x,y,z,vx,vy,vz,speed,plan,wind,communication,localization,battery,energy_needed_J\n";
  for (const auto& f : mission.flown) {
    out << formatNumber(f.t) << ',' << formatNumber(f.position.x()) << ',' << formatNumber(f.position.y()) << ','
        << formatNumber(f.position.z()) << ',' << formatNumber(f.velocity.x()) << ','
        << formatNumber(f.velocity.y()) << ',' << formatNumber(f.velocity.z()) << ',' << formatNumber(f.speed)
        << ',' << f.plan << ',' << formatNumber(f.risks.wind) << ',' << formatNumber(f.risks.communication)
        << ',' << formatNumber(f.risks.localization) << ',' << formatNumber(f.risks.battery) << ','
        << formatNumber(f.energy_needed_J) << '\n';
  }
  return out.str();
}

}  // namespace arena
