// Random queries on the example scenarios, every returned trajectory re-checked from its result JSON alone by
// a checker that shares no code with the planner: its own NURBS evaluation (Cox-de Boor), the raw voxels of
// the map, the time rule of docs/algorithms.md and finite differences for the acceleration; the front's
// non-dominance and distinctness; the coefficients and the vote recomputed from the paper's equations.
//   build/bench/soak_random_queries [--queries K] [--seed S] [--samples D] [--clearance C] [--random-speeds]
//                                   [--degree P] [--nurbs-samples N] [--node-spacing M] [--generations G]
//                                   [--keep DIR] [SCENARIO.yaml ...]
// (default: examples/powerline.yaml and examples/env1..7, 8 queries each, D = 20000, C = 1 m). A query is a
// start and a goal drawn uniformly in the planning bounds, at least C clear of the voxels beyond the robot
// radius, outside every zone's reach and at least 40 % of the bounds' diagonal apart; every 4th (every one with
// --random-speeds) has random end speeds. --degree, --nurbs-samples, --node-spacing and --generations override
// the scenarios' planner settings (p, N_nurbs, δ_rope, N_gen).
// Risks are random. Prints one line per plan and a summary per scenario; exits 1 if any check failed.
// With --keep, the result JSON of every plan that failed a check is written there.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "arena/io/result_io.hpp"
#include "arena/io/scenario_io.hpp"
#include "arena/planner/planner.hpp"

using json = nlohmann::json;

namespace {

// ---- The independent checker: only the JSON, the raw voxels and the documented rules. ----

/// Occupied voxels as a bit grid over their extent (the closed cubes [i r, (i + 1) r]^3 of the VoxelMap).
class VoxelGrid {
 public:
  VoxelGrid(const std::vector<arena::Index3>& occupied, double resolution) : resolution_(resolution) {
    lo_ = hi_ = occupied.empty() ? arena::Index3(0, 0, 0) : occupied.front();
    for (const auto& v : occupied) {
      lo_ = lo_.cwiseMin(v);
      hi_ = hi_.cwiseMax(v);
    }
    size_ = hi_ - lo_ + arena::Index3(1, 1, 1);
    bits_.assign(static_cast<std::size_t>(size_.x()) * size_.y() * size_.z(), false);
    for (const auto& v : occupied) bits_[index(v)] = true;
    empty_ = occupied.empty();
  }

  /// The distance from x to the nearest occupied cube, if below `cap` (else cap).
  double distance(const double x[3], double cap) const {
    if (empty_) return cap;
    int from[3], to[3];
    for (int a = 0; a < 3; ++a) {
      from[a] = std::max(static_cast<int>(std::floor((x[a] - cap) / resolution_)), lo_[a]);
      to[a] = std::min(static_cast<int>(std::floor((x[a] + cap) / resolution_)), hi_[a]);
    }
    double best2 = cap * cap;
    for (int i = from[0]; i <= to[0]; ++i)
      for (int j = from[1]; j <= to[1]; ++j)
        for (int k = from[2]; k <= to[2]; ++k) {
          if (!bits_[index(arena::Index3(i, j, k))]) continue;
          const int c[3] = {i, j, k};
          double d2 = 0.0;
          for (int a = 0; a < 3; ++a) {
            const double lo = c[a] * resolution_, hi = lo + resolution_;
            const double e = x[a] < lo ? lo - x[a] : (x[a] > hi ? x[a] - hi : 0.0);
            d2 += e * e;
          }
          best2 = std::min(best2, d2);
        }
    return std::sqrt(best2);
  }

 private:
  std::size_t index(const arena::Index3& v) const {
    const arena::Index3 d = v - lo_;
    return (static_cast<std::size_t>(d.z()) * size_.y() + d.y()) * size_.x() + d.x();
  }
  double resolution_;
  arena::Index3 lo_, hi_, size_;
  std::vector<bool> bits_;
  bool empty_ = true;
};

/// A 4D rational B-spline from the JSON's nurbs block: C(u) = sum N_i,p(u) w_i Q_i / sum N_i,p(u) w_i.
struct Nurbs {
  int degree = 0;
  std::vector<double> knots;
  std::vector<std::array<double, 5>> points;  // x, y, z, v, w

