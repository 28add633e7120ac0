// `manava affordances SCENE --task T --performer ID --target ID [--object ID]
//  [--max-effort AGENT=LEVEL]... [--criterion balance|min-target|min-performer] [--params FILE] [--json]`:
// candidate places of an agent–agent task at the least feasible efforts (thesis §5.2.4, §5.3).
// `manava affordances SCENE --agent ID [--json]`: that agent's agent–object, object–agent and
// agent–location affordances with their least efforts, and its facts (canTake, canGive…) as the
// situation layer states them. `manava affordances SCENE --facts [--object ID] [--json]`: the facts
// of every agent. Keys: docs/affordance.md.
#include <cstdio>

#include "command.h"
#include "manava/affordance/affordance_facts.h"
#include "manava/affordance/affordance_params.h"
#include "manava/affordance/agent_affordances.h"
#include "manava/affordance/report.h"
#include "manava/core/file_io.h"
#include "manava/situation/report.h"
#include "manava/world/scene_loader.h"

namespace manava::cli {
namespace {

using perspective::Ability;
using perspective::Effort;

AgentId agentArg(const world::Scene& scene, const std::string& file, const std::string& key, const std::string& id) {
  const auto a = scene.findAgent(id);
  if (!a) throw InputError(InputIssue{{file, 0, 0}, key, "an agent id of the scene", "'" + id + "'"});
  return *a;
}

// AGENT=LEVEL: the level's rank (a see or a reach name of the hierarchy) caps both abilities.
void applyCap(const world::Scene& scene, const perspective::EffortHierarchy& h, const std::string& file,
              const std::string& arg, std::map<std::size_t, perspective::EffortCapLevels>& caps) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos)
    throw InputError(InputIssue{{file, 0, 0}, "--max-effort", "AGENT=LEVEL", "'" + arg + "'"});
  const AgentId a = agentArg(scene, file, "--max-effort", arg.substr(0, eq));
  const std::string level = arg.substr(eq + 1);
  Effort e;
  if (!h.parse(Ability::kReach, level, e) && !h.parse(Ability::kSee, level, e)) {
    std::string names;
    for (int l = 0; l < perspective::kEffortLevels; ++l)
      names += (l ? ", " : "") + h.name(Ability::kSee, static_cast<Effort>(l)) + "/" +
               h.name(Ability::kReach, static_cast<Effort>(l));
    throw InputError(
        InputIssue{{file, 0, 0}, "--max-effort", "a level of the effort hierarchy (" + names + ")", "'" + level + "'"});
  }
  caps[a.value()] = perspective::EffortCapLevels{e, e};
}

std::optional<EntityId> objectArg(const world::Scene& scene, const std::string& file, const std::string& object);

