// Self-registering subcommands of the `manava` CLI. Each cmd_*.cpp registers itself with
// MANAVA_COMMAND; main.cpp builds the CLI11 tree from the registry and maps errors to exit codes
// once (InputError -> 2, other failures -> 1).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace manava::cli {

/// Result of a subcommand's run: the process exit code.
using Runner = std::function<int()>;

/// Adds options to `app` (a fresh subcommand) and returns what to run when it is chosen.
using Setup = std::function<Runner(CLI::App& sub)>;

struct CommandSpec {
  std::string name;  ///< e.g. "navigate"; "scene check" for nested ones is "scene" + child
  std::string description;
  int order = 100;  ///< position in --help
  Setup setup;
};

/// One process-wide list per kind of registration (commands, bench targets, demo sections), filled
/// by static initialisers before main() and only read after it.
template <class T>
std::vector<T>& registry() {
  static std::vector<T> r;
  return r;
}

/// Registers a subcommand; used through MANAVA_COMMAND at namespace scope.
bool registerCommand(CommandSpec spec);
const std::vector<CommandSpec>& commands();

/// Exit code of a run that failed because of bad input.
inline constexpr int kExitBadInput = 2;

}  // namespace manava::cli

#define MANAVA_CLI_CONCAT2(a, b) a##b
#define MANAVA_CLI_CONCAT(a, b) MANAVA_CLI_CONCAT2(a, b)
/// MANAVA_COMMAND("name", "description", order, [](CLI::App& sub) -> Runner {...});
#define MANAVA_COMMAND(...) \
  static const bool MANAVA_CLI_CONCAT(manava_cmd_registered_, __LINE__) = ::manava::cli::registerCommand({__VA_ARGS__})
