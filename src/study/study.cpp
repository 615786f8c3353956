#include "arena/study/study.hpp"

#include <cmath>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <set>

#include "arena/core/error.hpp"
#include "arena/core/parallel.hpp"

namespace arena::study {
namespace {

std::string fixed(double value, int digits = 1) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

int stepsOf(double step) {
  require(std::isfinite(step) && step > 0 && step <= 1, "step", step, "must be in (0, 1]");
  const double inverse = 1.0 / step;
  const int n = static_cast<int>(std::lround(inverse));
  require(std::abs(inverse - n) < 1e-6 && n <= 100, "step", step, "1/step must be an integer up to 100");
  return n;
}

int digitsOf(int steps) { return steps <= 10 ? 1 : (steps <= 100 ? 2 : 3); }

void requireRuns(int runs) { require(runs >= 1, "runs", runs, "must be at least 1"); }

// The budget and the run's counts, for a plan (PlanResult) or a benchmark run (BenchmarkResult) alike.
template <class Run>
void recordRun(const PlannerSettings& s, const Run& r, StudyRecord& record) {
  record.method = s.method;
  record.node_spacing = s.node_spacing;
  record.generations = s.generations;
  record.population = s.population;
  record.generations_run = r.generations_run;
  record.evaluations = r.evaluations;
  record.rejected_by_dense_check = r.rejected_by_dense_check;
  record.total_ms = r.timing.total_ms;
}

}  // namespace

const char* toString(StudyKind kind) {
  switch (kind) {
    case StudyKind::benchmark: return "benchmark";
    case StudyKind::sensitivity: return "sensitivity";
    case StudyKind::risks: return "risks";
  }
  return "unknown";
}

StudyKind parseStudyKind(const std::string& text, const std::string& field) {
  if (text == "benchmark") return StudyKind::benchmark;
  if (text == "sensitivity") return StudyKind::sensitivity;
  if (text == "risks") return StudyKind::risks;
  throw InvalidInput(field + " = '" + text + "': expected benchmark, sensitivity or risks");
}

FrontMember frontMember(const PlannedTrajectory& t) {
  FrontMember m;
  m.time = t.evaluation.time;
  m.safety = t.evaluation.safety;
  m.energy = t.evaluation.energy;
  m.duration_s = t.metrics.duration_s;
  m.energy_J = t.metrics.energy_J;
  m.length_m = t.metrics.length_m;
  m.mean_clearance_m = t.metrics.mean_clearance_m;
  m.min_clearance_m = t.metrics.min_clearance_m;
  return m;
}

VoteCandidate voteCandidate(const FrontMember& m) {
  VoteCandidate c;
  c.objectives = {m.time, m.safety, m.energy};
  c.duration_s = m.duration_s;
  c.energy_J = m.energy_J;
  c.min_clearance_m = m.min_clearance_m;
  c.mean_clearance_m = m.mean_clearance_m;
  return c;
}

std::vector<VoteCandidate> voteCandidates(const std::vector<FrontMember>& front) {
  std::vector<VoteCandidate> out;
  out.reserve(front.size());
  for (const auto& m : front) out.push_back(voteCandidate(m));
  return out;
}

std::uint64_t runSeed(std::uint64_t study_seed, const std::string& key) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : key) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::uint64_t z = study_seed + 0x9E3779B97F4A7C15ull * (h | 1);  // splitmix64
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return z >> 1;  // below 2^63: exact in every JSON reader that keeps integers
}

std::string budgetTag(const PlannerSettings& s) {
  const PlannerSettings paper = paperBenchmarkSettings(s);
  const std::string method = s.method == PlannerMethod::arena ? "" : "method=" + plannerMethodName(s.method);
  if (s.node_spacing == paper.node_spacing && s.generations == paper.generations && s.population == paper.population)
    return method;
  char text[96];
  std::snprintf(text, sizeof text, "ds=%g,gen=%d,pop=%d", s.node_spacing, s.generations, s.population);
  return method.empty() ? std::string(text) : std::string(text) + "," + method;
}

std::vector<StudyTask> benchmarkTasks(int runs, std::uint64_t study_seed, const std::vector<Objective>& objectives,
                                      const std::string& budget_tag) {
  requireRuns(runs);
  require(!objectives.empty(), "objectives", "none", "name at least one objective");
  std::vector<StudyTask> tasks;
  for (Objective o : objectives)
    for (int r = 0; r < runs; ++r) {
      StudyTask t;
      t.kind = StudyKind::benchmark;
      t.objective = o;
      t.run = r;
      t.key = std::string(toString(o)) + (budget_tag.empty() ? "" : "/" + budget_tag) + "/run=" + std::to_string(r);
      t.seed = runSeed(study_seed, t.key);
      tasks.push_back(t);
    }
  return tasks;
}

