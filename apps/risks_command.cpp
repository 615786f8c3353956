// `arena risks TELEMETRY.csv|FLIGHT.ulg`: the mission risks WR, CR, LR, BR over time from telemetry, with the
// selection's coefficients they give with equal base coefficients (docs/mission.md).
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "arena/core/error.hpp"
#include "arena/format/svg_plot.hpp"
#include "arena/io/telemetry_io.hpp"
#include "arena/mission/risk_estimator.hpp"
#include "arena/select/vote.hpp"
#include "command_registry.hpp"

namespace {

using namespace arena;

struct RisksOptions {
  std::string telemetry, html;
  std::vector<std::string> mappings, unmeasured;
  double energy_needed = -1;
  std::string selection;
};

// The four risks over time on one page, with the notes of the telemetry's reading.
void writeRisksPage(const std::string& path, const std::string& source, const std::vector<TelemetrySample>& samples,
                    const std::vector<MissionRisks>& risks, const std::vector<std::string>& notes) {
  plot::HtmlReport page("Mission risks from " + source);
  std::string text = std::to_string(samples.size()) + " samples (docs/mission.md, docs/flight-logs.md).\n";
  for (const auto& n : notes) text += "note: " + n + "\n";
  page.addPreformatted(text);
  plot::Plot p;
  p.title = "Risks over time";
  p.x_label = "time (s)";
  p.y_label = "risk";
  p.y_range = std::make_pair(0.0, 1.0);
  std::vector<double> t, w, c, l, b;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    t.push_back(samples[i].time_s);
    w.push_back(risks[i].wind);
    c.push_back(risks[i].communication);
    l.push_back(risks[i].localization);
    b.push_back(risks[i].battery);
  }
  const bool measured[4] = {samples.front().has_wind, samples.front().has_communication,
                            samples.front().has_localization, samples.front().has_battery};
  const char* names[4] = {"wind", "communication", "localization", "battery"};
  const std::vector<double>* values[4] = {&w, &c, &l, &b};
  for (int k = 0; k < 4; ++k) {
    plot::Series s = plot::Series::polyline(std::string(names[k]) + (measured[k] ? "" : " (unmeasured)"), t, *values[k]);
    s.dashed = !measured[k];
    p.series.push_back(s);
  }
  page.addPlot(p);
  page.write(path);
}

int runRisks(const RisksOptions& o) {
  RiskEstimatorSettings settings;
  for (const auto& m : o.mappings) setRiskRamp(settings, m);
  for (const auto& u : o.unmeasured) setUnmeasuredRisk(settings, u);
  std::vector<std::string> notes;
  const std::vector<TelemetrySample> samples = readTelemetry(o.telemetry, &notes);
  for (const auto& n : notes) std::cerr << "arena risks: " << n << '\n';
  const SelectionMethod method = o.selection.empty() ? SelectionMethod::arena : *parseSelectionMethod(o.selection);
  std::vector<MissionRisks> risks;
  std::printf("time_s,wind,communication,localization,battery,k_time,k_safety,k_energy,k_clearance\n");
  for (const auto& s : samples) {
    const MissionRisks r = estimateRisks(s, settings, o.energy_needed);
    risks.push_back(r);
    const VotingCoefficients k = selectionCoefficients(method, r, VotingCoefficients{});
    std::printf("%g,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f\n", s.time_s, r.wind, r.communication, r.localization,
                r.battery, k.time, k.safety, k.energy, k.clearance);
  }
  if (!o.html.empty()) {
    writeRisksPage(o.html, o.telemetry, samples, risks, notes);
    std::cerr << "arena risks: wrote " << o.html << '\n';
  }
  return 0;
}

const arena::cli::RegisterCommand risks_command("risks", [](CLI::App& app) {
  auto options = std::make_shared<RisksOptions>();
  auto* cmd = app.add_subcommand("risks", "Print the mission risks (WR, CR, LR, BR) over time from a telemetry file");
  cmd->add_option("telemetry", options->telemetry,
                  "Telemetry CSV (columns in docs/mission.md) or PX4 ULog flight log (docs/flight-logs.md)")
      ->required();
  cmd->add_option("--unmeasured-risk", options->unmeasured,
                  "Value of a risk the telemetry does not measure, name=value (default 0.5 each); repeatable");
  cmd->add_option("--html", options->html, "Also write a page plotting the risks over time");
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
