// Generates the report's shared test data (not a test itself; run by hand, output committed):
//   make_report_data vote-vectors OUT.json   tests/data/vote_vectors.json: random (front, risks, base
//                                            coefficients) cases with the answers of the C++ paper vote
//                                            ("cases") and of the C++ arena selection ("arena_cases")
//   make_report_data fixture MAP.bt OUT.json  tests/data/report/fixture_result.json: a small real plan on
//                                            map_test_3 (RRT-Rope + NSGA-II, dense check, the arena
//                                            selection) in the format of docs/result-schema.md
// Deterministic: every draw comes from std::mt19937_64 with a fixed seed and a portable mapping to [0, 1).
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "arena/core/error.hpp"
#include "arena/environment/environment.hpp"
#include "arena/environment/octomap_io.hpp"
#include "arena/init/rrt_rope.hpp"
#include "arena/objectives/dense_check.hpp"
#include "arena/objectives/trajectory_evaluator.hpp"
#include "arena/optimize/nsga2.hpp"
#include "arena/select/vote.hpp"

namespace {

using namespace arena;
using nlohmann::json;

// Portable uniform draws (std::uniform_real_distribution differs between standard libraries).
struct Draw {
  std::mt19937_64 rng;
  explicit Draw(std::uint64_t seed) : rng(seed) {}
  double unit() { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }
  int integer(int lo, int hi) { return lo + static_cast<int>(rng() % static_cast<std::uint64_t>(hi - lo + 1)); }
  double gauss() {  // Box-Muller
    const double a = 1.0 - unit(), b = unit();
    return std::sqrt(-2.0 * std::log(a)) * std::cos(6.283185307179586 * b);
  }
};

// A risk: mostly continuous, sometimes exactly 0, 1 or a slider-like step of 0.01.
double drawRisk(Draw& d) {
  const double kind = d.unit();
  if (kind < 0.15) return 0.0;
  if (kind < 0.25) return 1.0;
  if (kind < 0.45) return d.integer(0, 100) / 100.0;
  return d.unit();
}

json risksJson(const MissionRisks& r) {
  return {{"wind", r.wind}, {"communication", r.communication}, {"localization", r.localization},
          {"battery", r.battery}};
}

json baseJson(const VotingCoefficients& b) { return {{"time", b.time}, {"safety", b.safety}, {"energy", b.energy}}; }

// The arena selection's cases ("arena_cases"): fronts of members with the optimiser's objectives and the
// dense check's metrics, of several kinds, each with the C++ answer (arenaCoefficients, the four cost
// vectors of arenaVote, its scores and its selection). Drawn from their own seed, after the paper cases.
json arenaVoteCases() {
  Draw d(20251225);
  // The kinds, in order, with how many cases of each.
  const std::vector<std::pair<std::string, int>> kinds = {
      {"random", 60},                  // continuous metrics, fronts of 1 to 14
      {"quantised", 30},               // every quantity on a coarse grid: ties everywhere
      {"min_clearance_ties", 30},      // members share the minimum clearance: the mean clearance decides
      {"duration_ties", 15},           // members share the duration: the energy decides c_T
      {"time_energy_together", 15},    // energy rises with duration (constant power): c_T and c_E agree
      {"all_equal", 8},                // every member the same: all costs 0, the first member wins
      {"single", 8},                   // one member
      {"risk_extremes", 24},           // each risk at 0 or 1 (all 0, all 1, one at 1, the others at 0, ...)
  };
  json cases = json::array();
  for (const auto& [kind, count] : kinds) {
    for (int c = 0; c < count; ++c) {
      const int n = kind == "single" ? 1 : kind == "all_equal" ? d.integer(2, 9) : c < 2 ? 2 + c : d.integer(2, 14);
      std::vector<VoteCandidate> front(static_cast<std::size_t>(n));
      const auto grid = [&](double lo, double hi, int steps) { return lo + (hi - lo) * d.integer(0, steps) / steps; };
      const auto draw = [&](VoteCandidate& m, bool quantised) {
        m.objectives = quantised ? std::array<double, 3>{grid(40, 120, 3), grid(0.05, 0.6, 3), grid(1e5, 4e5, 3)}
                                 : std::array<double, 3>{40 + 80 * d.unit(), 0.05 + 0.55 * d.unit(), 1e5 + 3e5 * d.unit()};
        m.duration_s = quantised ? grid(40, 120, 3) : 40 + 80 * d.unit();
        m.energy_J = quantised ? grid(1e5, 4e5, 3) : 1e5 + 3e5 * d.unit();
        m.min_clearance_m = quantised ? grid(0.5, 4.5, 4) : 0.5 + 4 * d.unit();
        m.mean_clearance_m = m.min_clearance_m + (quantised ? grid(0.5, 3.5, 3) : 0.5 + 3 * d.unit());
      };
      for (VoteCandidate& m : front) draw(m, kind == "quantised");
      if (kind == "min_clearance_ties") {
        // Two to four shared minimum clearances; the means stay distinct (drawn).
        const int levels = d.integer(1, std::min(3, n - 1));
        std::vector<double> shared(static_cast<std::size_t>(levels));
        for (double& v : shared) v = 0.5 + 4 * d.unit();
        for (VoteCandidate& m : front) {
          m.min_clearance_m = shared[static_cast<std::size_t>(d.integer(0, levels - 1))];
          m.mean_clearance_m = m.min_clearance_m + 0.5 + 3 * d.unit();
        }
      } else if (kind == "duration_ties") {
        const double a = 40 + 80 * d.unit(), b = 40 + 80 * d.unit();
        for (VoteCandidate& m : front) m.duration_s = d.unit() < 0.5 ? a : b;
      } else if (kind == "time_energy_together") {
        const double power = 2000 + 2000 * d.unit();
        for (VoteCandidate& m : front) {
          m.energy_J = power * m.duration_s;
          m.objectives[0] = m.duration_s;
          m.objectives[2] = m.energy_J;
        }
      } else if (kind == "all_equal") {
        for (VoteCandidate& m : front) m = front[0];
      }
      // Now and then a member is an exact copy of another: a tie in the score, the smaller index wins.
      if (n >= 3 && kind != "all_equal" && d.unit() < 0.2) front[static_cast<std::size_t>(n - 1)] = front[1];

      MissionRisks risks;
      VotingCoefficients base, k;
      for (;;) {
        if (kind == "risk_extremes") {
          // c = 0..15: the 16 corners of the risk cube, in binary (wind the lowest bit); then 8 drawn corners.
          const int corner = c < 16 ? c : d.integer(0, 15);
          risks = {double(corner & 1), double((corner >> 1) & 1), double((corner >> 2) & 1), double((corner >> 3) & 1)};
        } else {
          risks = {drawRisk(d), drawRisk(d), drawRisk(d), drawRisk(d)};
        }
        const double pick = d.unit();
        if (pick < 0.25) {
          base = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
        } else {
          base = {d.unit(), d.unit(), d.unit()};
          if (pick < 0.4) (c % 3 == 0 ? base.time : c % 3 == 1 ? base.safety : base.energy) = 0.0;
        }
        try {
          k = arenaCoefficients(risks, base);
          break;
        } catch (const InvalidInput&) {
          // cannot happen with a drawn base (one coefficient at most is zeroed), kept for safety: draw again
        }
      }
      const ArenaCosts costs = arenaCosts(front);
      std::vector<double> scores;
      const std::size_t selected = arenaVote(front, k, &scores);
      json members = json::array();
      for (const VoteCandidate& m : front)
        members.push_back({{"objectives", {{"time", m.objectives[0]}, {"safety", m.objectives[1]}, {"energy", m.objectives[2]}}},
                           {"metrics", {{"duration_s", m.duration_s}, {"energy_J", m.energy_J},
                                        {"min_clearance_m", m.min_clearance_m}, {"mean_clearance_m", m.mean_clearance_m}}}});
      cases.push_back({
          {"kind", kind},
          {"members", members},
          {"risks", risksJson(risks)},
          {"base_coefficients", baseJson(base)},
          {"coefficients", {{"time", k.time}, {"safety", k.safety}, {"energy", k.energy}, {"clearance", k.clearance}}},
          {"costs", {{"time", costs.time}, {"safety", costs.safety}, {"energy", costs.energy}, {"clearance", costs.clearance}}},
          {"scores", scores},
          {"selected", selected},
      });
    }
  }
  return cases;
}

void writeVoteVectors(const std::string& path) {
  Draw d(20250611);
  std::ofstream out(path);
  out << "{\"description\": \"Shared test vectors of the two selections (src/select/vote.cpp), written by "
         "tests/report/make_report_data.cpp; checked by tests/report/test_vote_vectors.cpp, web/test/vote.test.js "
         "and tests/report/browser_test.mjs. 'cases': the paper's rank vote (coefficientsFromRisks, vote): per case "
         "front (rows [time, safety, energy]), risks, base_coefficients and the C++ answer: coefficients {time, "
         "safety, energy}, ranks, scores, selected. 'arena_cases': the arena selection (arenaCoefficients, "
         "arenaVote): per case kind (random, quantised, min_clearance_ties, duration_ties, time_energy_together, "
         "all_equal, single, risk_extremes), members (each {objectives: {time, safety, energy}, metrics: "
         "{duration_s, energy_J, min_clearance_m, mean_clearance_m}}, as in result.json's pareto), risks, "
         "base_coefficients and the C++ answer: coefficients {time, safety, energy, clearance}, costs {time: "
         "lexicographicCosts(normalisedCosts(duration), costs.energy), safety: normalisedCosts(objectives.safety), "
         "energy: normalisedCosts(energy_J), clearance: lexicographicCosts(normalisedCosts(min_clearance, larger "
         "is better), normalisedCosts(mean_clearance, larger is better))}, scores, selected. 'arena_risk_gain': "
         "the gain G of arenaCoefficients (kArenaRiskGain) the arena cases were written with\",\n"
      << "\"arena_risk_gain\": " << json(kArenaRiskGain).dump() << ",\n\"cases\": [\n";
  const int count = 160;
  for (int c = 0; c < count; ++c) {
    const int n = c < 4 ? 1 + c : d.integer(1, 14);
    // Some fronts are drawn on a coarse grid, so that equal values (shared ranks) are common.
    const bool quantised = d.unit() < 0.4;
    std::vector<std::array<double, 3>> front(n);
    for (auto& row : front)
      for (int o = 0; o < 3; ++o) {
        const double scale = o == 0 ? 120.0 : o == 1 ? 0.6 : 4.0e5;
        row[o] = quantised ? scale * d.integer(1, 4) / 4.0 : scale * (0.2 + d.unit());
      }
    MissionRisks risks;
    VotingCoefficients base, k;
    for (;;) {
      risks = {drawRisk(d), drawRisk(d), drawRisk(d), drawRisk(d)};
      const double pick = d.unit();
      if (pick < 0.2) {
        base = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
      } else {
        base = {d.unit(), d.unit(), d.unit()};
        if (pick < 0.35) (c % 3 == 0 ? base.time : c % 3 == 1 ? base.safety : base.energy) = 0.0;
      }
      try {
        k = coefficientsFromRisks(risks, base);
        break;
      } catch (const InvalidInput&) {
        // all coefficients vanish for these risks: draw again
      }
    }
    // Every fifth case puts a tie in the final score on purpose: two mirrored trajectories ahead of the rest.
    if (c % 5 == 4 && n >= 2) {
      risks = {};
      base = {0.25, 0.25, 0.5};
      k = coefficientsFromRisks(risks, base);
      for (int i = 0; i < n; ++i) front[i] = {10.0 + i, 10.0 + i, 10.0 + i};
      const int a = n >= 3 ? 1 : 0, b = n - 1;  // the tie is between a and b: a must win
      front[a] = {2.0, 1.0, 3.0};
      front[b] = {1.0, 2.0, 3.0};
    }
    std::vector<double> scores;
    const std::size_t selected = vote(front, k, &scores);
    std::array<std::vector<int>, 3> ranks;
    for (int o = 0; o < 3; ++o) {
      std::vector<double> column;
      for (const auto& row : front) column.push_back(row[o]);
      ranks[o] = objectiveRanks(column);
    }
    json item = {
        {"front", front},
        {"risks", {{"wind", risks.wind}, {"communication", risks.communication}, {"localization", risks.localization},
                   {"battery", risks.battery}}},
        {"base_coefficients", {{"time", base.time}, {"safety", base.safety}, {"energy", base.energy}}},
        {"coefficients", {{"time", k.time}, {"safety", k.safety}, {"energy", k.energy}}},
        {"ranks", {{"time", ranks[0]}, {"safety", ranks[1]}, {"energy", ranks[2]}}},
        {"scores", scores},
        {"selected", selected},
    };
    out << item.dump() << (c + 1 < count ? ",\n" : "\n");
  }
  out << "],\n\"arena_cases\": [\n";
  const json arena = arenaVoteCases();
  for (std::size_t c = 0; c < arena.size(); ++c) out << arena[c].dump() << (c + 1 < arena.size() ? ",\n" : "\n");
  out << "]}\n";
  if (!out) throw InvalidInput(path + ": cannot write");
}

// ------------------------------------------------------------------------------------------- fixture
class EvaluatorProblem final : public MultiObjectiveProblem {
 public:
  explicit EvaluatorProblem(const TrajectoryEvaluator& e) : e_(e) {}
  std::size_t dimension() const override { return e_.layout().dimension(); }
  std::size_t objectiveCount() const override { return 3; }
  const std::vector<double>& lowerBounds() const override { return e_.lowerBounds(); }
  const std::vector<double>& upperBounds() const override { return e_.upperBounds(); }
  double evaluate(const double* x, double* f) const override {
    const TrajectoryEvaluation r = e_.evaluate(x);
    f[0] = r.time;
    f[1] = r.safety;
    f[2] = r.energy;
    return r.violation();
  }

