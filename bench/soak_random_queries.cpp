// Random queries on the example scenarios, every result file re-checked by arena::checkResult (`arena check`,
// include/arena/check/result_check.hpp), which shares no code with the planner: its own NURBS evaluation
// (Cox-de Boor), the raw voxels of the map, the time rule of docs/algorithms.md and finite differences for the
// acceleration; the front's non-dominance and distinctness; the coefficients and the vote recomputed from the
// paper's equations.
//   build/bench/soak_random_queries [--queries K] [--seed S] [--samples D] [--clearance C] [--random-speeds]
//                                   [--degree P] [--nurbs-samples N] [--node-spacing M] [--generations G]
//                                   [--optimizer NAME]
//                                   [--keep DIR] [SCENARIO.yaml ...]
// (default: examples/powerline.yaml and examples/env1..7, 8 queries each, D = 20000, C = 1 m). A query is a
// start and a goal drawn uniformly in the planning bounds, at least C clear of the voxels beyond the robot
// radius, outside every zone's reach and at least 40 % of the bounds' diagonal apart; every 4th (every one with
// --random-speeds) has random end speeds. --degree, --nurbs-samples, --node-spacing and --generations override
// the scenarios' planner settings (p, N_nurbs, δ_rope, N_gen), --optimizer the engine (nsga2, pagmo-nsga2, ...).
// Risks are random. Prints one line per plan and a summary per scenario; exits 1 if any check failed.
// With --keep, the result JSON of every plan that failed a check, or had a front member rejected by the dense
// check, is written there.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include <unistd.h>

#include "arena/check/result_check.hpp"
#include "arena/io/result_io.hpp"
#include "arena/io/scenario_io.hpp"
#include "arena/planner/planner.hpp"