std::vector<StudyTask> sensitivityTasks(int runs, double step, std::uint64_t study_seed) {
  requireRuns(runs);
  const int n = stepsOf(step);
  const int digits = digitsOf(n);
  std::vector<StudyTask> tasks;
  for (int i = 0; i <= n; ++i)        // k_T = i / n
    for (int j = 0; i + j <= n; ++j)  // k_S = j / n, k_E = 1 - k_T - k_S
      for (int r = 0; r < runs; ++r) {
        StudyTask t;
        t.kind = StudyKind::sensitivity;
        t.run = r;
        t.coefficients.time = static_cast<double>(i) / n;
        t.coefficients.safety = static_cast<double>(j) / n;
        t.coefficients.energy = static_cast<double>(n - i - j) / n;
        t.key = "kT=" + fixed(t.coefficients.time, digits) + ",kS=" + fixed(t.coefficients.safety, digits) +
                ",kE=" + fixed(t.coefficients.energy, digits) + "/run=" + std::to_string(r);
        t.seed = runSeed(study_seed, t.key);
        tasks.push_back(t);
      }
  return tasks;
}

std::vector<StudyTask> riskTasks(int runs, double step, const std::vector<std::string>& risks,
                                 std::uint64_t study_seed, bool shared_fronts) {
  requireRuns(runs);
  const int n = stepsOf(step);
  const int digits = digitsOf(n);
  require(!risks.empty(), "risks", "none", "name at least one risk");
  std::set<std::string> seen;
  std::vector<StudyTask> tasks;
  for (const auto& risk : risks) {
    parseRisks(risk + "=0");  // throws InvalidInput for an unknown name
    require(seen.insert(risk).second, "risks", "'" + risk + "'", "named twice");
    for (int i = 0; i <= n; ++i)
      for (int r = 0; r < runs; ++r) {
        StudyTask t;
        t.kind = StudyKind::risks;
        t.run = r;
        t.risk = risk;
        t.level = static_cast<double>(i) / n;
        const std::string run = (shared_fronts ? "front=" : "run=") + std::to_string(r);
        t.key = risk + "=" + fixed(t.level, digits) + "/" + run;
        t.seed = runSeed(study_seed, shared_fronts ? run : t.key);
        tasks.push_back(t);
      }
  }
  return tasks;
}

std::vector<std::vector<StudyTask>> groupBySeed(const std::vector<StudyTask>& tasks) {
  std::vector<std::vector<StudyTask>> groups;
  std::map<std::uint64_t, std::size_t> group_of;
  for (const auto& t : tasks) {
    const auto [it, fresh] = group_of.emplace(t.seed, groups.size());
    if (fresh) groups.emplace_back();
    groups[it->second].push_back(t);
  }
  return groups;
}

std::vector<StudyTask> shardTasks(const std::vector<StudyTask>& tasks, int index, int count, bool whole_groups) {
  require(count >= 1, "--shard count", count, "must be at least 1");
  require(index >= 0 && index < count, "--shard index", index, "must be in [0, " + std::to_string(count) + ")");
  std::vector<StudyTask> mine;
  if (whole_groups) {
    const auto groups = groupBySeed(tasks);
    for (std::size_t g = static_cast<std::size_t>(index); g < groups.size(); g += static_cast<std::size_t>(count))
      mine.insert(mine.end(), groups[g].begin(), groups[g].end());
    return mine;
  }
  for (std::size_t i = static_cast<std::size_t>(index); i < tasks.size(); i += static_cast<std::size_t>(count))
    mine.push_back(tasks[i]);
  return mine;
}

std::pair<int, int> parseShard(const std::string& text) {
  const auto slash = text.find('/');
  const std::string bad = "'" + text + "'";
  require(slash != std::string::npos && slash > 0 && slash + 1 < text.size(), "--shard", bad,
          "expected i/n, e.g. 0/8 (i from 0 to n-1)");
  int index = 0, count = 0;
  std::size_t used_i = 0, used_n = 0;
  try {
    index = std::stoi(text.substr(0, slash), &used_i);
    count = std::stoi(text.substr(slash + 1), &used_n);
  } catch (const std::exception&) {
    throw InvalidInput("--shard = " + bad + ": expected i/n with integers, e.g. 0/8");
  }
  require(used_i == slash && used_n == text.size() - slash - 1, "--shard", bad, "expected i/n with integers, e.g. 0/8");
  require(count >= 1, "--shard", bad, "n must be at least 1");
  require(index >= 0 && index < count, "--shard", bad, "i must be in [0, n)");
  return {index, count};
}

