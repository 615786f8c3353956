// `arena risks TELEMETRY.csv`: the mission risks WR, CR, LR, BR over time from a telemetry file, with the
// selection's coefficients they give with equal base coefficients (docs/mission.md).
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/io/telemetry_io.hpp"
#include "arena/mission/risk_estimator.hpp"
#include "arena/select/vote.hpp"
#include "command_registry.hpp"

namespace {

using namespace arena;

struct RisksOptions {
  std::string telemetry;
  std::vector<std::string> mappings;
  double energy_needed = -1;
  std::string selection;
};

int runRisks(const RisksOptions& o) {
  RiskEstimatorSettings settings;
  for (const auto& m : o.mappings) setRiskRamp(settings, m);
  const std::vector<TelemetrySample> samples = readTelemetry(o.telemetry);
  const SelectionMethod method = o.selection.empty() ? SelectionMethod::arena : *parseSelectionMethod(o.selection);
  std::printf("time_s,wind,communication,localization,battery,k_time,k_safety,k_energy,k_clearance\n");
  for (const auto& s : samples) {
    const MissionRisks r = estimateRisks(s, settings, o.energy_needed);
    const VotingCoefficients k = selectionCoefficients(method, r, VotingCoefficients{});
    std::printf("%g,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", s.time_s, r.wind, r.communication, r.localization,
                r.battery, k.time, k.safety, k.energy, k.clearance);
  }
  return 0;
}

const arena::cli::RegisterCommand risks_command("risks", [](CLI::App& app) {
  auto options = std::make_shared<RisksOptions>();
  auto* cmd = app.add_subcommand("risks", "Print the mission risks (WR, CR, LR, BR) over time from a telemetry file");
  cmd->add_option("telemetry", options->telemetry, "Telemetry CSV (columns in docs/mission.md)")->required();
  cmd->add_option("--mapping", options->mappings,
                  "Replace a mapping by a ramp, name=zero_at:one_at (e.g. wind_speed=4:12); repeatable");
  cmd->add_option("--energy-needed", options->energy_needed,
                  "Energy still needed, J, for the battery margin (default: unknown, battery risk from the state "
                  "of charge alone)")
      ->check(cli::kNonNegative);
  cli::addSelectionOption(cmd, options->selection, "arena");
  cmd->callback([options] { runRisks(*options); });
});

}  // namespace