namespace {

/// What one plan's check gives, summed over its front (arena::checkResult on the result file).
struct PlanCheck {
  std::vector<std::string> failures;
  double worst_clearance_margin = 1e300, worst_speed_ratio = 0, worst_accel_ratio = 0, worst_duration_error = 0;
  double worst_path_accel_ratio = 0;  ///< from the curve's derivatives (TrajectoryCheck::max_path_accel_mps2)
  int members = 0;
};

/// `result` is the plan written to `result_file`; its dense-check metrics are compared with the check's.
PlanCheck checkPlan(const std::string& result_file, const arena::PlanResult& result, const arena::VoxelMap& map,
                    int samples) {
  const arena::SavedResult saved = arena::readSavedResult(result_file);
  const arena::ResultCheck check = arena::checkResult(saved, map, samples);
  PlanCheck pc;
  pc.failures.assign(check.failures.begin(), check.failures.begin() + std::min<std::size_t>(check.failures.size(), 6));
  for (std::size_t i = 0; i < check.trajectories.size(); ++i) {
    const arena::TrajectoryCheck& t = check.trajectories[i];
    ++pc.members;
    if (!t.well_formed) continue;
    pc.worst_clearance_margin = std::min(pc.worst_clearance_margin, t.min_clearance_m - saved.robot_radius);
    pc.worst_speed_ratio = std::max(pc.worst_speed_ratio, t.max_speed_mps / saved.max_speed);
    pc.worst_accel_ratio = std::max(pc.worst_accel_ratio, t.max_accel_mps2 / saved.max_acceleration);
    pc.worst_path_accel_ratio = std::max(pc.worst_path_accel_ratio, t.max_path_accel_mps2 / saved.max_acceleration);
    const double duration = result.pareto[i].metrics.duration_s;
    pc.worst_duration_error = std::max(pc.worst_duration_error, std::abs(duration - t.duration_s) / t.duration_s);
  }
  return pc;
}

// ---- The queries and the plans. ----

bool goodEndpoint(const arena::Environment& env, const arena::Vec3& x, double clearance, double zone_radius) {
  if (!env.bounds().contains(x)) return false;
  const double need = env.robotRadius() + clearance;
  if (env.exactClearance(x, need) < need) return false;
  for (const auto& z : env.zones())
    if (z.signedDistance(x) <= zone_radius) return false;
  return true;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int run(int argc, char** argv) {
  int queries = 8, samples = 20000;
  double clearance = 1.0;
  bool random_speeds = false;
  int degree = 0, nurbs_samples = 0, generations = 0;
  double node_spacing = 0.0;
  std::optional<arena::Optimizer> optimizer;
  unsigned long long seed = 1;
  std::string keep;
  std::vector<std::string> paths;
  for (int i = 1; i < argc; ++i) {
    const bool value = i + 1 < argc;
    if (!std::strcmp(argv[i], "--queries") && value) {
      queries = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--seed") && value) {
      seed = std::strtoull(argv[++i], nullptr, 10);
    } else if (!std::strcmp(argv[i], "--samples") && value) {
      samples = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--clearance") && value) {
      clearance = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--degree") && value) {
      degree = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--nurbs-samples") && value) {
      nurbs_samples = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--node-spacing") && value) {
      node_spacing = std::atof(argv[++i]);
    } else if (!std::strcmp(argv[i], "--generations") && value) {
      generations = std::atoi(argv[++i]);
    } else if (!std::strcmp(argv[i], "--optimizer") && value) {
      optimizer = arena::parseOptimizer(argv[++i]);
    } else if (!std::strcmp(argv[i], "--random-speeds")) {
      random_speeds = true;
    } else if (!std::strcmp(argv[i], "--keep") && value) {
      keep = argv[++i];
    } else if (argv[i][0] != '-') {
      paths.push_back(argv[i]);
    } else {
      std::fprintf(stderr, "soak_random_queries: unknown option %s\n", argv[i]);
      return 2;
    }
  }
  if (queries < 1 || samples < 1000 || !(clearance > 0.0)) {
    std::fprintf(stderr, "soak_random_queries: --queries must be >= 1, --samples >= 1000, --clearance > 0\n");
    return 2;
  }
  if (paths.empty()) {
    paths.push_back(std::string(ARENA_SOURCE_DIR) + "/examples/powerline.yaml");
    for (int e = 1; e <= 7; ++e)
      paths.push_back(std::string(ARENA_SOURCE_DIR) + "/examples/env" + std::to_string(e) + "/scenario.yaml");
  }
  int failed_plans = 0;
  const std::string result_file =
      (std::filesystem::temp_directory_path() / ("soak-result-" + std::to_string(getpid()) + ".json")).string();
  for (const auto& path : paths) {
    const arena::Scenario base = arena::loadScenario(path);
    const arena::LoadedEnvironment loaded = arena::buildEnvironment(base);
    const arena::Environment& env = *loaded.environment;
    std::mt19937_64 rng(seed ^ std::hash<std::string>{}(base.name));
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const arena::Box3 b = env.bounds();
    const auto draw = [&] {
      arena::Vec3 x;
      do {
        for (int a = 0; a < 3; ++a) x[a] = b.min[a] + unit(rng) * (b.max[a] - b.min[a]);
      } while (!goodEndpoint(env, x, clearance, base.objectives.zone_radius));
      return x;
    };
    const double diagonal = (b.max - b.min).norm();
    int ok = 0, no_path = 0, other = 0, members = 0, scenario_failures = 0, slowed = 0;
    double worst_margin = 1e300, worst_speed = 0, worst_accel = 0, worst_path_accel = 0, worst_duration = 0;
    std::vector<double> plan_ms;
    for (int q = 0; q < queries; ++q) {
      arena::Scenario s = base;
      arena::Vec3 start, goal;
      do {
        start = draw();
        goal = draw();
      } while ((goal - start).norm() < 0.4 * diagonal);
      const bool speeds = random_speeds || q % 4 == 3;
      s.start = {start, speeds ? unit(rng) * s.limits.max_speed : 0.0};
      s.goal = {goal, speeds ? unit(rng) * s.limits.max_speed : 0.0};
      s.risks = {unit(rng), unit(rng), unit(rng), unit(rng)};
      s.planner.seed = seed + q;
      if (degree > 0) s.planner.degree = degree;
      if (nurbs_samples > 0) s.planner.samples = nurbs_samples;
      if (node_spacing > 0) s.planner.node_spacing = node_spacing;
      if (generations > 0) s.planner.generations = generations;
      if (optimizer) s.planner.optimizer = *optimizer;
      s.planner.threads = 1;
      const arena::PlanResult result = arena::plan(arena::planningProblem(s, loaded.environment), s.planner);
      arena::PlanRecord record = arena::planRecord(s, loaded, result);
      if (!result.pareto.empty())
        record.selection = arena::selectTrajectory(result.pareto, s.risks, s.base_coefficients, s.selection);
      const std::string text = arena::resultJson(record);
      arena::writeFileAtomically(result_file, text);
      const PlanCheck c = checkPlan(result_file, result, loaded.map, samples);
      plan_ms.push_back(result.timing.total_ms);
      const std::string status = arena::toString(result.status);
      (status == "ok" ? ok : status == "no_path" ? no_path : other)++;
      members += c.members;
      slowed += result.slowed_to_acceleration_limit;
      if (c.members > 0) {
        worst_margin = std::min(worst_margin, c.worst_clearance_margin);
        worst_speed = std::max(worst_speed, c.worst_speed_ratio);
        worst_accel = std::max(worst_accel, c.worst_accel_ratio);
        worst_path_accel = std::max(worst_path_accel, c.worst_path_accel_ratio);
        worst_duration = std::max(worst_duration, c.worst_duration_error);
      }
      std::printf("%s query %d: start (%.1f, %.1f, %.1f) goal (%.1f, %.1f, %.1f) seed %llu: %s%s%s, front %d, "
                  "rejected %d, %.0f ms, clearance margin %.3f m, speed %.3f, accel %.3f of the limits\n",
                  base.name.c_str(), q, start.x(), start.y(), start.z(), goal.x(), goal.y(), goal.z(),
                  static_cast<unsigned long long>(s.planner.seed), status.c_str(), result.reason.empty() ? "" : ": ",
                  result.reason.c_str(), c.members, result.rejected_by_dense_check, result.timing.total_ms,
                  c.members ? c.worst_clearance_margin : 0.0, c.worst_speed_ratio, c.worst_accel_ratio);
      if (status == "ok" && c.members == 0) {
        std::printf("  FAILED: status ok with an empty front\n");
        ++scenario_failures;
      }
      for (const auto& f : c.failures) std::printf("  FAILED: %s\n", f.c_str());
      if (!c.failures.empty()) ++scenario_failures;
      // Kept too: a plan whose every front member the dense check rejected (a gap of the optimiser's search).
      if ((!c.failures.empty() || result.rejected_by_dense_check > 0) && !keep.empty()) {
        std::ofstream(keep + "/" + base.name + "-query-" + std::to_string(q) + ".json") << text;
      }
    }
    failed_plans += scenario_failures;
    std::printf("%s: %d queries: %d ok, %d no_path, %d other; %d members checked at %d points; worst clearance "
                "margin %.3f m, speed %.4f and acceleration %.4f of the limits (%.9f from the curve's derivatives; "
                "members slowed to meet it: %d), duration vs metrics %.2e; plan median %.0f ms; %d plans failed a check\n",
                base.name.c_str(), queries, ok, no_path, other, members, samples, members ? worst_margin : 0.0,
                worst_speed, worst_accel, worst_path_accel, slowed, worst_duration, median(plan_ms), scenario_failures);
    std::fflush(stdout);
  }
  std::filesystem::remove(result_file);
  std::printf("%s\n", failed_plans == 0 ? "all checks passed" : "SOME CHECKS FAILED");
  return failed_plans == 0 ? 0 : 1;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {  // a bad scenario or map: one line, not a crash
    std::fprintf(stderr, "soak_random_queries: %s\n", e.what());
    return 2;
  }
}
