#include "io/selection_json.hpp"

namespace arena {

nlohmann::json selectionCoefficientsJson(const VotingCoefficients& k, SelectionMethod method) {
  nlohmann::json out = {{"time", k.time}, {"safety", k.safety}, {"energy", k.energy}};
  if (method == SelectionMethod::arena) out["clearance"] = k.clearance;
  return out;
}

}  // namespace arena
