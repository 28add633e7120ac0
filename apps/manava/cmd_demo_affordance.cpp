// `manava demo` section "affordances": on the default scene, what each agent can do for whom with
// the least effort (the six agent–agent tasks with the bottle, thesis §5.2.4 / §5.3), what it can
// take and where it can put things (§5.2.1–5.2.2), as the affordance facts of the situation layer.
// It feeds no report.html panel (the viewer's browser test expects none from the demo).
#include <fmt/format.h>

#include <map>

#include "demo_registry.h"
#include "manava/affordance/affordance_facts.h"
#include "manava/core/file_io.h"
#include "manava/situation/report.h"
#include "manava/world/scene.h"

namespace manava::cli {
namespace {

std::string detailOf(const situation::Assertion& a, const std::string& key) {
  for (const auto& d : a.details)
    if (d.rfind(key + "=", 0) == 0) return d.substr(key.size() + 1);
  return "";
}

DemoSection affordanceSection(const DemoContext& ctx) {
  DemoSection s;
  s.title = "Affordances: who can do what for whom, with the least effort (thesis §5.2-5.3)";
  perspective::PerspectiveEngine engine(ctx.scene);
  engine.computeAll();
  affordance::ObjectDatabase db(affordance::defaultCacheDir(), dataDir(),
                                affordance::loadGraspParams(dataDir() / "affordance" / "grasps.yaml"));
  affordance::TaskEvaluator ev(engine, affordance::defaultTaskLibrary(),
                               affordance::loadTaskParams(dataDir() / "affordance" / "tasks.yaml"));
  const auto object = ctx.scene.findEntity("bottle");
  const auto groups = affordance::affordanceFacts(
      engine, db, affordance::loadAffordanceParams(dataDir() / "affordance" / "affordances.yaml"), ev, {object});
  const auto& tasks = ev.library().tasks;
  std::string t = fmt::format(
      "{}: agent-agent tasks{} at the least efforts (performer see/reach -> target "
      "see/reach, candidate places)\n",
      ctx.scene.name, object ? " with the bottle" : "");
  nlohmann::json facts = nlohmann::json::array();
  std::map<std::string, std::vector<std::string>> takes, puts;
  for (const auto& g : groups) {
    for (const auto& a : g.facts) {
      facts.push_back({{"subject", a.subject},
                       {"predicate", a.predicate},
                       {"target", a.target},
                       {"value", situation::valueText(a.value)},
                       {"details", a.details}});
      if (a.predicate == "canTake") takes[a.subject].push_back(a.target + " (" + situation::valueText(a.value) + ")");
      if (a.predicate == "canPutOnto" || a.predicate == "canPutInto")
        puts[a.subject].push_back(a.target + " (" + situation::valueText(a.value) + ")");
    }
    const bool is_task = std::any_of(tasks.begin(), tasks.end(), [&](const affordance::TaskSpec& spec) {
      return affordance::taskPredicate(spec.name) == g.predicate;
    });
    if (!is_task) continue;
    for (const auto& a : g.facts)
      t += fmt::format("  {:<18} {:>6} -> {:<6}  {}/{} -> {}/{}  {:>5} places\n", g.predicate, a.subject, a.target,
                       detailOf(a, "performer.see"), detailOf(a, "performer.reach"), detailOf(a, "target.see"),
                       detailOf(a, "target.reach"), detailOf(a, "candidates"));
  }
  for (const auto& ag : ctx.scene.agents()) {
    auto join = [](const std::vector<std::string>& v) {
      std::string out;
      for (const auto& x : v) out += (out.empty() ? "" : ", ") + x;
      return out.empty() ? std::string("nothing") : out;
    };
    t += fmt::format("  {} takes {}; puts onto/into {}\n", ag.name, join(takes[ag.name]), join(puts[ag.name]));
  }
  s.text = t;
  s.json = {{"facts", facts}};
  return s;
}

}  // namespace
}  // namespace manava::cli

MANAVA_DEMO_SECTION("affordances", 30, manava::cli::affordanceSection);
