// `arena report`: the interactive HTML report of a result file (docs/report.md).
//   arena report RESULT.json [-o report.html] [--selection arena|paper]
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include "arena/io/report.hpp"
#include "command_registry.hpp"

namespace {

struct ReportArgs {
  std::string result, output, selection;
  int profile_samples = 600;
};

// report.html beside the result: results/plan.json -> results/plan.html.
std::string defaultOutput(const std::string& result) {
  std::filesystem::path p(result);
  p.replace_extension(".html");
  return p.string();
}

const arena::cli::RegisterCommand registered("report", [](CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Write the interactive report of a result file: one self-contained HTML page (map, front, vote, profiles)");
  cmd->add_option("result", args->result, "Result file written by `arena plan` (docs/result-schema.md)")->required();
  cmd->add_option("-o,--output", args->output, "HTML file to write (default: the result's name with .html)");
  cmd->add_option("--profile-samples", args->profile_samples, "Dense samples per trajectory for the profiles")
      ->capture_default_str()
      ->check(arena::cli::countIn(2, 100000));
  arena::cli::addSelectionOption(cmd, args->selection,
                                 "the result's own (given: the page starts with it, the front re-selected at the result's risks)");
  cmd->callback([args]() {
    const std::string output = args->output.empty() ? defaultOutput(args->result) : args->output;
    arena::ReportOptions options;
    options.profile_samples = args->profile_samples;
    if (!args->selection.empty()) options.selection = arena::parseSelectionMethod(args->selection);
    const arena::ReportSummary s = arena::writeReport(args->result, output, options);
    std::cerr << "arena report: " << s.trajectories << " trajectories (selected " << s.selected << ", "
              << arena::toString(s.selection) << " selection), " << s.voxels
              << " of " << s.map_voxels << " occupied voxels, " << (s.bytes + 512) / 1024 << " KiB\n";
    std::cout << output << '\n';
  });
});

}  // namespace
