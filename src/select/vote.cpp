#include "arena/select/vote.hpp"

#include <cmath>
#include <sstream>

#include "arena/core/error.hpp"

namespace arena {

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

VotingCoefficients coefficientsFromRisks(const MissionRisks& r, const VotingCoefficients& base) {
  validateRisks(r);
  const auto check = [](double v, const char* name) {
    require(std::isfinite(v) && v >= 0.0, std::string("base_coefficients.") + name, v, "must be finite and >= 0");
  };
  check(base.time, "time");
  check(base.safety, "safety");
  check(base.energy, "energy");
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

}  // namespace arena