int selectForTask(const StudyTask& task, SelectionMethod selection, const std::vector<FrontMember>& front,
                  const VotingCoefficients& base, VotingCoefficients& coefficients) {
  require(task.kind != StudyKind::benchmark, "task " + task.key, toString(task.kind), "a benchmark run is not voted");
  const std::vector<VoteCandidate> candidates = voteCandidates(front);
  if (task.kind == StudyKind::sensitivity) {
    coefficients = task.coefficients;
    coefficients.clearance = 0.0;  // the point's weights as they are, under either rule
    if (selection == SelectionMethod::arena) return static_cast<int>(arenaVote(candidates, coefficients));
    std::vector<std::array<double, 3>> objectives;
    for (const auto& c : candidates) objectives.push_back(c.objectives);
    return static_cast<int>(vote(objectives, coefficients));
  }
  const MissionRisks risks = parseRisks(task.risk + "=" + describe(task.level));
  return static_cast<int>(selectMember(selection, candidates, risks, base, &coefficients));
}

StudyRecord runTask(const StudyTask& task, const PlanningProblem& problem, const PlannerSettings& plan_settings,
                    const PlannerSettings& benchmark_settings, const VotingCoefficients& base,
                    SelectionMethod selection, const std::string& scenario_name) {
  if (task.kind == StudyKind::benchmark) {
    StudyRecord record;
    record.task = task;
    record.scenario = scenario_name;
    PlannerSettings s = benchmark_settings;
    s.seed = task.seed;
    const BenchmarkResult r = runSingleObjective(problem, s, task.objective);
    record.status = toString(r.status);
    record.reason = r.reason;
    if (r.best) record.front.push_back(frontMember(*r.best));
    recordRun(s, r, record);
    return record;
  }
  return runSharedFront({task}, problem, plan_settings, base, selection, scenario_name).front();
}

std::vector<StudyRecord> runSharedFront(const std::vector<StudyTask>& tasks, const PlanningProblem& problem,
                                        const PlannerSettings& plan_settings, const VotingCoefficients& base,
                                        SelectionMethod selection, const std::string& scenario_name) {
  require(!tasks.empty(), "tasks", "none", "a shared front needs at least one task");
  for (const auto& t : tasks) {
    require(t.kind != StudyKind::benchmark, "task " + t.key, toString(t.kind), "benchmarks share no front");
    require(t.seed == tasks.front().seed, "task " + t.key + " seed", t.seed,
            "differs from the group's " + std::to_string(tasks.front().seed));
  }
  PlannerSettings s = plan_settings;
  s.seed = tasks.front().seed;
  const PlanResult r = plan(problem, s);
  StudyRecord planned;
  planned.scenario = scenario_name;
  planned.status = toString(r.status);
  planned.reason = r.reason;
  planned.selection = selection;
  for (const auto& t : r.pareto) planned.front.push_back(frontMember(t));
  recordRun(s, r, planned);
  std::vector<StudyRecord> records;
  for (const auto& task : tasks) {
    StudyRecord record = planned;
    record.task = task;
    if (record.front.empty()) {
      // No front to vote on: the coefficients the vote would have used.
      if (task.kind == StudyKind::sensitivity) {
        record.coefficients = task.coefficients;
        record.coefficients.clearance = 0.0;
      } else {
        record.coefficients =
            selectionCoefficients(selection, parseRisks(task.risk + "=" + describe(task.level)), base);
      }
    } else {
      record.selected = selectForTask(task, selection, record.front, base, record.coefficients);
    }
    records.push_back(std::move(record));
  }
  return records;
}

void runTaskGroups(const std::vector<std::vector<StudyTask>>& groups, int threads,
                   const std::function<std::vector<StudyRecord>(const std::vector<StudyTask>&)>& run,
                   const std::function<void(const StudyRecord&)>& done) {
  require(threads >= 1, "--threads", threads, "must be at least 1");
  std::mutex lock;
  parallelFor(groups.size(), threads, [&](std::size_t i) {
    const std::vector<StudyRecord> records = run(groups[i]);
    std::lock_guard<std::mutex> guard(lock);
    for (const auto& record : records) done(record);
  });
}

}  // namespace arena::study