 private:
  const TrajectoryEvaluator& e_;
};

json vec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

void writeFixture(const std::string& map_path, const std::string& path) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  const auto ms = [](clock::time_point a, clock::time_point b) {
    return std::chrono::duration<double, std::milli>(b - a).count();
  };
  const VoxelMap map = loadOctomap(map_path);
  const auto t_map = clock::now();
  EnvironmentSettings es;
  es.bounds = {Vec3(-30, -30, 1), Vec3(125, 70, 55)};
  es.robot_radius = 0.5;
  es.field_resolution = 0.5;
  es.field_max_distance = 6.0;
  const OrientedBox pylon = OrientedBox::fromYawPitchRoll("pylon", Vec3(105, 0, 25), Vec3(6, 6, 26), 0.0, 0.0, 0.0);
  const OrientedBox cable =
      OrientedBox::fromYawPitchRoll("cable", Vec3(80, 20, 30), Vec3(25, 1.5, 1.5), 0.5, 0.0, 0.0);
  auto env = std::make_shared<const Environment>(map, es, std::vector<OrientedBox>{pylon, cable});
  const auto t_field = clock::now();

  TrajectoryProblemDefinition def;
  def.environment = env;
  def.start = {Vec3(95.367, 15.637, 6.376), 0.0};
  def.goal = {Vec3(59.367, -26.573, 44.997), 0.0};
  def.degree = 3;
  def.samples = 50;
  def.energy.quadric = QuadricPowerModel::fromAxisPowers({3102, 3102, 3102, 3102, 3475, 3080});
  RopeSettings rope;
  rope.seed = 1;
  const RopePath seed = planRopePath(*env, def.start.position, def.goal.position, rope);
  if (seed.status != SeedStatus::ok) throw InvalidInput("fixture: no seed path: " + seed.reason);
  const auto t_seed = clock::now();
  def.interior_points = static_cast<int>(seed.nodes.size()) - 2;
  const TrajectoryEvaluator evaluator(def);

