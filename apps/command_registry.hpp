#pragma once
// Subcommands of the `arena` tool register themselves from their own file (apps/<name>_command.cpp):
//   static const arena::cli::RegisterCommand registered("power", [](CLI::App& app) { ... });
// main() adds them in name order, runs the chosen one, and turns exceptions into a one-line error.

#include <cmath>
#include <exception>
#include <functional>
#include <map>
#include <string>

#include <CLI/CLI.hpp>

namespace arena::cli {

using CommandSetup = std::function<void(CLI::App& app)>;

inline std::map<std::string, CommandSetup>& commandRegistry() {
  static std::map<std::string, CommandSetup> registry;
  return registry;
}

struct RegisterCommand {
  RegisterCommand(const std::string& name, CommandSetup setup) { commandRegistry()[name] = std::move(setup); }
};

/// Thrown by a command to exit with `code` after printing `message` (if any) as a one-line error.
struct CommandFailure {
  int code;
  std::string message;
};

/// Option checks whose messages read like the rest of the tool's ("--seed: -1: must be in [0, 9e+15]"), where
/// CLI11's NonNegativeNumber and PositiveNumber print their range up to 1.8e308 digit by digit and let NaN
/// through: a finite number for which `meets` holds, `rule` saying what it must be.
inline CLI::Validator finiteNumber(std::function<bool(double)> meets, const std::string& rule) {
  return CLI::Validator(
      [meets = std::move(meets), rule](std::string& text) -> std::string {
        double value = 0.0;
        if (!CLI::detail::lexical_cast(text, value) || !std::isfinite(value)) return text + ": expected a finite number";
        return meets(value) ? "" : text + ": must be " + rule;
      },
      "NUMBER " + rule);
}
/// A finite number in [minimum, maximum].
inline CLI::Validator numberIn(double minimum, double maximum) {
  return finiteNumber([minimum, maximum](double v) { return v >= minimum && v <= maximum; },
                      "in [" + CLI::detail::to_string(minimum) + ", " + CLI::detail::to_string(maximum) + "]");
}
/// A whole number in [minimum, maximum] (CLI11's own conversion answers "1e30" for an int option with "At Most
/// 1 required but received 2").
inline CLI::Validator countIn(long long minimum, long long maximum) {
  const std::string rule = "[" + std::to_string(minimum) + ", " + std::to_string(maximum) + "]";
  return CLI::Validator(
      [minimum, maximum, rule](std::string& text) -> std::string {
        long long value = 0;
        std::size_t used = 0;
        try {
          value = std::stoll(text, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used == 0 || used != text.size()) return text + ": expected a whole number";
        if (value < minimum || value > maximum) return text + ": must be in " + rule;
        return "";
      },
      "INTEGER in " + rule);
}
/// Generation counts, and the threads a run may use (the scenario file's limits).
inline const CLI::Validator kGenerations = countIn(1, 100000000);
inline const CLI::Validator kThreads = countIn(1, 256);

/// Seeds a scenario file can hold (it stores numbers as doubles: integers to 2^53 are exact).
inline const CLI::Validator kSeed = countIn(0, 9000000000000000);
inline const CLI::Validator kFinite = numberIn(-1e300, 1e300);
inline const CLI::Validator kNonNegative = finiteNumber([](double v) { return v >= 0; }, ">= 0");
inline const CLI::Validator kPositive = finiteNumber([](double v) { return v > 0; }, "> 0");

/// The selection rules (--selection): "arena" (the default) or "paper".
inline const CLI::Validator kSelection = CLI::Validator(
    [](std::string& text) -> std::string {
      return text == "arena" || text == "paper" ? "" : text + ": expected arena or paper";
    },
    "arena|paper");
/// The --selection option of every command that selects a trajectory.
inline void addSelectionOption(CLI::App* cmd, std::string& selection, const std::string& fallback) {
  cmd->add_option("--selection", selection,
                  "Which rule picks the trajectory: arena (risk response monotone by construction) or paper (the "
                  "paper's rank vote); default: " + fallback)
      ->check(kSelection);
}

/// The planning methods (--method): "arena" (the default) or "paper".
inline const CLI::Validator kMethod = CLI::Validator(
    [](std::string& text) -> std::string {
      return text == "arena" || text == "paper" ? "" : text + ": expected arena or paper";
    },
    "arena|paper");
/// The --method option of every command that plans (planner.method).
inline void addMethodOption(CLI::App* cmd, std::string& method, const std::string& fallback) {
  cmd->add_option("--method", method,
                  "Which planner: arena (the paper with this project's additions) or paper (the paper's method as "
                  "published, every addition off); default: " + fallback)
      ->check(kMethod);
}

}  // namespace arena::cli
