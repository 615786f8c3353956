// Study program (not a Google Benchmark microbenchmark): arena's NSGA-II with constrained domination, arena's
// NSGA-II with the flat death penalty, and pagmo's nsga2 (through the planner's `optimizer` setting, which
// gives pagmo the problem with a death penalty) on the trajectory problem of a scenario, at equal
// evaluations, for R seeds. Each run is a full plan() exactly as `arena plan` does it (RRT-Rope seeding, the
// Gaussian initial population, the optimisation, the dense check of the front); the same seed gives the
// three methods the same rope and the same initial population.
//
//   bench_compare_optimizers [--scenario FILE] [--runs R] [--first-seed S] [--generations G] [--population P]
//                            [--methods cd,dp,pagmo] [--out PREFIX] [--recompute PREFIX[,PREFIX...]]
//
// Writes PREFIX.runs.csv (one row per run) and PREFIX.fronts.csv (every front point of every run), then prints
// per method the median [min, max] of the front size, the hypervolume, the best time / safety / energy, the
// evaluations, the optimisation wall time and the plan's CPU time, and the paired per-seed hypervolume
// comparison (wins, median difference, sign test). --recompute PREFIX,... reads the CSV files back (several
// batches and scenarios), prints each scenario's summary again (no optimisation) and the comparison pooled
// over the scenarios. Results and the command used: docs/optimizer.md, "On the trajectory problem".
//
// Hypervolume (docs/optimizer.md, "On the trajectory problem"): per scenario, every objective is normalised
// over ALL front points of ALL runs and methods, f' = (f - best) / (worst - best), and the one reference point
// is (1.1, 1.1, 1.1); a front point needs f' < 1.1 in every objective to count (all of them do, by
// construction). An empty front (no feasible trajectory) has hypervolume 0. pagmo's exact hypervolume.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/io/scenario_io.hpp"
#include "arena/optimize/pagmo_bridge.hpp"
#include "arena/planner/planner.hpp"

using namespace arena;

namespace {

struct Method {
  std::string key, label;
  Optimizer optimizer;
  ConstraintHandling handling;
};

const std::vector<Method> kMethods = {
    {"cd", "arena nsga2, constrained domination", Optimizer::nsga2, ConstraintHandling::constrained_domination},
    {"dp", "arena nsga2, death penalty", Optimizer::nsga2, ConstraintHandling::death_penalty},
    {"pagmo", "pagmo nsga2 (bridge: death penalty)", Optimizer::pagmo_nsga2, ConstraintHandling::constrained_domination},
};

struct Run {
  std::string scenario, method;
  std::uint64_t seed = 0;
  std::string status, reason;
  int front = 0, rejected = 0, rope_nodes = 0;
  int initial_feasible = -1;  // feasible members of the initial population (the same for every method)
  double rope_length = 0;
  double best_time = NAN, best_safety = NAN, best_energy = NAN;
  std::size_t evaluations = 0;
  double seeding_ms = 0, optimisation_ms = 0, plan_cpu_ms = 0;
  std::vector<std::vector<double>> points;  // (time, safety, energy) of the front
  double hypervolume = 0;
};

/// CPU time of the calling thread (plan() runs on it alone with threads = 1): less noisy than wall time on a
/// loaded machine.
double threadCpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

double quantile(std::vector<double> v, double q) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(at));
  const auto hi = static_cast<std::size_t>(std::ceil(at));
  return v[lo] + (at - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

/// Two-sided exact sign test: P(a split at least as uneven as wins : losses | fair coin), ties dropped.
double signTest(int wins, int losses) {
  const int n = wins + losses, k = std::min(wins, losses);
  if (n == 0) return 1.0;
  double tail = 0.0;
  for (int i = 0; i <= k; ++i)
    tail += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) - n * std::log(2.0));
  return std::min(1.0, 2.0 * tail);
}

std::string cell(const std::vector<double>& v, const char* format) {
  char a[64], b[64], c[64];
  std::snprintf(a, sizeof a, format, quantile(v, 0.5));
  std::snprintf(b, sizeof b, format, quantile(v, 0.0));
  std::snprintf(c, sizeof c, format, quantile(v, 1.0));
  return std::string(a) + " [" + b + ", " + c + "]";
}

