#pragma once
// Subcommands of the `arena` tool register themselves from their own file (apps/<name>_command.cpp):
//   static const arena::cli::RegisterCommand registered("power", [](CLI::App& app) { ... });
// main() adds them in name order, runs the chosen one, and turns exceptions into a one-line error.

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

}  // namespace arena::cli
