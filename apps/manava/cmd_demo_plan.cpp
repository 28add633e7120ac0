// `manava demo` section "plan": the PR2 plans to give the bottle to human1 on the default scene
// (thesis ch. 7), with the per-stage candidate counts.
#include <fmt/format.h>

#include "demo_registry.h"
#include "manava/manipulation/plan_json.h"
#include "manava/world/scene.h"

namespace manava::cli {
namespace {

DemoSection planSection(const DemoContext& ctx) {
  DemoSection s;
  s.title = "Manipulation: give the bottle to human1 (thesis ch. 7)";
  const auto object = ctx.scene.findEntity("bottle");
  const auto robot = ctx.scene.findAgent("pr2");
  const auto human = ctx.scene.findAgent("human1");
  if (!object || !robot || !human) {
    s.text = "scene has no bottle, pr2 and human1: skipped\n";
    s.json = {{"skipped", true}};
    return s;
  }
  perspective::PerspectiveEngine engine(ctx.scene);
  engine.computeAll();
  manipulation::PlanRequest req;
  req.task = manipulation::TaskType::kGive;
  req.object = *object;
  req.performer = *robot;
  req.target = *human;
  // The deadline is the only clock in the demo (under valgrind, 50x slower, every other section is
  // byte-identical): a wide safety net keeps the report the same on a slow or loaded machine. The
  // give takes about 1.6 s on one quiet core.
  req.deadline_ms = 120000;
  const manipulation::Plan plan = manipulation::planTask(engine, req);
  s.json = manipulation::planJson(plan, req, ctx.scene, engine.hierarchy());
  s.json.erase("trajectories");  // the waypoints are for `manava plan --out`; keep the report short
  std::string t = manipulation::planSummary(plan, req, ctx.scene, engine.hierarchy()) + "\n";
  for (const auto& st : plan.stages)
    t += fmt::format("  {:<13} in {:>8} out {:>8} {:>8.1f} ms\n", st.name, st.in, st.out, st.ms);
  s.text = t;
  return s;
}

}  // namespace
}  // namespace manava::cli

MANAVA_DEMO_SECTION("plan", 40, manava::cli::planSection);