/// One common normalisation and reference point for all runs (see the file comment).
void computeHypervolumes(std::vector<Run>& runs, std::vector<double>& best, std::vector<double>& worst) {
  best.assign(3, std::numeric_limits<double>::infinity());
  worst.assign(3, -std::numeric_limits<double>::infinity());
  for (const auto& r : runs)
    for (const auto& p : r.points)
      for (int m = 0; m < 3; ++m) {
        best[m] = std::min(best[m], p[m]);
        worst[m] = std::max(worst[m], p[m]);
      }
  for (auto& r : runs) {
    r.hypervolume = 0;
    if (r.points.empty()) continue;
    std::vector<std::vector<double>> normalised;
    for (const auto& p : r.points) {
      std::vector<double> q(3);
      for (int m = 0; m < 3; ++m) {
        const double range = worst[m] > best[m] ? worst[m] - best[m] : 1.0;
        q[m] = (p[m] - best[m]) / range;
      }
      normalised.push_back(q);
    }
    r.hypervolume = hypervolume(normalised, {1.1, 1.1, 1.1});
  }
}

/// method -> (scenario, seed) -> hypervolume.
using HypervolumesBySeed = std::map<std::string, std::map<std::pair<std::string, std::uint64_t>, double>>;

/// Paired comparison: the same seed gives every method the same rope and initial population.
void printPaired(const HypervolumesBySeed& hv_by_seed, const char* unit) {
  for (std::size_t a = 0; a < kMethods.size(); ++a)
    for (std::size_t b = a + 1; b < kMethods.size(); ++b) {
      const auto A = hv_by_seed.find(kMethods[a].key), B = hv_by_seed.find(kMethods[b].key);
      if (A == hv_by_seed.end() || B == hv_by_seed.end()) continue;
      int wins = 0, losses = 0, ties = 0;
      std::vector<double> diff;
      for (const auto& [key, hv] : A->second) {
        const auto it = B->second.find(key);
        if (it == B->second.end()) continue;
        diff.push_back(hv - it->second);
        if (hv > it->second + 1e-12) ++wins;
        else if (hv < it->second - 1e-12) ++losses;
        else ++ties;
      }
      if (diff.empty()) continue;
      std::printf("paired %s vs %s: hypervolume higher on %d %s, lower on %d, equal on %d; median difference "
                  "%+.3f [%+.3f, %+.3f]; sign test p = %.2g\n",
                  kMethods[a].key.c_str(), kMethods[b].key.c_str(), wins, unit, losses, ties, quantile(diff, 0.5),
                  quantile(diff, 0.0), quantile(diff, 1.0), signTest(wins, losses));
    }
}

