// Entry point of the `manava` CLI: builds the subcommand tree and maps failures to exit codes.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <exception>
#include <map>
#include <nlohmann/json.hpp>

#include "command.h"
#include "manava/core/error.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/core/version.h"

namespace manava::cli {

bool registerCommand(CommandSpec spec) {
  registry<CommandSpec>().push_back(std::move(spec));
  return true;
}

const std::vector<CommandSpec>& commands() { return registry<CommandSpec>(); }

namespace {

/// Follows the leading words of the command line down the subcommand tree. A word that names no
/// subcommand where one is required is reported with the list ("A subcommand is required" would
/// hide the typo). @returns 0 when the words are fine, else the exit code (after printing).
int checkSubcommandWords(CLI::App& app, int argc, char** argv) {
  CLI::App* at = &app;
  std::string path = "manava";
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    const auto subs = at->get_subcommands([](CLI::App*) { return true; });
    if (subs.empty() || word.empty() || word[0] == '-') return 0;
    CLI::App* next = nullptr;
    for (CLI::App* s : subs)
      if (s->check_name(word)) next = s;
    if (!next) {
      std::string names;
      for (const CLI::App* s : subs) names += (names.empty() ? "" : ", ") + s->get_name();
      std::fprintf(stderr, "manava: unknown subcommand '%s' of '%s'; the subcommands are: %s (see '%s --help')\n",
                   word.c_str(), path.c_str(), names.c_str(), path.c_str());
      return kExitBadInput;
    }
    at = next;
    path += " " + word;
  }
  return 0;
}

bool wantsJson(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--json") == 0) return true;
  return false;
}

nlohmann::json issueJson(const InputIssue& i) {
  auto orNull = [](const std::string& s) { return s.empty() ? nlohmann::json() : nlohmann::json(s); };
  auto posOrNull = [](int v) { return v > 0 ? nlohmann::json(v) : nlohmann::json(); };
  return {{"file", orNull(i.where.file)}, {"line", posOrNull(i.where.line)}, {"column", posOrNull(i.where.column)},
          {"key", orNull(i.key)},         {"expected", i.expected},          {"got", orNull(i.got)},
          {"message", i.format()}};
}

int reportInputError(const InputError& e, bool json) {
  if (json) {
    nlohmann::json j{{"error", issueJson(e.issues().front())}, {"errors", nlohmann::json::array()}};
    for (const InputIssue& i : e.issues()) j["errors"].push_back(issueJson(i));
    std::fprintf(stderr, "%s\n", j.dump().c_str());
  } else {
    // Every line alike, so a script can grep for "manava: " and get each issue.
    for (const InputIssue& i : e.issues()) std::fprintf(stderr, "manava: %s\n", i.format().c_str());
  }
  return kExitBadInput;
}

/// One example per subcommand, shown at the end of its --help (docs/cli.md, "Help"). Kept here, in
/// one table, so that every command has one; a command file may set its own "Example:" footer.
const std::map<std::string, std::string>& helpExamples() {
  static const std::map<std::string, std::string> examples = {
      {"demo", "demo --out build/demo"},
      {"scene", "scene check data/scenes/table-two-humans-pr2.yaml"},
      {"perspective", "perspective data/scenes/table-two-humans-pr2.yaml --agent human1 --json"},
      {"affordances",
       "affordances data/scenes/table-two-humans-pr2.yaml --task give --performer pr2 --target human1 --object tape"},
      {"grasps", "grasps data/scenes/table-two-humans-pr2.yaml --object bottle --hand pr2"},
      {"facts", "facts data/scenes/table-two-humans-pr2.yaml --json"},
      {"plan", "plan data/scenes/table-two-humans-pr2.yaml --task give --object tape --performer pr2 --target human1"},
      {"map", "map info data/maps/corridor_door_hall.yaml"},
      {"navigate",
       "navigate data/maps/corridor_door_hall.yaml --from 1,1 --to 5,5 --planner social --svg build/run.svg"},
      {"guide", "guide data/guide/hall/map.yaml --from 2,4 --to 26,4 --person leave_for_good --json --no-timings"},
      {"view", "view data/scenes/table-two-humans-pr2.yaml"},
      {"bench", "bench perspective --repeats 3 --json"},
      {"bench affordance", "bench affordance --repeats 3 --no-grasps"},
      {"bench guide", "bench guide --seeds 2 --json"},
      {"bench navigation", "bench navigation --pairs 1 --json"},
      {"bench perspective", "bench perspective --repeats 3 --no-scaling"},
      {"bench plan", "bench plan --seeds 2 --json"},
      {"bench situation", "bench situation --seconds 10 --json"},
  };
  return examples;
}

/// Puts each subcommand's example in front of its footer (CLI11 copies the parent's footer down).
void addHelpExamples(CLI::App& app, const std::string& path) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    const std::string here = path.empty() ? sub->get_name() : path + " " + sub->get_name();
    const auto it = helpExamples().find(here);
    if (it != helpExamples().end() && sub->get_footer().find("Example:") == std::string::npos) {
      const std::string rest = sub->get_footer();
      sub->footer("Example: manava " + it->second + (rest.empty() ? "" : "\n\n" + rest));
    }
    addHelpExamples(*sub, here);
  }
}

}  // namespace
}  // namespace manava::cli

int main(int argc, char** argv) {
  using namespace manava::cli;
  using manava::InputError;
  using manava::InputIssue;
  CLI::App app{"manava: reasoning about the people around a robot (visibility, reach, effort, social navigation)"};
  app.set_version_flag("--version", std::string("manava ") + manava::kVersion);
  app.require_subcommand(1);
  app.footer("Run 'manava <subcommand> --help' for its options. Conventions: docs/cli.md.");

  auto specs = commands();
  std::stable_sort(specs.begin(), specs.end(), [](const auto& a, const auto& b) { return a.order < b.order; });
  Runner chosen;
  for (const auto& spec : specs) {
    CLI::App* sub = app.add_subcommand(spec.name, spec.description);
    Runner run = spec.setup(*sub);
    sub->callback([run, &chosen] { chosen = run; });
  }
  addHelpExamples(app, "");

  // `manava help [SUBCOMMAND...]` is `manava [SUBCOMMAND...] --help`.
  std::vector<char*> args(argv, argv + argc);
  static char help_flag[] = "--help";
  if (args.size() >= 2 && std::strcmp(args[1], "help") == 0) {
    args.erase(args.begin() + 1);
    args.push_back(help_flag);
  }
  const int n = static_cast<int>(args.size());
  if (const int rc = checkSubcommandWords(app, n, args.data()); rc != 0) return rc;

  const bool json = wantsJson(n, args.data());
  int rc = 0;
  try {
    app.parse(n, args.data());
  } catch (const CLI::ParseError& e) {
    if (json && e.get_exit_code() != 0) {
      // Scripts asked for JSON: the option problem in the same shape as a file problem.
      return reportInputError(InputError(InputIssue{{"command line", 0, 0}, "", "valid options", e.what()}), true);
    }
    rc = app.exit(e) == 0 ? 0 : kExitBadInput;
    if (!manava::flushStdout()) return 1;
    return rc;
  }
  try {
    rc = chosen ? chosen() : 0;
  } catch (const manava::InputError& e) {
    rc = reportInputError(e, json);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "manava: error: %s\n", e.what());
    rc = 1;
  }
  // Output lost on the way (a full disk, /dev/full, a closed pipe) is a failed run.
  if (!manava::flushStdout()) {
    std::fprintf(stderr, "manava: error: cannot write the standard output: %s\n", std::strerror(errno));
    return rc == 0 ? 1 : rc;
  }
  return rc;
}
