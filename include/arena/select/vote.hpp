#pragma once
/// @file The risk-aware voting of the paper (Sec. IV-B-2): eq. voting_equation and
/// eq. coefficient_adjustment_functions.

#include <array>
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

/// Rank coefficients k_T, k_S, k_E (and the base coefficients k_T0, k_S0, k_E0).
struct VotingCoefficients {
  double time = 1.0 / 3.0;
  double safety = 1.0 / 3.0;
  double energy = 1.0 / 3.0;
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

}  // namespace arena