HypervolumesBySeed printSummary(const std::string& scenario, std::vector<Run>& runs) {
  std::vector<double> best, worst;
  computeHypervolumes(runs, best, worst);
  std::printf("\nscenario %s: %zu runs; normalisation over all front points: time [%.4g, %.4g] s, safety [%.4g, "
              "%.4g], energy [%.4g, %.4g] J; reference (1.1, 1.1, 1.1), hypervolume of the unit cube's corner "
              "box = 1.331\n",
              scenario.c_str(), runs.size(), best[0], worst[0], best[1], worst[1], best[2], worst[2]);
  std::vector<double> initial;
  for (const auto& r : runs)
    if (r.method == runs.front().method && r.initial_feasible >= 0) initial.push_back(r.initial_feasible);
  if (!initial.empty())
    std::printf("feasible members of the initial population (per seed, the same for every method): %s\n",
                cell(initial, "%.0f").c_str());
  std::printf("| method | runs | ok | front | rejected | hypervolume | hypervolume (ok runs) | best time (s) | "
              "best safety | best energy (J) | evaluations | optimisation wall (ms) | plan CPU (ms) |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  HypervolumesBySeed hv_by_seed;
  for (const auto& m : kMethods) {
    std::vector<double> front, rejected, hv, hv_ok, bt, bs, be, ev, ms, cpu;
    int count = 0, ok = 0;
    for (const auto& r : runs) {
      if (r.method != m.key) continue;
      ++count;
      ok += r.status == "ok";
      front.push_back(r.front);
      rejected.push_back(r.rejected);
      hv.push_back(r.hypervolume);
      if (r.status == "ok") hv_ok.push_back(r.hypervolume);
      bt.push_back(r.best_time);
      bs.push_back(r.best_safety);
      be.push_back(r.best_energy);
      ev.push_back(static_cast<double>(r.evaluations));
      ms.push_back(r.optimisation_ms);
      cpu.push_back(r.plan_cpu_ms);
      hv_by_seed[m.key][{r.scenario, r.seed}] = r.hypervolume;
    }
    if (count == 0) continue;
    std::printf("| %s | %d | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", m.label.c_str(), count,
                ok, cell(front, "%.0f").c_str(), cell(rejected, "%.0f").c_str(), cell(hv, "%.3f").c_str(),
                cell(hv_ok, "%.3f").c_str(), cell(bt, "%.2f").c_str(),
                cell(bs, "%.3f").c_str(), cell(be, "%.0f").c_str(), cell(ev, "%.0f").c_str(),
                cell(ms, "%.0f").c_str(), cell(cpu, "%.0f").c_str());
  }
  printPaired(hv_by_seed, "seeds");
  return hv_by_seed;
}

const char* kRunsHeader =
    "scenario,method,seed,status,front,rejected_by_dense_check,rope_nodes,rope_length_m,best_time_s,best_safety,"
    "best_energy_J,evaluations,seeding_ms,optimisation_ms,plan_cpu_ms,initial_feasible";

/// The planner's initial population (src/planner/planner.cpp, step 2, without warm start or pinned tangent,
/// which this program does not use), rebuilt from the rope to count its feasible members: the share of
/// infeasible individuals at the start is what separates constrained domination from the death penalty.
int initialFeasible(const PlanningProblem& problem, const PlannerSettings& settings, const std::vector<Vec3>& nodes) {
  const TrajectoryEvaluator evaluator(trajectoryProblemDefinition(problem, settings, nodes));
  const std::vector<double> lower = evaluator.lowerBounds(), upper = evaluator.upperBounds();
  std::vector<std::vector<double>> initial;
  for (double fraction : {0.5, 0.25, 0.1}) {
    const double speed = std::max(problem.limits.min_speed, fraction * problem.limits.max_speed);
    initial = initialPopulation(evaluator, nodes, settings, speed);
    for (auto& z : initial)
      for (std::size_t k = 0; k < z.size(); ++k) z[k] = std::clamp(z[k], lower[k], upper[k]);
    if (evaluator.evaluate(initial.front()).feasible()) break;
  }
  int feasible = 0;
  for (const auto& z : initial) feasible += evaluator.evaluate(z).feasible();
  return feasible;
}

void writeRun(std::FILE* runs_csv, std::FILE* fronts_csv, const std::string& scenario, const Run& r) {
  std::fprintf(runs_csv, "%s,%s,%llu,%s,%d,%d,%d,%.6f,%.9g,%.9g,%.9g,%zu,%.3f,%.3f,%.3f,%d\n", scenario.c_str(),
               r.method.c_str(), static_cast<unsigned long long>(r.seed), r.status.c_str(), r.front, r.rejected,
               r.rope_nodes, r.rope_length, r.best_time, r.best_safety, r.best_energy, r.evaluations,
               r.seeding_ms, r.optimisation_ms, r.plan_cpu_ms, r.initial_feasible);
  for (const auto& p : r.points)
    std::fprintf(fronts_csv, "%s,%s,%llu,%.17g,%.17g,%.17g\n", scenario.c_str(), r.method.c_str(),
                 static_cast<unsigned long long>(r.seed), p[0], p[1], p[2]);
  std::fflush(runs_csv);
  std::fflush(fronts_csv);
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(item);
  return out;
}

/// Reads PREFIX.runs.csv and PREFIX.fronts.csv for each comma-separated prefix, prints the summary of each
/// scenario (runs grouped by the scenario column; the normalisation is per scenario), then the paired
/// comparison pooled over all (scenario, seed) pairs.
int recompute(const std::string& prefixes) {
  std::vector<Run> runs;
  std::map<std::tuple<std::string, std::string, std::uint64_t>, std::size_t> index;
  for (const std::string& prefix : splitCsv(prefixes)) {
    std::ifstream runs_in(prefix + ".runs.csv"), fronts_in(prefix + ".fronts.csv");
    if (!runs_in || !fronts_in) {
      std::fprintf(stderr, "error: --recompute %s: cannot read %s.runs.csv and %s.fronts.csv\n", prefix.c_str(),
                   prefix.c_str(), prefix.c_str());
      return 1;
    }
    std::string line;
    std::getline(runs_in, line);
    while (std::getline(runs_in, line)) {
      const auto f = splitCsv(line);
      if (f.size() < 14) continue;
      Run r;
      r.scenario = f[0];
      r.method = f[1];
      r.seed = std::stoull(f[2]);
      r.status = f[3];
      r.front = std::stoi(f[4]);
      r.rejected = std::stoi(f[5]);
      r.best_time = std::stod(f[8]);
      r.best_safety = std::stod(f[9]);
      r.best_energy = std::stod(f[10]);
      r.evaluations = std::stoull(f[11]);
      r.optimisation_ms = std::stod(f[13]);
      if (f.size() > 14) r.plan_cpu_ms = std::stod(f[14]);
      if (f.size() > 15) r.initial_feasible = std::stoi(f[15]);
      index[{r.scenario, r.method, r.seed}] = runs.size();
      runs.push_back(r);
    }
    std::getline(fronts_in, line);
    while (std::getline(fronts_in, line)) {
      const auto f = splitCsv(line);
      if (f.size() < 6) continue;
      const auto it = index.find({f[0], f[1], std::stoull(f[2])});
      if (it != index.end())
        runs[it->second].points.push_back({std::stod(f[3]), std::stod(f[4]), std::stod(f[5])});
    }
  }
  std::vector<std::string> scenarios;
  for (const auto& r : runs)
    if (std::find(scenarios.begin(), scenarios.end(), r.scenario) == scenarios.end())
      scenarios.push_back(r.scenario);
  HypervolumesBySeed pooled;
  for (const auto& name : scenarios) {
    std::vector<Run> group;
    for (const auto& r : runs)
      if (r.scenario == name) group.push_back(r);
    for (const auto& [method, values] : printSummary(name, group))
      pooled[method].insert(values.begin(), values.end());
  }
  if (scenarios.size() > 1) {
    std::printf("\npooled over %zu scenarios:\n", scenarios.size());
    printPaired(pooled, "(scenario, seed) pairs");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  std::string scenario_file = std::string(ARENA_SOURCE_DIR) + "/examples/powerline.yaml";
  std::string out = "compare", methods = "cd,dp,pagmo";
  int runs = 10, generations = -1, population = -1;
  std::uint64_t first_seed = 1;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--recompute" && has_value) return recompute(argv[i + 1]);
    if (!has_value) {
      std::fprintf(stderr, "error: %s: unknown option or missing value (see the file comment)\n", a.c_str());
      return 2;
    }
    const std::string v = argv[++i];
    if (a == "--scenario") scenario_file = v;
    else if (a == "--runs") runs = std::atoi(v.c_str());
    else if (a == "--first-seed") first_seed = std::strtoull(v.c_str(), nullptr, 10);
    else if (a == "--generations") generations = std::atoi(v.c_str());
    else if (a == "--population") population = std::atoi(v.c_str());
    else if (a == "--methods") methods = v;
    else if (a == "--out") out = v;
    else {
      std::fprintf(stderr, "error: %s: unknown option (see the file comment)\n", a.c_str());
      return 2;
    }
  }
  if (runs < 1) {
    std::fprintf(stderr, "error: --runs = %d: must be >= 1\n", runs);
    return 2;
  }
  std::vector<const Method*> selected;
  for (const auto& m : kMethods)
    if (("," + methods + ",").find("," + m.key + ",") != std::string::npos) selected.push_back(&m);
  if (selected.empty()) {
    std::fprintf(stderr, "error: --methods = %s: expected a comma-separated subset of cd,dp,pagmo\n",
                 methods.c_str());
    return 2;
  }

  try {
    const Scenario scenario = loadScenario(scenario_file);
    const LoadedEnvironment loaded = buildEnvironment(scenario);
    const PlanningProblem problem = planningProblem(scenario, loaded.environment);
    std::fprintf(stderr, "%s: map %.0f ms, distance field %.0f ms\n", scenario_file.c_str(), loaded.map_load_ms,
                 loaded.distance_field_ms);
    std::FILE* runs_csv = std::fopen((out + ".runs.csv").c_str(), "w");
    std::FILE* fronts_csv = std::fopen((out + ".fronts.csv").c_str(), "w");
    if (!runs_csv || !fronts_csv) {
      std::fprintf(stderr, "error: --out = %s: cannot write %s.runs.csv / .fronts.csv\n", out.c_str(), out.c_str());
      return 1;
    }
    std::fprintf(runs_csv, "%s\n", kRunsHeader);
    std::fprintf(fronts_csv, "scenario,method,seed,time_s,safety,energy_J\n");
    const std::string name = scenario.name.empty() ? scenario_file : scenario.name;
    std::vector<Run> all;
    for (int k = 0; k < runs; ++k) {
      const std::uint64_t seed = first_seed + static_cast<std::uint64_t>(k);
      for (const Method* m : selected) {
        // The scenario's planner settings (paper defaults unless it says otherwise), one thread, no deadline
        // and no early stop, so that every method spends exactly N_pop (N_gen + 1) evaluations.
        PlannerSettings s = scenario.planner;
        if (generations >= 0) s.generations = generations;
        if (population > 0) s.population = population;
        s.seed = seed;
        s.threads = 1;
        s.time_limit = 0;
        s.stall_generations = 0;
        s.optimizer = m->optimizer;
        s.constraint_handling = m->handling;
        Run r;
        r.scenario = name;
        r.method = m->key;
        r.seed = seed;
        try {
          const double cpu0 = threadCpuMs();
          const PlanResult result = plan(problem, s);
          r.plan_cpu_ms = threadCpuMs() - cpu0;
          r.status = toString(result.status);
          r.reason = result.reason;
          r.front = static_cast<int>(result.pareto.size());
          r.rejected = result.rejected_by_dense_check;
          r.rope_nodes = static_cast<int>(result.seed_path.nodes.size());
          r.rope_length = result.seed_path.length;
          if (result.seed_path.status == SeedStatus::ok)
            r.initial_feasible = initialFeasible(problem, s, result.seed_path.nodes);
          r.evaluations = result.evaluations;
          r.seeding_ms = result.timing.seeding_ms;
          r.optimisation_ms = result.timing.optimisation_ms;
          for (const auto& t : result.pareto) {
            const auto& e = t.evaluation;
            r.points.push_back({e.time, e.safety, e.energy});
            r.best_time = std::isnan(r.best_time) ? e.time : std::min(r.best_time, e.time);
            r.best_safety = std::isnan(r.best_safety) ? e.safety : std::min(r.best_safety, e.safety);
            r.best_energy = std::isnan(r.best_energy) ? e.energy : std::min(r.best_energy, e.energy);
          }
        } catch (const InvalidInput& e) {
          r.status = "error";
          std::fprintf(stderr, "seed %llu %s: %s\n", static_cast<unsigned long long>(seed), m->key.c_str(), e.what());
        }
        std::fprintf(stderr,
                     "seed %llu %-5s: %s, front %d, rejected %d, rope %d nodes %.2f m, initial feasible %d, best "
                     "time %.3f s safety %.4f energy %.1f J, %zu evaluations, optimisation %.0f ms, plan CPU "
                     "%.0f ms\n",
                     static_cast<unsigned long long>(seed), m->key.c_str(), r.status.c_str(), r.front, r.rejected,
                     r.rope_nodes, r.rope_length, r.initial_feasible, r.best_time, r.best_safety, r.best_energy,
                     r.evaluations, r.optimisation_ms, r.plan_cpu_ms);
        if (!r.reason.empty()) std::fprintf(stderr, "  reason: %s\n", r.reason.c_str());
        writeRun(runs_csv, fronts_csv, name, r);
        all.push_back(std::move(r));
      }
    }
    std::fclose(runs_csv);
    std::fclose(fronts_csv);
    printSummary(name, all);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
