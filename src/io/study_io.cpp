#include "arena/io/study_io.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <tuple>

#include <nlohmann/json.hpp>

#include "arena/core/error.hpp"
#include "arena/planner/planner.hpp"
#include "format/json_document.hpp"
#include "io/selection_json.hpp"

namespace arena::study {
namespace {

using nlohmann::json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

json num(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
json coefficientsJson(const VotingCoefficients& k) {
  return {{"time", num(k.time)}, {"safety", num(k.safety)}, {"energy", num(k.energy)}};
}

const json& field(const json& j, const char* key, const std::string& where) {
  if (!j.is_object() || !j.contains(key)) throw InvalidInput(where + ": " + key + ": missing");
  return j[key];
}
double number(const json& j, const char* key, const std::string& where) {
  const json& v = field(j, key, where);
  if (v.is_null()) return kNaN;
  if (!v.is_number()) throw InvalidInput(where + ": " + key + " = " + v.dump() + ": expected a number");
  return v.get<double>();
}
std::string text(const json& j, const char* key, const std::string& where) {
  const json& v = field(j, key, where);
  if (!v.is_string()) throw InvalidInput(where + ": " + key + " = " + v.dump() + ": expected a string");
  return v.get<std::string>();
}
long long integer(const json& j, const char* key, const std::string& where) {
  const json& v = field(j, key, where);
  if (!v.is_number_integer()) throw InvalidInput(where + ": " + key + " = " + v.dump() + ": expected an integer");
  return v.get<long long>();
}
VotingCoefficients parseCoefficients(const json& j, const std::string& where, bool clearance = false) {
  VotingCoefficients k{number(j, "time", where), number(j, "safety", where), number(j, "energy", where), 0.0};
  if (clearance && j.contains("clearance")) k.clearance = number(j, "clearance", where);
  for (const double v : {k.time, k.safety, k.energy, k.clearance})
    if (!(v >= 0 && std::isfinite(v)))  // null reads as NaN
      throw InvalidInput(where + " = " + j.dump() + ": coefficients are finite and >= 0");
  return k;
}

json statsJson(const Stats& s) {
  return {{"n", s.n}, {"mean", num(s.mean)}, {"sd", num(s.sd)}, {"min", num(s.min)}, {"median", num(s.median)},
          {"max", num(s.max)}};
}
json memberJson(const FrontMember& m) {
  return {{"time", num(m.time)}, {"safety", num(m.safety)}, {"energy", num(m.energy)},
          {"duration_s", num(m.duration_s)}, {"energy_J", num(m.energy_J)}, {"length_m", num(m.length_m)},
          {"mean_clearance_m", num(m.mean_clearance_m)}, {"min_clearance_m", num(m.min_clearance_m)}};
}
const char* kObjectives[3] = {"time", "safety", "energy"};

json qualitySummaryJson(const QualitySummary& q) {
  json gap, excess, cov;
  for (int j = 0; j < 3; ++j) {
    gap[kObjectives[j]] = statsJson(q.gap_percent[j]);
    excess[kObjectives[j]] = statsJson(q.excess[j]);
    cov[toString(static_cast<Metric>(j))] = statsJson(q.coverage_percent[j]);
  }
  return {{"fronts", q.fronts}, {"hypervolume", statsJson(q.hypervolume)}, {"gap_percent", gap},
          {"excess", excess}, {"coverage_percent", cov}};
}

json benchmarksObject(const Benchmarks& b) {
  json out;
  out["scenario"] = b.scenario;
  json per;
  for (int j = 0; j < 3; ++j) {
    per[kObjectives[j]] = {{"runs", b.runs[j]}, {"feasible_runs", b.feasible_runs[j]},
                           {"value", num(b.value(j))}, {"values", statsJson(b.values[j])},
                           {"run_ms", statsJson(b.run_ms[j])},
                           {"best", b.best[j] ? memberJson(*b.best[j]) : json(nullptr)}};
  }
  out["objectives"] = per;
  if (b.complete()) {
    const auto n = b.nadir();
    out["nadir"] = {{"time", num(n[0])}, {"safety", num(n[1])}, {"energy", num(n[2])}};
    json ranges;
    for (int k = 0; k < 3; ++k) {
      const Interval r = b.range(static_cast<Metric>(k));
      ranges[toString(static_cast<Metric>(k))] = {num(r.lo), num(r.hi)};
    }
    out["metric_ranges"] = ranges;
  }
  return out;
}

std::string fmt(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
std::string pct(double v) { return std::isfinite(v) ? fmt(v, 1) + " %" : "–"; }

std::string qualityMarkdown(const QualitySummary& q) {
  std::ostringstream md;
  md << "| front indicator (" << q.fronts << " fronts) | median | best | worst |\n|---|---|---|---|\n";
  const char* gap_names[3] = {"fastest: gap to the time benchmark", "safest: gap to the safety benchmark",
                              "most efficient: gap to the energy benchmark"};
  for (int j = 0; j < 3; ++j)
    md << "| " << gap_names[j] << " | " << pct(q.gap_percent[j].median) << " | " << pct(q.gap_percent[j].min)
       << " | " << pct(q.gap_percent[j].max) << " |\n";
  md << "| safest: excess over the safety benchmark (absolute) | " << fmt(q.excess[1].median, 4) << " | "
     << fmt(q.excess[1].min, 4) << " | " << fmt(q.excess[1].max, 4) << " |\n";
  const char* cov_names[3] = {"coverage of the mean-clearance range", "coverage of the duration range",
                              "coverage of the energy range"};
  for (int k = 0; k < 3; ++k)
    md << "| " << cov_names[k] << " | " << pct(q.coverage_percent[k].median) << " | "
       << pct(q.coverage_percent[k].max) << " | " << pct(q.coverage_percent[k].min) << " |\n";
  md << "| hypervolume (normalised, ref. 1.1³ = 1.331) | " << fmt(q.hypervolume.median, 3) << " | "
     << fmt(q.hypervolume.max, 3) << " | " << fmt(q.hypervolume.min, 3) << " |\n";
  return md.str();
}

/// Sort key of a record.
std::tuple<int, std::string, int, long long, long long, std::string, long long, int> sortKey(const StudyRecord& r) {
  auto milli = [](double v) { return std::isfinite(v) ? std::llround(v * 1e6) : 0LL; };
  return {static_cast<int>(r.task.kind), r.scenario, static_cast<int>(r.task.objective),
          -milli(r.task.coefficients.time), -milli(r.task.coefficients.safety), r.task.risk, milli(r.task.level),
          r.task.run};
}

}  // namespace

const std::vector<std::string>& frontColumns() {
  static const std::vector<std::string> columns{"time",     "safety",   "energy",           "duration_s",
                                                "energy_J", "length_m", "mean_clearance_m", "min_clearance_m"};
  return columns;
}

std::string recordJson(const StudyRecord& r) {
  json j;
  j["schema_version"] = kStudySchemaVersion;
  j["study"] = toString(r.task.kind);
  j["scenario"] = r.scenario;
  j["key"] = r.task.key;
  j["run"] = r.task.run;
  j["seed"] = r.task.seed;
  if (r.task.kind == StudyKind::benchmark) j["objective"] = toString(r.task.objective);
  if (r.task.kind == StudyKind::sensitivity) j["point"] = coefficientsJson(r.task.coefficients);
  if (r.task.kind == StudyKind::risks) {
    j["risk"] = r.task.risk;
    j["level"] = r.task.level;
  }
  j["status"] = r.status;
  j["reason"] = r.reason;
  j["budget"] = {{"node_spacing", r.node_spacing}, {"generations", r.generations}, {"population", r.population}};
  j["method"] = plannerMethodName(r.method);
  j["generations_run"] = r.generations_run;
  j["evaluations"] = r.evaluations;
  j["rejected_by_dense_check"] = r.rejected_by_dense_check;
  j["total_ms"] = num(r.total_ms);
  if (r.task.kind != StudyKind::benchmark) {
    j["selection"] = toString(r.selection);
    j["coefficients"] = selectionCoefficientsJson(r.coefficients, r.selection);
    j["selected"] = r.selected;
  }
  j["front_columns"] = frontColumns();
  json rows = json::array();
  for (const auto& m : r.front)
    rows.push_back({num(m.time), num(m.safety), num(m.energy), num(m.duration_s), num(m.energy_J), num(m.length_m),
                    num(m.mean_clearance_m), num(m.min_clearance_m)});
  j["front"] = rows;
  return j.dump();
}

StudyRecord parseRecord(const std::string& line, const std::string& where) {
  const json j = parseJsonLine(line, where);
  if (!j.is_object()) throw InvalidInput(where + ": expected a JSON object per line");
  const long long version = integer(j, "schema_version", where);
  if (version != kStudySchemaVersion)
    throw InvalidInput(where + ": schema_version = " + std::to_string(version) + ": this arena reads version " +
                       std::to_string(kStudySchemaVersion));
  StudyRecord r;
  r.task.kind = parseStudyKind(text(j, "study", where), where + ": study");
  r.scenario = text(j, "scenario", where);
  if (r.scenario.empty()) throw InvalidInput(where + ": scenario = \"\": expected the scenario's name");
  r.task.key = text(j, "key", where);
  r.task.run = static_cast<int>(integer(j, "run", where));
  const json& seed = field(j, "seed", where);
  if (!seed.is_number_unsigned() && !(seed.is_number_integer() && seed.get<long long>() >= 0))
    throw InvalidInput(where + ": seed = " + seed.dump() + ": expected a non-negative integer");
  r.task.seed = seed.get<std::uint64_t>();
  if (r.task.kind == StudyKind::benchmark) r.task.objective = parseObjective(text(j, "objective", where), where + ": objective");
  if (r.task.kind == StudyKind::sensitivity) r.task.coefficients = parseCoefficients(field(j, "point", where), where + ": point");
  if (r.task.kind == StudyKind::risks) {
    r.task.risk = text(j, "risk", where);
    try {
      parseRisks(r.task.risk + "=0");
    } catch (const InvalidInput&) {  // its message speaks of --risks
      throw InvalidInput(where + ": risk = \"" + r.task.risk +
                         "\": expected wind, communication, localization or battery");
    }
    r.task.level = number(j, "level", where);
    if (!(r.task.level >= 0 && r.task.level <= 1))
      throw InvalidInput(where + ": level = " + j["level"].dump() + ": a risk level is in [0, 1]");
  }
  r.status = text(j, "status", where);
  const std::optional<PlanStatus> status = parsePlanStatus(r.status);
  if (!status) throw InvalidInput(where + ": status = \"" + r.status + "\": expected " + kPlanStatusNames);
  r.reason = text(j, "reason", where);
  const json& budget = field(j, "budget", where);
  r.node_spacing = number(budget, "node_spacing", where + ": budget");
  r.generations = static_cast<int>(integer(budget, "generations", where + ": budget"));
  r.population = static_cast<int>(integer(budget, "population", where + ": budget"));
  if (!(r.node_spacing > 0) || r.generations < 1 || r.population < 2)
    throw InvalidInput(where + ": budget = " + budget.dump() +
                       ": node_spacing must be positive, generations at least 1, population at least 2");
  if (j.contains("method")) {  // records written before planner.method: arena's
    const std::string name = text(j, "method", where);
    if (name != "arena" && name != "paper")
      throw InvalidInput(where + ": method = \"" + name + "\": expected arena or paper");
    r.method = parsePlannerMethod(name);
  }
  r.generations_run = static_cast<int>(integer(j, "generations_run", where));
  r.evaluations = static_cast<std::size_t>(integer(j, "evaluations", where));
  r.rejected_by_dense_check = static_cast<int>(integer(j, "rejected_by_dense_check", where));
  r.total_ms = number(j, "total_ms", where);
  if (r.task.kind != StudyKind::benchmark) {
    // Records written before the arena selection have no `selection`: the paper's vote.
    if (j.contains("selection")) {
      const std::string name = text(j, "selection", where);
      const std::optional<SelectionMethod> method = parseSelectionMethod(name);
      if (!method) throw InvalidInput(where + ": selection = \"" + name + "\": expected arena or paper");
      r.selection = *method;
    }
    r.coefficients = parseCoefficients(field(j, "coefficients", where), where + ": coefficients", true);
    if (r.selection == SelectionMethod::paper && r.coefficients.clearance != 0.0)
      throw InvalidInput(where + ": coefficients = " + j["coefficients"].dump() +
                         ": the paper's vote has no clearance weight");
    r.selected = static_cast<int>(integer(j, "selected", where));
  }
  const json& columns = field(j, "front_columns", where);
  if (columns != json(frontColumns()))
    throw InvalidInput(where + ": front_columns = " + columns.dump() + ": expected " + json(frontColumns()).dump());
  const json& rows = field(j, "front", where);
  if (!rows.is_array()) throw InvalidInput(where + ": front: expected an array");
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const json& row = rows[i];
    if (!row.is_array() || row.size() != frontColumns().size())
      throw InvalidInput(where + ": front[" + std::to_string(i) + "]: expected " +
                         std::to_string(frontColumns().size()) + " numbers");
    double v[8];
    for (std::size_t c = 0; c < 8; ++c) {
      if (row[c].is_null()) v[c] = kNaN;
      else if (row[c].is_number()) v[c] = row[c].get<double>();
      else throw InvalidInput(where + ": front[" + std::to_string(i) + "][" + std::to_string(c) + "] = " +
                              row[c].dump() + ": expected a number");
    }
    for (std::size_t c = 0; c < 3; ++c)  // the objectives: costs >= 0, as every plan writes them
      if (!(v[c] >= 0 && std::isfinite(v[c])))
        throw InvalidInput(where + ": front[" + std::to_string(i) + "][" + std::to_string(c) + "] = " + row[c].dump() +
                           ": the " + kObjectives[c] + " cost is finite and >= 0");
    r.front.push_back({v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[7]});
  }
  if (r.selected >= static_cast<int>(r.front.size()) || (r.task.kind != StudyKind::benchmark && r.selected < 0 && !r.front.empty()) || r.selected < -1)
    throw InvalidInput(where + ": selected = " + std::to_string(r.selected) + ": not an index into the front of " +
                       std::to_string(r.front.size()));
  if (!r.front.empty() && !statusHoldsFront(*status))
    throw InvalidInput(where + ": status = \"" + r.status + "\": a run with a front is ok or time_limit");
  return r;
}

std::vector<StudyRecord> readRecords(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InvalidInput(path + ": cannot read the study file (missing or unreadable)");
  std::ostringstream text;
  text << file.rdbuf();
  return parseRecords(text.str(), path);
}

std::vector<StudyRecord> parseRecords(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  std::vector<StudyRecord> records;
  std::string line;
  int number_of_line = 0;
  while (std::getline(in, line)) {
    ++number_of_line;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    records.push_back(parseRecord(line, path + ":" + std::to_string(number_of_line)));
    records.back().source = path + ":" + std::to_string(number_of_line);
  }
  return records;
}

std::vector<StudyRecord> mergeRecords(const std::vector<StudyRecord>& records) {
  std::map<std::tuple<int, std::string, std::string>, std::size_t> seen;
  // (study, scenario) -> the first voted record: one analysis holds the votes of one selection.
  std::map<std::pair<int, std::string>, const StudyRecord*> voted_with;
  std::vector<StudyRecord> out;
  for (const auto& r : records) {
    if (r.task.kind != StudyKind::benchmark) {
      const auto [at, fresh] = voted_with.emplace(std::make_pair(static_cast<int>(r.task.kind), r.scenario), &r);
      const StudyRecord& first = *at->second;
      if (!fresh && first.selection != r.selection)
        throw InvalidInput((r.source.empty() ? std::string() : r.source + ": ") + "run '" + r.task.key + "' of the " +
                           toString(r.task.kind) + " study of '" + r.scenario + "': selection = " +
                           toString(r.selection) + ": run '" + first.task.key + "'" +
                           (first.source.empty() ? std::string() : " (" + first.source + ")") + " was voted with " +
                           toString(first.selection) + "; merge each selection's runs apart");
      if (first.method != r.method)
        throw InvalidInput((r.source.empty() ? std::string() : r.source + ": ") + "run '" + r.task.key + "' of the " +
                           toString(r.task.kind) + " study of '" + r.scenario + "': method = " +
                           plannerMethodName(r.method) + ": run '" + first.task.key + "'" +
                           (first.source.empty() ? std::string() : " (" + first.source + ")") + " was planned with " +
                           plannerMethodName(first.method) + "; merge each method's runs apart");
    }
    const auto id = std::make_tuple(static_cast<int>(r.task.kind), r.scenario, r.task.key);
    const auto it = seen.find(id);
    if (it == seen.end()) {
      seen.emplace(id, out.size());
      out.push_back(r);
      continue;
    }
    const StudyRecord& first = out[it->second];
    if (first.task.seed != r.task.seed || first.generations != r.generations || first.population != r.population ||
        first.node_spacing != r.node_spacing)
      throw InvalidInput((r.source.empty() ? std::string() : r.source + ": ") + "run '" + r.task.key + "' of the " + toString(r.task.kind) + " study of '" + r.scenario +
                         "': seed = " + std::to_string(r.task.seed) + ": differs from another record of it (seed " +
                         std::to_string(first.task.seed) + ", or its budget): different study seeds or budgets");
  }
  std::stable_sort(out.begin(), out.end(), [](const StudyRecord& a, const StudyRecord& b) { return sortKey(a) < sortKey(b); });
  return out;
}

std::string benchmarksJson(const Benchmarks& b) { return benchmarksObject(b).dump(1) + "\n"; }

std::string sensitivityJson(const SensitivitySummary& s) {
  json out;
  out["scenario"] = s.scenario;
  out["selection"] = toString(s.selection);
  out["runs"] = s.runs;
  out["runs_without_front"] = s.runs_without_front;
  out["run_ms"] = statsJson(s.run_ms);
  json points = json::array();
  for (const auto& p : s.points)
    points.push_back({{"coefficients", coefficientsJson(p.coefficients)},
                      {"mean", {{"time", num(p.mean[0])}, {"safety", num(p.mean[1])}, {"energy", num(p.mean[2])}}},
                      {"selected", {{"time", p.selected[0]}, {"safety", p.selected[1]}, {"energy", p.selected[2]}}}});
  out["points"] = points;
  json per;
  for (int j = 0; j < 3; ++j) {
    json outl = json::array();
    for (const auto& [point, value] : s.outliers[j])
      outl.push_back({{"coefficients", coefficientsJson(s.points[point].coefficients)}, {"value", value}});
    per[kObjectives[j]] = {{"all", statsJson(s.all[j])}, {"outliers_3_sigma", outl},
                           {"best_selected", num(s.best_selected[j])},
                           {"best_selected_gap_percent", num(s.best_selected_gap_percent[j])}};
  }
  out["objectives"] = per;
  if (s.benchmarks) {
    out["benchmarks"] = benchmarksObject(*s.benchmarks);
    out["front_quality"] = qualitySummaryJson(s.quality);
  }
  return out.dump(1) + "\n";
}

std::string risksJson(const RiskSummary& s) {
  json out;
  out["scenario"] = s.scenario;
  out["selection"] = toString(s.selection);
  out["runs"] = s.runs;
  out["fronts"] = s.fronts;
  out["runs_without_front"] = s.runs_without_front;
  out["run_ms"] = statsJson(s.run_ms);
  json curves = json::array();
  for (const auto& c : s.curves) {
    json m;
    for (int k = 0; k < 3; ++k) {
      json values = json::array();
      for (double v : c.mean[k]) values.push_back(num(v));
      m[toString(static_cast<Metric>(k))] = values;
    }
    json min_clearance = json::array();
    for (double v : c.mean_min_clearance) min_clearance.push_back(num(v));
    m["min_clearance_m"] = min_clearance;
    curves.push_back({{"risk", c.risk}, {"levels", c.levels}, {"selected_mean", m}});
  }
  out["curves"] = curves;
  json response;
  for (const auto& r : s.responses)
    response[r.risk] = {{"quantity", r.quantity},
                        {"direction", r.non_decreasing ? "non_decreasing" : "non_increasing"},
                        {"basis", r.shared_fronts ? "fronts" : "mean_curve"},
                        {"sweeps", r.sweeps},
                        {"monotone", r.monotone},
                        {"monotone_percent", num(r.monotone_percent)},
                        {"distinct_selections", statsJson(r.distinct)},
                        {"first_level", r.first_level},
                        {"last_level", r.last_level},
                        {"first", num(r.first)},
                        {"last", num(r.last)},
                        {"change", num(r.last - r.first)}};
  out["response"] = response.is_null() ? json::object() : response;
  json metrics;
  for (int k = 0; k < 3; ++k) {
    const Interval& sp = s.selected_span[k];
    json entry = {{"selected_span", sp.empty() ? json(nullptr) : json::array({sp.lo, sp.hi})},
                  {"coverage_percent", num(s.coverage_percent[k])},
                  {"span_ratio_percent", num(s.span_ratio_percent[k])}};
    if (s.benchmarks) {
      const Interval b = s.benchmarks->range(static_cast<Metric>(k));
      entry["benchmark_range"] = {num(b.lo), num(b.hi)};
    }
    metrics[toString(static_cast<Metric>(k))] = entry;
  }
  out["metrics"] = metrics;
  if (s.benchmarks) {
    out["benchmarks"] = benchmarksObject(*s.benchmarks);
    out["front_quality"] = qualitySummaryJson(s.quality);
  }
  return out.dump(1) + "\n";
}

std::string benchmarksMarkdown(const Benchmarks& b) {
  std::ostringstream md;
  md << "| benchmark (" << b.scenario << ") | runs (feasible) | best | median of runs | worst run | "
        "its duration (s) | its energy (J) | its mean clearance (m) | time per run (s, median) |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  const char* names[3] = {"time F_Time (s)", "safety F_Safety", "energy F_Energy (J)"};
  const int digits[3] = {2, 4, 0};
  for (int j = 0; j < 3; ++j) {
    md << "| " << names[j] << " | " << b.runs[j] << " (" << b.feasible_runs[j] << ") | " << fmt(b.value(j), digits[j])
       << " | " << fmt(b.values[j].median, digits[j]) << " | " << fmt(b.values[j].max, digits[j]) << " | ";
    if (b.best[j])
      md << fmt(b.best[j]->duration_s, 1) << " | " << fmt(b.best[j]->energy_J, 0) << " | "
         << fmt(b.best[j]->mean_clearance_m, 2);
    else
      md << "– | – | –";
    md << " | " << fmt(b.run_ms[j].median / 1000.0, 1) << " |\n";
  }
  return md.str();
}

std::string sensitivityMarkdown(const SensitivitySummary& s) {
  std::ostringstream md;
  md << "Sensitivity (" << s.scenario << ", selection " << toString(s.selection) << "): " << s.points.size()
     << " coefficient sets, " << s.runs << " plans ("
     << s.runs_without_front << " without a front), " << fmt(s.run_ms.median / 1000.0, 2) << " s per plan (median).\n\n";
  md << "| selected trajectory | best over the study | gap to benchmark | mean | sd | outliers > 3σ |\n"
        "|---|---|---|---|---|---|\n";
  const char* names[3] = {"time F_Time (s)", "safety F_Safety", "energy F_Energy (J)"};
  const int digits[3] = {2, 4, 0};
  for (int j = 0; j < 3; ++j)
    md << "| " << names[j] << " | " << fmt(s.best_selected[j], digits[j]) << " | "
       << pct(s.best_selected_gap_percent[j]) << " | " << fmt(s.all[j].mean, digits[j]) << " | "
       << fmt(s.all[j].sd, digits[j]) << " | " << s.outliers[j].size() << " |\n";
  if (s.benchmarks) md << "\n" << qualityMarkdown(s.quality);
  return md.str();
}

std::string risksMarkdown(const RiskSummary& s) {
  std::ostringstream md;
  md << "Risk sweeps (" << s.scenario << ", selection " << toString(s.selection) << "): " << s.curves.size()
     << " risks, " << s.runs << " votes on " << s.fronts
     << (s.fronts == s.runs ? " plans (" : " shared fronts (") << s.runs_without_front << " votes without a front), "
     << fmt(s.run_ms.median / 1000.0, 2) << " s per plan (median).\n\n";
  md << "| metric of the selected trajectory | selected span | benchmark range | coverage | span ratio |\n"
        "|---|---|---|---|---|\n";
  const char* names[3] = {"mean obstacle distance (m)", "duration (s)", "energy (J)"};
  const int digits[3] = {2, 1, 0};
  for (int k = 0; k < 3; ++k) {
    const Interval& sp = s.selected_span[k];
    md << "| " << names[k] << " | " << (sp.empty() ? "–" : fmt(sp.lo, digits[k]) + " – " + fmt(sp.hi, digits[k]))
       << " | ";
    if (s.benchmarks) {
      const Interval b = s.benchmarks->range(static_cast<Metric>(k));
      md << fmt(b.lo, digits[k]) << " – " << fmt(b.hi, digits[k]);
    } else {
      md << "–";
    }
    md << " | " << pct(s.coverage_percent[k]) << " | " << pct(s.span_ratio_percent[k]) << " |\n";
  }
  if (!s.responses.empty()) {
    const bool shared = s.responses.front().shared_fronts;
    md << "\nResponse to each risk (" << (shared ? "per shared front" : "on the mean curves")
       << "): the selected trajectory's minimum clearance for wind, communication and localization, "
          "its duration for battery.\n\n"
       << "| risk | promised | " << (shared ? "fronts" : "sweeps") << " | monotone | "
       << "distinct selections per sweep: mean (min – max) | at the first level | at the last level |\n"
          "|---|---|---|---|---|---|---|\n";
    for (const auto& r : s.responses) {
      const int digits = r.non_decreasing ? 2 : 1;
      const std::string unit = r.non_decreasing ? " m" : " s";
      md << "| " << r.risk << " | " << (r.non_decreasing ? "min clearance non-decreasing" : "duration non-increasing")
         << " | " << r.sweeps << " | " << r.monotone << " (" << pct(r.monotone_percent) << ") | ";
      if (r.distinct.n > 0)
        md << fmt(r.distinct.mean, 2) << " (" << fmt(r.distinct.min, 0) << " – " << fmt(r.distinct.max, 0) << ")";
      else
        md << "–";
      md << " | " << fmt(r.first, digits) << unit << " (" << fmt(r.first_level, 1) << ") | " << fmt(r.last, digits)
         << unit << " (" << fmt(r.last_level, 1) << ") |\n";
    }
  }
  if (s.benchmarks) md << "\n" << qualityMarkdown(s.quality);
  return md.str();
}

std::vector<FrontMember> readResultFront(const std::string& path) {
  const json doc = readJsonFile(path, "the result file");
  const json& pareto = field(doc, "pareto", path);
  if (!pareto.is_array()) throw InvalidInput(path + ": pareto: expected an array");
  std::vector<FrontMember> front;
  for (std::size_t i = 0; i < pareto.size(); ++i) {
    const std::string where = path + ": pareto[" + std::to_string(i) + "]";
    const json& o = field(pareto[i], "objectives", where);
    const json& m = field(pareto[i], "metrics", where);
    FrontMember f;
    f.time = number(o, "time", where + ".objectives");
    f.safety = number(o, "safety", where + ".objectives");
    f.energy = number(o, "energy", where + ".objectives");
    f.duration_s = number(m, "duration_s", where + ".metrics");
    f.energy_J = number(m, "energy_J", where + ".metrics");
    f.length_m = number(m, "length_m", where + ".metrics");
    f.mean_clearance_m = number(m, "mean_clearance_m", where + ".metrics");
    f.min_clearance_m = number(m, "min_clearance_m", where + ".metrics");
    front.push_back(f);
  }
  return front;
}

std::string qualityJson(const FrontQuality& q, const Benchmarks& b) {
  json out;
  out["size"] = q.size;
  out["hypervolume"] = num(q.hypervolume);
  out["hypervolume_reference"] = "objectives normalised by the benchmarks (ideal 0, nadir 1), reference (1.1, 1.1, 1.1)";
  json ex, gap, excess, cov;
  for (int j = 0; j < 3; ++j) {
    ex[kObjectives[j]] = num(q.extreme[j]);
    excess[kObjectives[j]] = num(q.excess[j]);
    gap[kObjectives[j]] = num(q.gap_percent[j]);
    cov[toString(static_cast<Metric>(j))] = num(q.coverage_percent[j]);
  }
  out["extremes"] = ex;
  out["gap_percent"] = gap;
  out["excess"] = excess;
  out["coverage_percent"] = cov;
  out["benchmarks"] = benchmarksObject(b);
  return out.dump(1) + "\n";
}

}  // namespace arena::study
