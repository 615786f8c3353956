// Running the `arena` command-line tool from a test as a user would, with its output and exit code.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace arena::test {

struct CommandRun {
  int code;         ///< exit code (-1 if the process did not exit normally)
  std::string out;  ///< stdout and stderr together
};

/// Runs `ARENA_CLI args` through the shell, stderr folded into stdout.
inline CommandRun runArena(const std::string& args) {
  const std::string cmd = std::string(ARENA_CLI) + " " + args + " 2>&1";
  CommandRun r{-1, ""};
  FILE* pipe = popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buffer[4096];
  while (fgets(buffer, sizeof buffer, pipe)) r.out += buffer;
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace arena::test
