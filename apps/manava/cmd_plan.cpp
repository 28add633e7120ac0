// `manava plan SCENE --task T --object ID --performer ROBOT --target HUMAN [--max-human-effort L]
// [--deadline-ms N] [--seed N] [--params FILE] [--json] [--out PLAN.json]`: the human-aware manipulation planner
// (thesis ch. 7). Keys: docs/manipulation.md.
#include <cstdio>

#include "cli_checks.h"
#include "command.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/manipulation/plan_json.h"
#include "manava/world/scene_loader.h"

namespace manava::cli {
namespace {

InputError badOption(const std::string& file, const std::string& key, const std::string& expected,
                     const std::string& got) {
  return InputError(InputIssue{{file, 0, 0}, key, expected, "'" + got + "'"});
}

Runner setupPlan(CLI::App& sub) {
  auto file = std::make_shared<std::string>();
  auto task = std::make_shared<std::string>();
  auto object = std::make_shared<std::string>();
  auto performer = std::make_shared<std::string>();
  auto target = std::make_shared<std::string>();
  auto cap = std::make_shared<std::string>();
  auto deadline = std::make_shared<double>(10000);
  auto seed = std::make_shared<std::uint64_t>(1);
  auto json = std::make_shared<bool>(false);
  auto out = std::make_shared<std::string>();
  auto params_file = std::make_shared<std::string>();
  sub.add_option("SCENE", *file, "scene YAML")->required();
  sub.add_option("--task", *task, "show | give | make-accessible | hide | put-away | hide-away")->required();
  sub.add_option("--object", *object, "object id")->required();
  sub.add_option("--performer", *performer, "robot id")->required();
  sub.add_option("--target", *target, "human id")->required();
  sub.add_option("--max-human-effort", *cap, "cap on the human's effort (a see or reach level name, e.g. Arm_Torso)");
  // At most an hour: a deadline of 1e300 ms overflowed the clock and ended the search at once.
  sub.add_option("--deadline-ms", *deadline, "planning deadline (ms, > 0, at most an hour)")
      ->check(finiteAbove(0, 3600e3))
      ->capture_default_str();
  sub.add_option("--seed", *seed, "seed (same seed, same plan)")->check(seedValue())->capture_default_str();
  sub.add_flag("--json", *json, "JSON output (keys in docs/manipulation.md)");
  sub.add_option("--out", *out, "write the plan JSON for the viewer (atomically)");
  sub.add_option("--params", *params_file,
                 "planner parameters overriding data/manipulation/planner.yaml (same keys; echoed as \"params\")");
  return [=]() {
    using namespace manipulation;
    const auto t = taskFromName(*task);
    if (!t) throw badOption(*file, "--task", "show, give, make-accessible, hide, put-away or hide-away", *task);
    if (!(*deadline > 0)) throw badOption(*file, "--deadline-ms", "a number > 0", std::to_string(*deadline));
    if (!out->empty()) checkOutputFile(*out, "--out");  // before any work, as every --out
    // Bad parameters fail before the scene and maps are built (file, line, key, expected, got).
    const PlannerParams params = params_file->empty()
                                     ? defaultPlannerParams()
                                     : manava::params::readYamlFile(*params_file, defaultPlannerParams());
    const world::Scene scene = world::loadScene(*file);
    PlanRequest req;
    req.task = *t;
    req.deadline_ms = *deadline;
    req.seed = *seed;
    const auto obj = scene.findEntity(*object);
    if (!obj || scene.entity(*obj).kind != world::EntityKind::Object)
      throw badOption(*file, "--object", "an object id of the scene", *object);
    req.object = *obj;
    const auto rob = scene.findAgent(*performer);
    if (!rob || scene.agent(*rob).isHuman())
      throw badOption(*file, "--performer", "a robot id of the scene", *performer);
    if (scene.agent(*rob).model->semantics.arms.empty())
      throw badOption(*file, "--performer", "a robot with at least one arm", *performer);
    req.performer = *rob;
    const auto hum = scene.findAgent(*target);
    if (!hum || !scene.agent(*hum).isHuman()) throw badOption(*file, "--target", "a human id of the scene", *target);
    req.target = *hum;
    perspective::PerspectiveEngine engine(scene);
    if (!cap->empty()) {
      perspective::Effort e;
      const auto& h = engine.hierarchy();
      if (!h.parse(perspective::Ability::kReach, *cap, e) && !h.parse(perspective::Ability::kSee, *cap, e))
        throw badOption(*file, "--max-human-effort", "an effort name of the hierarchy (e.g. Arm, Arm_Torso, Head)",
                        *cap);
      req.max_human_effort = e;
    }
    engine.computeAll();
    const Plan plan = planTask(engine, req, defaultTaskSet(), params);
    if (plan.outcome.status == Status::kInvalidInput)
      throw badOption(*file, "request", "a plannable request", plan.outcome.summary());
    nlohmann::json j = planJson(plan, req, scene, engine.hierarchy());
    j["params"] = manava::params::toJson(params);
    if (!out->empty()) {
      nlohmann::json v = j;
      v["scene"] = *file;
      writeFileAtomic(*out, v.dump(2) + "\n");
    }
    if (*json)
      std::printf("%s\n", j.dump(2).c_str());
    else
      std::printf("%s\n", planSummary(plan, req, scene, engine.hierarchy()).c_str());
    return exitCode(plan.outcome.status);
  };
}

}  // namespace
}  // namespace manava::cli

MANAVA_COMMAND("plan", "Human-aware manipulation: show, give, make-accessible, hide, put-away, hide-away (ch. 7)", 40,
               manava::cli::setupPlan);
