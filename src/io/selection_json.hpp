#pragma once
// Internal: how the project's own files (result, mission, study, report) write a selection's coefficients.

#include <nlohmann/json.hpp>

#include "arena/select/vote.hpp"

namespace arena {

/// A selection's coefficients as the result, mission and study files write them: {time, safety, energy}, and
/// `clearance` under the arena selection.
nlohmann::json selectionCoefficientsJson(const VotingCoefficients& k, SelectionMethod method);

}  // namespace arena
