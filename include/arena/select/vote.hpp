#pragma once
/// @file Picking the flown trajectory from the Pareto front under the mission risks: the paper's rank vote
/// (Sec. IV-B-2: eq. voting_equation with eq. coefficient_adjustment_functions) and this project's selection,
/// the default, whose response to each risk is monotone by construction (docs/algorithms.md, "Selection").

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace arena {

/// Mission risks WR, CR, LR, BR, each in [0, 1].
struct MissionRisks {
  double wind = 0.0;
  double communication = 0.0;
  double localization = 0.0;
  double battery = 0.0;
};

/// Rank coefficients k_T, k_S, k_E (and the base coefficients k_T0, k_S0, k_E0). `clearance` is the arena
/// selection's weight on clearance (arenaCoefficients); it is 0 in base coefficients and under the paper's vote.
struct VotingCoefficients {
  double time = 1.0 / 3.0;
  double safety = 1.0 / 3.0;
  double energy = 1.0 / 3.0;
  double clearance = 0.0;
};

/// The rule that picks one trajectory of the front.
enum class SelectionMethod {
  paper,  ///< the paper's rank vote, exactly (vote, coefficientsFromRisks)
  arena,  ///< this project's selection (arenaVote, arenaCoefficients): the default
};
const char* toString(SelectionMethod method);
/// "paper" or "arena", or nullopt.
std::optional<SelectionMethod> parseSelectionMethod(const std::string& text);

/// What a selection reads of one member of the front: the optimiser's objectives (the paper's vote ranks these)
/// and the dense check's metrics of the trajectory as flown (the arena selection reads these and the safety
/// objective, which alone accounts for the non-insertion zones).
struct VoteCandidate {
  std::array<double, 3> objectives{};  ///< {time, safety, energy}
  double duration_s = 0, energy_J = 0, min_clearance_m = 0, mean_clearance_m = 0;
};

/// Throws InvalidInput naming the risk unless each is finite and in [0, 1].
void validateRisks(const MissionRisks& risks);

/// Parses "wind=0.8,battery=0.3" (names: wind, communication, localization, battery); risks not named
/// keep their value in `base`. Throws InvalidInput naming the bad entry.
MissionRisks parseRisks(const std::string& text, MissionRisks base = {});

/// Parses base coefficients "time=0.3,safety=0.45,energy=0.25"; coefficients not named keep their value in
/// `base`. Throws InvalidInput naming the bad entry, or when the result is not valid base coefficients.
VotingCoefficients parseCoefficients(const std::string& text, VotingCoefficients base);

/// eq. coefficient_adjustment_functions: with s = WR/2 + CR/4 + LR/4 - BR,
///   k_S = γ k_S0 (1 + s),  k_T = γ k_T0 (1 - s),  k_E = γ k_E0 (1 + WR/2 + BR/2),  k_S + k_T + k_E = 1.
/// Throws InvalidInput unless the base coefficients are finite, >= 0, and give a positive sum.
VotingCoefficients coefficientsFromRisks(const MissionRisks& risks, const VotingCoefficients& base);

/// Rank of each value among `values` (1 = smallest; equal values share the smaller rank, i.e. 1 + the number
/// of strictly smaller values).
std::vector<int> objectiveRanks(const std::vector<double>& values);

/// eq. voting_equation: R_final = k_T R_T + k_S R_S + k_E R_E over the Pareto set; the index of the smallest
/// R_final (ties: the smallest index). `objectives[i]` = {time, safety, energy}. Throws on an empty set.
std::size_t vote(const std::vector<std::array<double, 3>>& objectives, const VotingCoefficients& coefficients,
                 std::vector<double>* scores = nullptr);

/// The arena selection's gain G: how strongly a risk moves weight onto the quantity it threatens.
constexpr double kArenaRiskGain = 8.0;

/// The arena selection's weights. With the base normalised (k_T0 + k_S0 + k_E0 = 1), the safety demand
/// d = WR/2 + CR/4 + LR/4 (the paper's s without its battery term) and G = kArenaRiskGain:
///   time ∝ k_T0 + G BR,  safety ∝ k_S0,  energy ∝ k_E0,  clearance ∝ G d,  normalised to sum 1.
/// Each risk adds weight to one criterion only, which is what makes the response monotone (arenaVote).
/// Throws InvalidInput as coefficientsFromRisks does on bad risks or base coefficients.
VotingCoefficients arenaCoefficients(const MissionRisks& risks, const VotingCoefficients& base);

/// Each value's place in the front's range, 0 for the best and 1 for the worst: (v - best) / (worst - best),
/// 0 for all when the values are equal. `larger_is_better` for clearances.
std::vector<double> normalisedCosts(const std::vector<double>& values, bool larger_is_better);

/// A lexicographic criterion as one number: primary + ε secondary (both normalisedCosts), ε half the smallest
/// gap between distinct primary values (1 when they are all equal), so that the order of the primary is kept
/// and the secondary decides only among equal primaries.
std::vector<double> lexicographicCosts(const std::vector<double>& primary, const std::vector<double>& secondary);

/// The arena selection's four costs per member (arenaVote below says which).
struct ArenaCosts {
  std::vector<double> time, safety, energy, clearance;
};
ArenaCosts arenaCosts(const std::vector<VoteCandidate>& members);

/// The arena selection: score = k.time c_T + k.safety c_S + k.energy c_E + k.clearance c_C, the smallest wins
/// (ties: the smallest index), with
///   c_T: lexicographicCosts(duration, energy)         c_S: normalisedCosts(safety objective)
///   c_E: normalisedCosts(energy)                      c_C: lexicographicCosts(-min clearance, -mean clearance)
/// A risk raises one weight alone (arenaCoefficients), so, with the other risks fixed, the selected member's
/// c_C cannot rise as d rises and its c_T cannot rise as BR rises: its minimum clearance is non-decreasing in
/// wind, communication and localization risk and its duration non-increasing in battery risk, on any front
/// (whatever the objectives' correlation). Throws on an empty set.
std::size_t arenaVote(const std::vector<VoteCandidate>& members, const VotingCoefficients& coefficients,
                      std::vector<double>* scores = nullptr);

/// The coefficients of `method` for these risks (coefficientsFromRisks or arenaCoefficients).
VotingCoefficients selectionCoefficients(SelectionMethod method, const MissionRisks& risks,
                                         const VotingCoefficients& base);

/// The selection of `method` over the front: its index; the coefficients and scores when asked.
std::size_t selectMember(SelectionMethod method, const std::vector<VoteCandidate>& members, const MissionRisks& risks,
                         const VotingCoefficients& base, VotingCoefficients* coefficients = nullptr,
                         std::vector<double>* scores = nullptr);

}  // namespace arena
