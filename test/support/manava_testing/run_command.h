// Test support: runs a shell command line as a user would and captures its standard output and
// exit code (the CLI tests of every layer drive the `manava` binary this way).
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace manava::testing {

struct CommandRun {
  int code = -1;    ///< exit code; -1 when the command could not start or died on a signal
  std::string out;  ///< standard output (add `2>&1` to the command line for stderr too)
};

inline CommandRun runCommand(const std::string& command_line) {
  CommandRun r;
  FILE* p = popen(command_line.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p)) r.out += buf.data();
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace manava::testing