  /// The basis functions by the Cox-de Boor recursion on the knot span of u (right-continuous; u at the end of
  /// the range belongs to the last non-empty span). Returns the span's index s: N_{s-p..s,p}(u) in `basis`.
  int basisAt(double u, std::vector<double>& basis) const {
    const int n = static_cast<int>(points.size()) - 1, p = degree;
    int s = p;
    while (s < n && knots[s + 1] <= u) ++s;
    std::vector<double> N(p + 1, 0.0);
    N[0] = 1.0;
    for (int d = 1; d <= p; ++d) {
      std::vector<double> next(p + 1, 0.0);
      for (int r = 0; r <= d; ++r) {
        const int i = s - d + r;  // N_{i,d} from N_{i,d-1} (stored at r - 1) and N_{i+1,d-1} (at r)
        double value = 0.0;
        if (r >= 1) {
          const double den = knots[i + d] - knots[i];
          if (den > 0) value += (u - knots[i]) / den * N[r - 1];
        }
        if (r <= d - 1) {
          const double den = knots[i + d + 1] - knots[i + 1];
          if (den > 0) value += (knots[i + d + 1] - u) / den * N[r];
        }
        next[r] = value;
      }
      N = next;
    }
    basis = N;
    return s;
  }

  /// (x, y, z, v) at u.
  std::array<double, 4> at(double u) const {
    std::vector<double> N;
    const int s = basisAt(u, N);
    double sum[5] = {0, 0, 0, 0, 0};
    for (int r = 0; r <= degree; ++r) {
      const auto& q = points[s - degree + r];
      for (int c = 0; c < 4; ++c) sum[c] += N[r] * q[4] * q[c];
      sum[4] += N[r] * q[4];
    }
    return {sum[0] / sum[4], sum[1] / sum[4], sum[2] / sum[4], sum[3] / sum[4]};
  }
};

struct TrajectoryCheck {
  double min_clearance = 1e300, max_speed = 0, max_accel = 0, duration = 0;
  bool in_bounds = true, weights_positive = true, well_formed = true;
};

/// Dense samples at `count` parameters equally spaced over the knot range.
TrajectoryCheck checkTrajectory(const json& nurbs, const VoxelGrid& voxels, double radius, const double bmin[3],
                                const double bmax[3], double v_floor, int count) {
  TrajectoryCheck c;
  Nurbs curve;
  curve.degree = nurbs.at("degree").get<int>();
  curve.knots = nurbs.at("knots").get<std::vector<double>>();
  for (const auto& row : nurbs.at("control_points")) {
    std::array<double, 5> q{};
    for (int k = 0; k < 5; ++k) q[k] = row.at(k).get<double>();
    c.weights_positive &= q[4] > 0;
    curve.points.push_back(q);
  }
  const int n = static_cast<int>(curve.points.size());
  c.well_formed = curve.degree >= 1 && n > curve.degree &&
                  static_cast<int>(curve.knots.size()) == n + curve.degree + 1 &&
                  std::is_sorted(curve.knots.begin(), curve.knots.end());
  if (!c.well_formed) return c;
  const double u0 = curve.knots[curve.degree], u1 = curve.knots[n];
  std::vector<std::array<double, 4>> S(count);
  for (int j = 0; j < count; ++j) S[j] = curve.at(u0 + (u1 - u0) * j / (count - 1));
  // The time rule: dt_i = d_i / max((v_i + v_{i+1}) / 2, v_floor).
  std::vector<double> t(count, 0.0);
  for (int j = 0; j < count; ++j) {
    const double* x = S[j].data();
    c.min_clearance = std::min(c.min_clearance, voxels.distance(x, radius + 1.0));
    c.max_speed = std::max(c.max_speed, S[j][3]);
    for (int a = 0; a < 3; ++a) c.in_bounds &= x[a] >= bmin[a] - 1e-9 && x[a] <= bmax[a] + 1e-9;
    if (j > 0) {
      const double d = std::hypot(S[j][0] - S[j - 1][0], S[j][1] - S[j - 1][1], S[j][2] - S[j - 1][2]);
      t[j] = t[j - 1] + d / std::max(0.5 * (S[j][3] + S[j - 1][3]), v_floor);
    }
  }
  c.duration = t.back();
  // Acceleration of the motion the timestamps describe, by second differences of the positions on the
  // non-uniform time grid.
  for (int j = 1; j + 1 < count; ++j) {
    const double h0 = t[j] - t[j - 1], h1 = t[j + 1] - t[j];
    if (!(h0 > 0 && h1 > 0)) continue;
    double a2 = 0;
    for (int a = 0; a < 3; ++a) {
      const double acc = 2.0 * ((S[j + 1][a] - S[j][a]) / h1 - (S[j][a] - S[j - 1][a]) / h0) / (h0 + h1);
      a2 += acc * acc;
    }
    c.max_accel = std::max(c.max_accel, std::sqrt(a2));
  }
  return c;
}

/// The paper's eq. coefficient_adjustment_functions.
std::array<double, 3> coefficients(const json& risks, const json& base) {
  const double WR = risks.at("wind"), CR = risks.at("communication"), LR = risks.at("localization"),
               BR = risks.at("battery");
  const double s = WR / 2 + CR / 4 + LR / 4 - BR;
  const double kS = base.at("safety").get<double>() * (1 + s), kT = base.at("time").get<double>() * (1 - s),
               kE = base.at("energy").get<double>() * (1 + WR / 2 + BR / 2);
  const double gamma = 1.0 / (kS + kT + kE);
  return {gamma * kT, gamma * kS, gamma * kE};
}

struct PlanCheck {
  std::vector<std::string> failures;
  double worst_clearance_margin = 1e300, worst_speed_ratio = 0, worst_accel_ratio = 0, worst_duration_error = 0;
  int members = 0;
};

PlanCheck checkResult(const json& doc, const VoxelGrid& voxels, int count) {
  PlanCheck pc;
  const auto fail = [&](const std::string& what) {
    if (pc.failures.size() < 6) pc.failures.push_back(what);
  };
  const double radius = doc.at("robot_radius");
  const json& limits = doc.at("parameters").at("limits");
  const double v_max = limits.at("max_speed"), a_max = limits.at("max_acceleration"), v_floor = limits.at("min_speed");
  double bmin[3], bmax[3];
  for (int a = 0; a < 3; ++a) {
    bmin[a] = doc.at("bounds").at("min").at(a);
    bmax[a] = doc.at("bounds").at("max").at(a);
  }
  const json& pareto = doc.at("pareto");
  std::vector<std::array<double, 3>> f;
  for (std::size_t i = 0; i < pareto.size(); ++i) {
    const std::string name = "#" + std::to_string(i);
    const json& o = pareto[i].at("objectives");
    f.push_back({o.at("time").get<double>(), o.at("safety").get<double>(), o.at("energy").get<double>()});
    const TrajectoryCheck c = checkTrajectory(pareto[i].at("nurbs"), voxels, radius, bmin, bmax, v_floor, count);
    ++pc.members;
    if (!c.well_formed) {
      fail(name + ": malformed nurbs");
      continue;
    }
    if (!c.weights_positive) fail(name + ": a weight is not positive");
    if (!c.in_bounds) fail(name + ": leaves the bounds");
    pc.worst_clearance_margin = std::min(pc.worst_clearance_margin, c.min_clearance - radius);
    pc.worst_speed_ratio = std::max(pc.worst_speed_ratio, c.max_speed / v_max);
    pc.worst_accel_ratio = std::max(pc.worst_accel_ratio, c.max_accel / a_max);
    const double duration = pareto[i].at("metrics").at("duration_s");
    pc.worst_duration_error = std::max(pc.worst_duration_error, std::abs(duration - c.duration) / c.duration);
    if (c.min_clearance < radius) fail(name + ": clearance " + std::to_string(c.min_clearance) + " m < radius");
    if (c.max_speed > v_max * (1 + 1e-9)) fail(name + ": speed " + std::to_string(c.max_speed));
    if (c.max_accel > a_max * 1.05) fail(name + ": acceleration " + std::to_string(c.max_accel));
  }
  for (std::size_t i = 0; i < f.size(); ++i)
    for (std::size_t k = 0; k < f.size(); ++k) {
      if (i == k) continue;
      const auto& a = f[k];
      const auto& b = f[i];
      const bool weakly = a[0] <= b[0] && a[1] <= b[1] && a[2] <= b[2];
      if (weakly && a != b) fail("#" + std::to_string(k) + " dominates #" + std::to_string(i));
      if (a == b && k < i) fail("#" + std::to_string(k) + " and #" + std::to_string(i) + " are equal");
    }
  // The vote (eq. voting_equation): ranks 1 + the number of strictly better members, smallest score wins,
  // the first on a tie.
  const auto k = coefficients(doc.at("risks"), doc.at("base_coefficients"));
  const json& kj = doc.at("coefficients");
  if (std::abs(kj.at("time").get<double>() - k[0]) > 1e-12 || std::abs(kj.at("safety").get<double>() - k[1]) > 1e-12 ||
      std::abs(kj.at("energy").get<double>() - k[2]) > 1e-12)
    fail("coefficients differ from eq. coefficient_adjustment_functions");
  if (!f.empty()) {
    std::size_t best = 0;
    double best_score = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
      double score = 0;
      for (int o = 0; o < 3; ++o) {
        int rank = 1;
        for (const auto& g : f) rank += g[o] < f[i][o];
        score += k[o] * rank;
      }
      if (i == 0 || score < best_score) best = i, best_score = score;
    }
    if (doc.at("selected").get<int>() != static_cast<int>(best))
      fail("selected " + std::to_string(doc.at("selected").get<int>()) + ", the vote gives " + std::to_string(best));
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

int main(int argc, char** argv) {
  int queries = 8, samples = 20000;
  double clearance = 1.0;
  bool random_speeds = false;
  int degree = 0, nurbs_samples = 0, generations = 0;
  double node_spacing = 0.0;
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
  for (const auto& path : paths) {
    const arena::Scenario base = arena::loadScenario(path);
    const arena::LoadedEnvironment loaded = arena::buildEnvironment(base);
    const arena::Environment& env = *loaded.environment;
    const VoxelGrid voxels(loaded.map.occupied, loaded.map.resolution);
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
    int ok = 0, no_path = 0, other = 0, members = 0, scenario_failures = 0;
    double worst_margin = 1e300, worst_speed = 0, worst_accel = 0, worst_duration = 0;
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
      s.planner.threads = 1;
      const arena::PlanResult result = arena::plan(arena::planningProblem(s, loaded.environment), s.planner);
      arena::PlanRecord record = arena::planRecord(s, loaded, result);
      if (!result.pareto.empty())
        record.selection = arena::selectTrajectory(result.pareto, s.risks, s.base_coefficients);
      const std::string text = arena::resultJson(record);
      const PlanCheck c = checkResult(json::parse(text), voxels, samples);
      plan_ms.push_back(result.timing.total_ms);
      const std::string status = arena::toString(result.status);
      (status == "ok" ? ok : status == "no_path" ? no_path : other)++;
      members += c.members;
      if (c.members > 0) {
        worst_margin = std::min(worst_margin, c.worst_clearance_margin);
        worst_speed = std::max(worst_speed, c.worst_speed_ratio);
        worst_accel = std::max(worst_accel, c.worst_accel_ratio);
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
      if (!c.failures.empty() && !keep.empty()) {
        std::ofstream(keep + "/" + base.name + "-query-" + std::to_string(q) + ".json") << text;
      }
    }
    failed_plans += scenario_failures;
    std::printf("%s: %d queries: %d ok, %d no_path, %d other; %d members checked at %d points; worst clearance "
                "margin %.3f m, speed %.4f and acceleration %.4f of the limits, duration vs metrics %.2e; plan "
                "median %.0f ms; %d plans failed a check\n",
                base.name.c_str(), queries, ok, no_path, other, members, samples, members ? worst_margin : 0.0,
                worst_speed, worst_accel, worst_duration, median(plan_ms), scenario_failures);
    std::fflush(stdout);
  }
  std::printf("%s\n", failed_plans == 0 ? "all checks passed" : "SOME CHECKS FAILED");
  return failed_plans == 0 ? 0 : 1;
}
