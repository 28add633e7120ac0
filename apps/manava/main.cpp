// Entry point of the `manava` CLI: builds the subcommand tree and maps failures to exit codes.
#include <algorithm>
#include <cstdio>
#include <exception>

#include "command.h"
#include "manava/core/error.h"
#include "manava/core/version.h"

namespace manava::cli {

bool registerCommand(CommandSpec spec) {
  registry<CommandSpec>().push_back(std::move(spec));
  return true;
}

const std::vector<CommandSpec>& commands() { return registry<CommandSpec>(); }

}  // namespace manava::cli

int main(int argc, char** argv) {
  using namespace manava::cli;
  CLI::App app{"manava: reasoning about the people around a robot (visibility, reach, effort, social navigation)"};
  app.set_version_flag("--version", std::string("manava ") + manava::kVersion);
  app.require_subcommand(1);

  auto specs = commands();
  std::stable_sort(specs.begin(), specs.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  Runner chosen;
  for (const auto& spec : specs) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    Runner run = spec.setup(*sub);
    sub->callback([run, &chosen] { chosen = run; });
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : kExitBadInput;
  }
  try {
    return chosen ? chosen() : 0;
  } catch (const manava::InputError& e) {
    std::fprintf(stderr, "manava: %s\n", e.formatAll().c_str());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "manava: error: %s\n", e.what());
    return 1;
  }
}
