#include "arena/select/vote.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "arena/core/error.hpp"

namespace arena {

const char* toString(SelectionMethod method) { return method == SelectionMethod::paper ? "paper" : "arena"; }

std::optional<SelectionMethod> parseSelectionMethod(const std::string& text) {
  if (text == "paper") return SelectionMethod::paper;
  if (text == "arena") return SelectionMethod::arena;
  return std::nullopt;
}

void validateRisks(const MissionRisks& r) {
  const auto check = [](double v, const char* name) {
    require(std::isfinite(v) && v >= 0.0 && v <= 1.0, std::string("risks.") + name, v, "a risk must be in [0, 1]");
  };
  check(r.wind, "wind");
  check(r.communication, "communication");
  check(r.localization, "localization");
  check(r.battery, "battery");
}

namespace {

/// Calls assign(name, value) for each "name=value" of a comma-separated list; `option` names the list in
/// errors. assign returns false for an unknown name.
template <class Assign>
void parseAssignments(const std::string& text, const std::string& option, const std::string& expected,
                      const Assign& assign) {
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    if (item.empty()) continue;
    const auto eq = item.find('=');
    require(eq != std::string::npos, option + " entry", "'" + item + "'", "expected name=value");
    const std::string name = item.substr(0, eq), value_text = item.substr(eq + 1);
    double value = 0.0;
    std::size_t used = 0;
    try {
      value = std::stod(value_text, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    require(used == value_text.size() && !value_text.empty(), option + " entry", "'" + item + "'", "not a number");
    if (!assign(name, value))
      throw InvalidInput(option + " entry '" + item + "': unknown name '" + name + "' (expected " + expected + ")");
  }
}

}  // namespace

MissionRisks parseRisks(const std::string& text, MissionRisks risks) {
  parseAssignments(text, "--risks", "wind, communication, localization or battery", [&](const std::string& name, double v) {
    if (name == "wind") risks.wind = v;
    else if (name == "communication") risks.communication = v;
    else if (name == "localization") risks.localization = v;
    else if (name == "battery") risks.battery = v;
    else return false;
    return true;
  });
  validateRisks(risks);
  return risks;
}

VotingCoefficients parseCoefficients(const std::string& text, VotingCoefficients base) {
  parseAssignments(text, "--base", "time, safety or energy", [&](const std::string& name, double v) {
    if (name == "time") base.time = v;
    else if (name == "safety") base.safety = v;
    else if (name == "energy") base.energy = v;
    else return false;
    return true;
  });
  coefficientsFromRisks(MissionRisks{}, base);  // validates the base coefficients
  return base;
}

namespace {

void validateBase(const VotingCoefficients& base) {
  const auto check = [](double v, const char* name) {
    require(std::isfinite(v) && v >= 0.0, std::string("base_coefficients.") + name, v, "must be finite and >= 0");
  };
  check(base.time, "time");
  check(base.safety, "safety");
  check(base.energy, "energy");
}

}  // namespace

VotingCoefficients coefficientsFromRisks(const MissionRisks& r, const VotingCoefficients& base) {
  validateRisks(r);
  validateBase(base);
  const double s = 0.5 * r.wind + 0.25 * r.communication + 0.25 * r.localization - r.battery;
  const double k_safety = base.safety * (1.0 + s);
  const double k_time = base.time * (1.0 - s);
  const double k_energy = base.energy * (1.0 + 0.5 * r.wind + 0.5 * r.battery);
  const double total = k_safety + k_time + k_energy;
  require(total > 0.0, "base_coefficients", total,
          "the coefficients vanish for these risks: give a positive base coefficient to another objective");
  const double gamma = 1.0 / total;
  return {gamma * k_time, gamma * k_safety, gamma * k_energy};
}

std::vector<int> objectiveRanks(const std::vector<double>& values) {
  std::vector<int> ranks(values.size(), 1);
  for (std::size_t i = 0; i < values.size(); ++i)
    for (std::size_t j = 0; j < values.size(); ++j)
      if (values[j] < values[i]) ++ranks[i];
  return ranks;
}

std::size_t vote(const std::vector<std::array<double, 3>>& objectives, const VotingCoefficients& k,
                 std::vector<double>* scores) {
  require(!objectives.empty(), "pareto", "empty", "there is nothing to vote on");
  std::vector<double> column(objectives.size());
  std::array<std::vector<int>, 3> ranks;
  for (int o = 0; o < 3; ++o) {
    for (std::size_t i = 0; i < objectives.size(); ++i) column[i] = objectives[i][o];
    ranks[o] = objectiveRanks(column);
  }
  std::size_t best = 0;
  double best_score = 0.0;
  if (scores) scores->assign(objectives.size(), 0.0);
  for (std::size_t i = 0; i < objectives.size(); ++i) {
    // The same order of operations as the report's JavaScript, so that both pick the same trajectory.
    const double score = k.time * ranks[0][i] + k.safety * ranks[1][i] + k.energy * ranks[2][i];
    if (scores) (*scores)[i] = score;
    if (i == 0 || score < best_score) {
      best = i;
      best_score = score;
    }
  }
  return best;
}

VotingCoefficients arenaCoefficients(const MissionRisks& r, const VotingCoefficients& base) {
  validateRisks(r);
  validateBase(base);
  const double base_sum = base.time + base.safety + base.energy;
  require(base_sum > 0.0, "base_coefficients", base_sum, "at least one coefficient must be positive");
  const double demand = 0.5 * r.wind + 0.25 * r.communication + 0.25 * r.localization;
  const double time = base.time / base_sum + kArenaRiskGain * r.battery;
  const double safety = base.safety / base_sum;
  const double energy = base.energy / base_sum;
  const double clearance = kArenaRiskGain * demand;
  const double total = time + safety + energy + clearance;
  return {time / total, safety / total, energy / total, clearance / total};
}

std::vector<double> normalisedCosts(const std::vector<double>& values, bool larger_is_better) {
  std::vector<double> out(values.size(), 0.0);
  if (values.empty()) return out;
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double range = *hi - *lo;
  if (!(range > 0.0)) return out;
  for (std::size_t i = 0; i < values.size(); ++i)
    out[i] = larger_is_better ? (*hi - values[i]) / range : (values[i] - *lo) / range;
  return out;
}

std::vector<double> lexicographicCosts(const std::vector<double>& primary, const std::vector<double>& secondary) {
  std::vector<double> sorted = primary;
  std::sort(sorted.begin(), sorted.end());
  double gap = 2.0;  // no two distinct values: the secondary alone decides (epsilon 1)
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i] > sorted[i - 1]) gap = std::min(gap, sorted[i] - sorted[i - 1]);
  const double epsilon = 0.5 * gap;
  std::vector<double> out(primary.size());
  for (std::size_t i = 0; i < primary.size(); ++i) out[i] = primary[i] + epsilon * secondary[i];
  return out;
}