  // Initial population: the rope nodes (speed 1 m/s, weights 1) and Gaussian copies (σ = 3 m, 0.5 m/s).
  std::vector<ControlPoint> points(seed.nodes.size());
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = {seed.nodes[i], 1.0, 1.0};
  const std::vector<double> z0 = evaluator.layout().encode(points);
  Draw d(7);
  std::vector<std::vector<double>> initial{z0};
  for (int i = 1; i < 40; ++i) {
    std::vector<double> z = z0;
    for (int p = 1; p <= def.interior_points; ++p) {
      const std::size_t at = evaluator.layout().interiorIndex(p);
      for (int c = 0; c < 3; ++c) z[at + c] += 3.0 * d.gauss();
      z[at + 3] += 0.5 * d.gauss();
    }
    for (std::size_t v = 0; v < z.size(); ++v)
      z[v] = std::clamp(z[v], evaluator.lowerBounds()[v], evaluator.upperBounds()[v]);
    initial.push_back(z);
  }
  Nsga2Settings settings;
  settings.generations = 1000;
  settings.population = 40;
  settings.seed = 1;
  const EvaluatorProblem problem(evaluator);
  const Nsga2Result run = runNsga2(problem, initial, settings);
  const auto t_opt = clock::now();

  struct Member {
    Trajectory trajectory;
    TrajectoryEvaluation evaluation;
    TrajectoryMetrics metrics;
  };
  std::vector<Member> pareto;
  int rejected = 0;
  for (std::size_t i : paretoFront(run.population)) {
    const double* z = run.population[i].x.data();
    Member m{evaluator.trajectory(z), evaluator.evaluate(z), {}};
    m.metrics = denseCheck(m.trajectory, *env, def.energy, def.limits, 2000);
    if (m.metrics.collision_free && m.metrics.within_bounds && m.metrics.max_accel_mps2 <= def.limits.max_acceleration)
      pareto.push_back(std::move(m));
    else
      ++rejected;
  }
  const auto t_check = clock::now();
  if (pareto.empty()) throw InvalidInput("fixture: empty front");

