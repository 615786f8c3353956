// The arena command-line tool. Each subcommand lives in its own apps/<name>_command.cpp and registers
// itself; here they are assembled, and every error becomes one line on stderr and a non-zero exit code.
#include <exception>
#include <iostream>
#include <new>

#include "arena/core/error.hpp"
#include "command_registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{"arena: multi-objective, risk-aware trajectory planning for inspection drones (ARENA)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "arena 0.1.0");
  for (auto& [name, setup] : arena::cli::commandRegistry()) setup(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);  // --help, --help-all, --version
  } catch (const CLI::ParseError& e) {
    // A bad command line is bad input, like a bad scenario: one line, exit 2.
    std::cerr << "arena: error: " << e.what() << " (run with --help for the options)\n";
    return 2;
  } catch (const arena::cli::CommandFailure& failure) {
    if (!failure.message.empty()) std::cerr << "arena: error: " << failure.message << '\n';
    return failure.code;
  } catch (const arena::InvalidInput& e) {
    std::cerr << "arena: error: " << e.what() << '\n';
    return 2;
  } catch (const std::bad_alloc&) {
    std::cerr << "arena: error: out of memory (a map, bounds, population or sample count too large for this machine)\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "arena: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