int runTask(const world::Scene& scene, const std::string& file, const std::string& task, const std::string& performer,
            const std::string& target, const std::string& object, const std::vector<std::string>& max_effort,
            const std::string& criterion, const affordance::AffordanceLayerParams& lp, bool json) {
  const auto& lib = affordance::defaultTaskLibrary();
  if (!lib.find(task)) {
    std::string names;
    for (const auto& n : lib.names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError(InputIssue{{file, 0, 0}, "--task", "one of " + names, "'" + task + "'"});
  }
  const auto crit = affordance::effortCriterionFrom(criterion);
  if (!crit)
    throw InputError(
        InputIssue{{file, 0, 0}, "--criterion", "balance, min-target or min-performer", "'" + criterion + "'"});
  affordance::TaskQuery q{task, agentArg(scene, file, "--performer", performer),
                          agentArg(scene, file, "--target", target), std::nullopt};
  q.object = objectArg(scene, file, object);
  perspective::PerspectiveEngine engine(scene);
  std::map<std::size_t, perspective::EffortCapLevels> caps;
  for (std::size_t i = 0; i < scene.agents().size(); ++i)
    caps[i] = engine.agent(AgentId(static_cast<std::uint32_t>(i))).caps;
  for (const auto& m : max_effort) applyCap(scene, engine.hierarchy(), file, m, caps);
  engine.computeAll();
  affordance::TaskEvaluator ev(engine, lib, lp.tasks);
  const auto r = ev.leastEffort(q, caps.at(q.performer.value()), caps.at(q.target.value()), *crit);
  nlohmann::json j = affordance::taskJson(r, engine);
  j["params"] = params::toJson(lp);
  if (json) {
    std::printf("%s\n", j.dump(2).c_str());
  } else {
    std::printf("%s: %s by %s for %s%s: %s, %zu candidates\n", scene.name.c_str(), task.c_str(), performer.c_str(),
                target.c_str(), object.empty() ? "" : (" (" + object + ")").c_str(),
                j["status"].get<std::string>().c_str(), r.candidates.size());
    std::printf("  efforts: %s see %s reach %s; %s see %s reach %s\n", performer.c_str(),
                j["efforts"]["performer"]["see"].get<std::string>().c_str(),
                j["efforts"]["performer"]["reach"].get<std::string>().c_str(), target.c_str(),
                j["efforts"]["target"]["see"].get<std::string>().c_str(),
                j["efforts"]["target"]["reach"].get<std::string>().c_str());
    for (const auto& s : r.reduction) std::printf("  %-40s %8zu cells\n", s.constraint.c_str(), s.cells);
    for (std::size_t i = 0; i < std::min<std::size_t>(10, r.candidates.size()); ++i) {
      const auto& c = r.candidates[i];
      std::printf("  [%6.3f %6.3f %6.3f] weight %.3f%s\n", c.xyz.x(), c.xyz.y(), c.xyz.z(), c.weight,
                  c.support ? (" on " + scene.entity(*c.support).name).c_str() : "");
    }
    for (const auto& f : r.outcome.failures) std::printf("  %s\n", f.format().c_str());
  }
  return hasSolution(r.outcome.status) ? 0 : 1;
}

std::optional<EntityId> objectArg(const world::Scene& scene, const std::string& file, const std::string& object) {
  if (object.empty()) return std::nullopt;
  const auto o = scene.findEntity(object);
  if (!o || scene.entity(*o).kind == world::EntityKind::Agent)
    throw InputError(InputIssue{{file, 0, 0}, "--object", "an object id of the scene", "'" + object + "'"});
  return *o;
}

// The facts of the groups, as the situation layer prints them (docs/facts.md), stored at t = 0.
nlohmann::json factsJson(const std::vector<affordance::FactGroup>& groups) {
  situation::FactStore store;
  affordance::writeFacts(store, groups, 0.0);
  nlohmann::json out = nlohmann::json::array();
  for (const auto& [key, f] : store.current()) out.push_back(situation::factJson(f));
  return out;
}

void printFacts(const nlohmann::json& facts) {
  for (const auto& f : facts)
    std::printf("  %s(%s, %s) = %s%s\n", f["predicate"].get<std::string>().c_str(),
                f["subject"].get<std::string>().c_str(),
                f["target"].is_null() ? "" : f["target"].get<std::string>().c_str(), f["value"].dump().c_str(),
                f.contains("details") ? ("  " + f["details"].dump()).c_str() : "");
}

int runAgent(const world::Scene& scene, const std::string& file, const std::string& agent, const std::string& object,
             const affordance::AffordanceLayerParams& lp, bool json) {
  const AgentId a = agentArg(scene, file, "--agent", agent);
  const auto task_object = objectArg(scene, file, object);
  perspective::PerspectiveEngine engine(scene);
  engine.computeAll();
  affordance::ObjectDatabase db(affordance::defaultCacheDir(), dataDir(), lp.grasps);
  const affordance::AgentAffordances aff = affordance::agentAffordances(engine, db, a, lp.agent);
  affordance::TaskEvaluator ev(engine, affordance::defaultTaskLibrary(), lp.tasks);
  std::vector<affordance::FactGroup> groups = affordance::agentFacts(aff, engine);
  for (auto& g : affordance::taskFacts(ev, engine, a, {task_object})) groups.push_back(std::move(g));
  nlohmann::json j = affordance::agentAffordancesJson(aff, engine);
  j["facts"] = factsJson(groups);
  j["params"] = params::toJson(lp);
  if (json) {
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  nlohmann::json shown = j;
  shown.erase("facts");
  shown.erase("params");
  std::printf("%s\nfacts:\n", shown.dump(1).c_str());
  printFacts(j["facts"]);
  return 0;
}

int runFacts(const world::Scene& scene, const std::string& file, const std::string& object,
             const affordance::AffordanceLayerParams& lp, bool json) {
  const auto task_object = objectArg(scene, file, object);
  perspective::PerspectiveEngine engine(scene);
  engine.computeAll();
  affordance::ObjectDatabase db(affordance::defaultCacheDir(), dataDir(), lp.grasps);
  affordance::TaskEvaluator ev(engine, affordance::defaultTaskLibrary(), lp.tasks);
  const auto groups = affordance::affordanceFacts(engine, db, lp.agent, ev, {task_object});
  const nlohmann::json facts = factsJson(groups);
  if (json) {
    std::printf(
        "%s\n",
        nlohmann::json{{"scene", scene.name}, {"facts", facts}, {"params", params::toJson(lp)}}.dump(2).c_str());
    return 0;
  }
  std::printf("%s: %zu affordance facts\n", scene.name.c_str(), facts.size());
  printFacts(facts);
  return 0;
}

Runner setupAffordances(CLI::App& sub) {
  auto file = std::make_shared<std::string>();
  auto task = std::make_shared<std::string>();
  auto performer = std::make_shared<std::string>();
  auto target = std::make_shared<std::string>();
  auto object = std::make_shared<std::string>();
  auto agent = std::make_shared<std::string>();
  auto max_effort = std::make_shared<std::vector<std::string>>();
  auto criterion = std::make_shared<std::string>("min-target");
  auto json = std::make_shared<bool>(false);
  auto facts = std::make_shared<bool>(false);
  auto params_file = std::make_shared<std::string>();
  sub.add_option("SCENE", *file, "scene YAML")->required();
  sub.add_option("--params", *params_file,
                 "affordance parameters YAML: sections agent, grasps, tasks over data/affordance/*.yaml "
                 "(docs/affordance.md \"Parameters\")");
  sub.add_option("--task", *task, "give, show, hide, make-accessible, put-away or hide-away");
  sub.add_option("--performer", *performer, "agent performing the task");
  sub.add_option("--target", *target, "agent the task is for");
  sub.add_option("--object", *object, "object of the task(s) (maps grow/shrink by its size)");
  sub.add_option("--agent", *agent, "list this agent's agent-object, object-agent and agent-location affordances");
  sub.add_option("--max-effort", *max_effort, "AGENT=LEVEL cap (repeatable; overrides the scene's max_effort)");
  CLI::Option* criterion_opt =
      sub.add_option("--criterion", *criterion, "effort loop: balance, min-target (default) or min-performer");
  sub.add_flag("--facts", *facts, "every agent's affordance facts (canTake, canGive…; docs/affordance.md \"Facts\")");
  sub.add_flag("--json", *json, "JSON output (docs/affordance.md)");
  return [=]() {
    const int modes = !task->empty() + !agent->empty() + *facts;
    if (modes != 1)
      throw InputError(InputIssue{{*file, 0, 0},
                                  "--task/--agent/--facts",
                                  "exactly one of --task, --agent or --facts",
                                  modes ? "more than one" : "none"});
    if (!task->empty() && (performer->empty() || target->empty()))
      throw InputError(InputIssue{{*file, 0, 0}, "--performer/--target", "both with --task", "missing"});
    // Options of --task alone are refused elsewhere rather than silently ignored.
    if (task->empty()) {
      const std::string mode = *facts ? "--facts" : "--agent";
      const std::pair<const char*, bool> task_only[] = {{"--performer", !performer->empty()},
                                                        {"--target", !target->empty()},
                                                        {"--max-effort", !max_effort->empty()},
                                                        {"--criterion", criterion_opt->count() > 0}};
      for (const auto& [name, given] : task_only)
        if (given) throw InputError(InputIssue{{*file, 0, 0}, name, "an option of --task only", "it with " + mode});
    }
    affordance::AffordanceLayerParams lp = affordance::dataLayerParams(dataDir());
    if (!params_file->empty()) lp = affordance::loadLayerParams(*params_file, std::move(lp));
    const world::Scene scene = world::loadScene(*file);
    if (*facts) return runFacts(scene, *file, *object, lp, *json);
    if (!agent->empty()) return runAgent(scene, *file, *agent, *object, lp, *json);
    return runTask(scene, *file, *task, *performer, *target, *object, *max_effort, *criterion, lp, *json);
  };
}

}  // namespace
}  // namespace manava::cli

MANAVA_COMMAND("affordances", "Affordances: which agent can give/show/hide… what to whom, where, with least effort", 30,
               manava::cli::setupAffordances);