  const MissionRisks risks{0.9, 0.5, 0.8, 0.0};  // a windy, poorly localised mission: the safe end wins
  const VotingCoefficients base{1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0};
  const SelectionMethod method = SelectionMethod::arena;  // arena plan's default
  std::vector<std::array<double, 3>> objectives;
  std::vector<VoteCandidate> candidates;
  for (const auto& m : pareto) {
    objectives.push_back({m.evaluation.time, m.evaluation.safety, m.evaluation.energy});
    candidates.push_back({objectives.back(), m.metrics.duration_s, m.metrics.energy_J, m.metrics.min_clearance_m,
                          m.metrics.mean_clearance_m});
  }
  VotingCoefficients k;
  std::vector<double> scores;
  const std::size_t selected = selectMember(method, candidates, risks, base, &k, &scores);
  std::array<std::vector<int>, 3> ranks;
  for (int o = 0; o < 3; ++o) {
    std::vector<double> column;
    for (const auto& row : objectives) column.push_back(row[o]);
    ranks[o] = objectiveRanks(column);
  }
  const auto t_vote = clock::now();

  json front = json::array();
  for (std::size_t i = 0; i < pareto.size(); ++i) {
    const Member& m = pareto[i];
    json cps = json::array();
    for (const ControlPoint& c : m.trajectory.controlPoints())
      cps.push_back({c.position.x(), c.position.y(), c.position.z(), c.speed, c.weight});
    json samples = json::array();
    for (const TrajectorySample& s : m.trajectory.sample(def.samples, def.limits.min_speed).samples)
      samples.push_back({s.t, s.position.x(), s.position.y(), s.position.z(), s.speed});
    front.push_back({
        {"objectives", {{"time", m.evaluation.time}, {"safety", m.evaluation.safety}, {"energy", m.evaluation.energy}}},
        {"metrics",
         {{"duration_s", m.metrics.duration_s}, {"length_m", m.metrics.length_m}, {"energy_J", m.metrics.energy_J},
          {"min_clearance_m", m.metrics.min_clearance_m}, {"mean_clearance_m", m.metrics.mean_clearance_m},
          {"max_speed_mps", m.metrics.max_speed_mps}, {"max_accel_mps2", m.metrics.max_accel_mps2}}},
        {"ranks", {{"time", ranks[0][i]}, {"safety", ranks[1][i]}, {"energy", ranks[2][i]}}},
        {"vote_score", scores[i]},
        {"nurbs", {{"degree", m.trajectory.degree()}, {"knots", m.trajectory.curve().knots()}, {"control_points", cps}}},
        {"samples", samples},
    });
  }
  json zones = json::array();
  for (const OrientedBox& b : env->zones()) {
    json rows = json::array();
    for (int r = 0; r < 3; ++r) rows.push_back({b.rotation(r, 0), b.rotation(r, 1), b.rotation(r, 2)});
    zones.push_back({{"label", b.label}, {"center", vec(b.center)}, {"half_extents", vec(b.half_extents)}, {"rotation", rows}});
  }
  json seed_path = json::array();
  for (const Vec3& p : seed.nodes) seed_path.push_back(vec(p));
  const auto& pc = def.energy.quadric.coefficients();
  json result = {
      {"schema_version", 1},
      {"arena_version", "0.1.0"},
      {"status", "ok"},
      {"reason", ""},
      {"scenario", {{"file", "tests/report/make_report_data.cpp (fixture)"}, {"name", "map-test-3-fixture"}}},
      {"map", {{"file", "../map_test_3.bt"}, {"resolution", map.resolution}, {"occupied_voxels", map.occupied.size()}}},
      {"seed", 1},
      {"parameters",
       {{"planner", {{"degree", def.degree}, {"node_spacing", rope.node_spacing}, {"generations", settings.generations},
                     {"population", settings.population}, {"samples", def.samples}, {"position_sigma", 3.0},
                     {"speed_sigma", 0.5}, {"weight_bounds", {def.min_weight, def.max_weight}},
                     {"crossover_probability", settings.crossover_probability},
                     {"crossover_distribution", settings.crossover_distribution},
                     {"mutation_probability", settings.mutation_probability},
                     {"mutation_distribution", settings.mutation_distribution}, {"optimizer", "nsga2"},
                     {"constraint_handling", "constrained_domination"}, {"dense_samples", 2000}}},
        {"objectives", {{"sdf_radius_min", def.objectives.sdf_radius_min}, {"sdf_radius_max", def.objectives.sdf_radius_max},
                        {"zone_radius", def.objectives.zone_radius}, {"sdf_weight", def.objectives.sdf_weight},
                        {"zone_weight", def.objectives.zone_weight}, {"zone_aggregation", "nearest"}}},
        {"limits", {{"max_speed", def.limits.max_speed}, {"max_acceleration", def.limits.max_acceleration},
                    {"min_speed", def.limits.min_speed}}},
        {"distance_field", {{"resolution", es.field_resolution}, {"max_distance", es.field_max_distance}}},
        {"selection", {{"method", toString(method)}, {"risk_gain", kArenaRiskGain}}}}},
      {"bounds", {{"min", vec(es.bounds.min)}, {"max", vec(es.bounds.max)}}},
      {"robot_radius", es.robot_radius},
      {"vehicle", {{"name", "linedrone"}, {"mass_kg", 20.0},
                   {"power_model", {{"a", pc[0]}, {"b", pc[1]}, {"c", pc[2]}, {"g", pc[3]}, {"h", pc[4]}, {"k", pc[5]}}}}},
      {"zones", zones},
      {"start", {{"position", vec(def.start.position)}, {"speed", def.start.speed}}},
      {"goal", {{"position", vec(def.goal.position)}, {"speed", def.goal.speed}}},
      {"risks", {{"wind", risks.wind}, {"communication", risks.communication}, {"localization", risks.localization},
                 {"battery", risks.battery}}},
      {"base_coefficients", {{"time", base.time}, {"safety", base.safety}, {"energy", base.energy}}},
      {"selection", toString(method)},
      {"coefficients", {{"time", k.time}, {"safety", k.safety}, {"energy", k.energy}, {"clearance", k.clearance}}},
      {"selected", selected},
      {"timing_ms", {{"map_load", ms(t0, t_map)}, {"distance_field", ms(t_map, t_field)}, {"seeding", ms(t_field, t_seed)},
                     {"optimisation", ms(t_seed, t_opt)}, {"verification", ms(t_opt, t_check)},
                     {"vote", ms(t_check, t_vote)}, {"total", ms(t0, t_vote)}}},
      {"generations_run", run.generations_run},
      {"evaluations", run.evaluations},
      {"rejected_by_dense_check", rejected},
      {"seed_path", seed_path},
      {"pareto", front},
  };
  std::ofstream out(path);
  out << result.dump(1) << '\n';
  if (!out) throw InvalidInput(path + ": cannot write");
  std::cerr << "fixture: " << pareto.size() << " trajectories, selected " << selected << ", " << rejected
            << " rejected\n";
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "vote-vectors" && argc == 3) {
      writeVoteVectors(argv[2]);
      return 0;
    }
    if (what == "fixture" && argc == 4) {
      writeFixture(argv[2], argv[3]);
      return 0;
    }
    std::cerr << "usage: make_report_data vote-vectors OUT.json | fixture MAP.bt OUT.json\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "make_report_data: " << e.what() << '\n';
    return 1;
  }
}