ArenaCosts arenaCosts(const std::vector<VoteCandidate>& members) {
  const std::size_t n = members.size();
  std::vector<double> duration(n), safety(n), energy(n), min_clearance(n), mean_clearance(n);
  for (std::size_t i = 0; i < n; ++i) {
    duration[i] = members[i].duration_s;
    safety[i] = members[i].objectives[1];
    energy[i] = members[i].energy_J;
    min_clearance[i] = members[i].min_clearance_m;
    mean_clearance[i] = members[i].mean_clearance_m;
  }
  ArenaCosts c;
  c.energy = normalisedCosts(energy, false);
  c.time = lexicographicCosts(normalisedCosts(duration, false), c.energy);
  c.safety = normalisedCosts(safety, false);
  c.clearance = lexicographicCosts(normalisedCosts(min_clearance, true), normalisedCosts(mean_clearance, true));
  return c;
}

std::size_t arenaVote(const std::vector<VoteCandidate>& members, const VotingCoefficients& k, std::vector<double>* scores) {
  require(!members.empty(), "pareto", "empty", "there is nothing to vote on");
  const ArenaCosts c = arenaCosts(members);
  std::size_t best = 0;
  double best_score = 0.0;
  if (scores) scores->assign(members.size(), 0.0);
  for (std::size_t i = 0; i < members.size(); ++i) {
    // The same order of operations as the report's JavaScript (web/src/vote.js).
    const double score = k.time * c.time[i] + k.safety * c.safety[i] + k.energy * c.energy[i] + k.clearance * c.clearance[i];
    if (scores) (*scores)[i] = score;
    if (i == 0 || score < best_score) {
      best = i;
      best_score = score;
    }
  }
  return best;
}

VotingCoefficients selectionCoefficients(SelectionMethod method, const MissionRisks& risks,
                                         const VotingCoefficients& base) {
  return method == SelectionMethod::paper ? coefficientsFromRisks(risks, base) : arenaCoefficients(risks, base);
}

std::size_t selectMember(SelectionMethod method, const std::vector<VoteCandidate>& members, const MissionRisks& risks,
                         const VotingCoefficients& base, VotingCoefficients* coefficients, std::vector<double>* scores) {
  const VotingCoefficients k = selectionCoefficients(method, risks, base);
  if (coefficients) *coefficients = k;
  if (method == SelectionMethod::arena) return arenaVote(members, k, scores);
  std::vector<std::array<double, 3>> objectives;
  objectives.reserve(members.size());
  for (const VoteCandidate& m : members) objectives.push_back(m.objectives);
  return vote(objectives, k, scores);
}

}  // namespace arena
