// `manava demo` section "facts": the default scene's facts, the Sally-Anne stream with its one
// belief divergence (human2 still believes the tape is on the table), and S16's fetch attention.
#include <fmt/format.h>

#include "demo_registry.h"
#include "manava/core/file_io.h"
#include "manava/situation/assessor.h"
#include "manava/situation/attention_run.h"
#include "manava/situation/report.h"
#include "manava/situation/scenarios.h"
#include "manava/world/scene_loader.h"

namespace manava::cli {
namespace {

DemoSection factsSection(const DemoContext& ctx) {
  DemoSection s;
  s.title = "Situation assessment: facts, beliefs and a false belief (thesis §5.4, §3.3)";
  // The assessor moves its scene, so it gets its own copy, loaded from the same file.
  world::Scene scene = world::loadScene(ctx.scene.source.empty() ? world::defaultScenePath() : ctx.scene.source);
  situation::SituationAssessor sa(scene);
  sa.start(0.0);
  const nlohmann::json facts = situation::factsReport(sa, {situation::kRobotOwner, {}});
  s.view["facts"] = facts;  // report.html's facts panel (docs/viewer.md)
  std::map<std::string, int> by_predicate;
  std::string t = fmt::format("{}: {} facts of the robot\n", scene.name, facts["facts"].size());
  for (const auto& f : facts["facts"]) {
    const std::string p = f["predicate"].get<std::string>();
    ++by_predicate[p];
    if (p == "isOn" || p == "isIn" || p == "hasPosture" || p == "hasHandMode" || p == "isLookingAt")
      t += fmt::format("  {}({}{}{}) = {}\n", p, f["subject"].get<std::string>(),
                       f.contains("part") ? "." + f["part"].get<std::string>() : "",
                       f["target"].is_null() ? "" : ", " + f["target"].get<std::string>(), f["value"].dump());
  }
  t += "  per predicate:";
  for (const auto& [p, n] : by_predicate) t += fmt::format(" {} {}", p, n);
  t += "\n\nSally-Anne (data/situation/sally-anne.*): human2 turns away, human1 puts the tape into the box\n";
  const situation::Scenario sally = situation::sallyAnneScenario();
  world::Scene sscene = world::parseScene(sally.scene_yaml, "sally-anne.yaml", dataDir() / "situation");
  const auto frames = world::parseWorldStream(sally.stream_jsonl, "sally-anne.jsonl");
  situation::SituationAssessor ssa(sscene);
  ssa.start(frames.front().t);
  for (const auto& f : frames) ssa.step(f, "sally-anne.jsonl");
  const nlohmann::json rep = situation::factsReport(ssa);
  for (const auto& c : rep["changes"]) {
    if (c["subject"] != "grey_tape" || (c["predicate"] != "isOn" && c["predicate"] != "isIn")) continue;
    t += fmt::format("  {:5.1f}  {:<7} {}({}, {}) {} -> {}\n", c["t"].get<double>(), c["owner"].get<std::string>(),
                     c["predicate"].get<std::string>(), c["subject"].get<std::string>(),
                     c["target"].is_null() ? "" : c["target"].get<std::string>(), c["old"].dump(), c["new"].dump());
  }
  for (const auto& d : rep["divergences"])
    t += fmt::format("  divergence: {} believes {} (last seen {:.1f} s); actually {}\n", d["agent"].get<std::string>(),
                     d["believed"].dump(), d["last_seen"].get<double>(), d["actual"].dump());
  // S16 (Fig 5.19): HRP2 fetches the person's attention to a toy, closed loop on the facts.
  const situation::AttentionRun fetch =
      situation::runAttention(situation::s16SceneYaml(), {"fetch", "hrp2", "human1", "toy_dino"});
  t += "\nS16 fetch attention (data/situation/attention.yaml): hrp2 looks at human1, then at the toy\n";
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& [when, phase] : fetch.history) {
    t += fmt::format("  {:5.1f}  {}\n", when, phase);
    phases.push_back({{"t", when}, {"phase", phase}});
  }
  const std::string outcome = fetch.outcome ? std::string(toString(fetch.outcome->status)) : "running";
  t += fmt::format("  outcome: {}\n", outcome);
  s.text = t;
  s.json = {{"scene", facts},
            {"sally_anne", {{"divergences", rep["divergences"]}, {"facts", rep["facts"].size()}}},
            {"s16_fetch", {{"phases", phases}, {"outcome", outcome}}}};
  return s;
}

}  // namespace
}  // namespace manava::cli

MANAVA_DEMO_SECTION("facts", 25, manava::cli::factsSection);
