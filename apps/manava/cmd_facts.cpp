// `manava facts SCENE [--stream STATES.jsonl] [--params FILE] [--owner AGENT] [--at T] [--json]`: situation
// assessment of a scene, or of a replayed world-state stream (the timeline of changes and events,
// then the facts at the end or at T). Keys: docs/facts.md. The whole stream is read and checked
// against the scene before anything is printed, so bad input prints one error and nothing else.
#include <cmath>
#include <cstdio>

#include "cli_checks.h"
#include "command.h"
#include "manava/situation/assessor.h"
#include "manava/situation/report.h"
#include "manava/world/scene_loader.h"
#include "manava/world/world_stream.h"

namespace manava::cli {
namespace {

Runner setupFacts(CLI::App& sub) {
  auto file = std::make_shared<std::string>();
  auto stream = std::make_shared<std::string>();
  auto owner = std::make_shared<std::string>();
  auto at = std::make_shared<double>(NAN);
  auto json = std::make_shared<bool>(false);
  auto params_file = std::make_shared<std::string>();
  sub.add_option("SCENE", *file, "scene YAML")->required();
  sub.add_option("--params", *params_file, "situation parameters YAML (keys: data/situation/situation.yaml)");
  sub.add_option("--stream", *stream, "world-state stream (JSON Lines) to replay");
  sub.add_option("--owner", *owner, "only this point of view: robot (ground truth) or an agent's beliefs");
  sub.add_option("--at", *at, "report the facts that held at time T (s) instead of the end")
      ->check(finiteIn(-1e12, 1e12));  // NaN used to pass as "not given"; 1e12 s also covers epoch times
  sub.add_flag("--json", *json, "JSON output: facts[], changes[], events[], divergences[], params");
  return [=]() {
    const situation::SituationParams params =
        params_file->empty() ? situation::defaultSituationParams() : situation::loadSituationParams(*params_file);
    world::Scene scene = world::loadScene(*file);
    std::vector<world::WorldFrame> frames;
    if (!stream->empty()) {
      frames = world::loadWorldStream(*stream);
      world::validateWorldStream(scene, frames, *stream);
    }
    situation::SituationAssessor sa(scene, params);
    if (!owner->empty() && *owner != situation::kRobotOwner) {
      const auto b = sa.believers();
      if (std::find(b.begin(), b.end(), *owner) == b.end())
        throw InputError(
            InputIssue{{*file, 0, 0}, "--owner", "robot or a human agent of the scene", "'" + *owner + "'"});
    }
    const double t0 = frames.empty() ? 0.0 : frames.front().t;
    sa.start(t0);
    for (const auto& f : frames) sa.step(f, *stream);
    situation::ReportRequest req;
    req.owner = *owner;
    if (!std::isnan(*at)) {
      if (!std::isfinite(*at) || *at < t0)
        throw InputError(InputIssue{
            {*file, 0, 0}, "--at", "a time not before the start (" + std::to_string(t0) + ")", std::to_string(*at)});
      req.at = *at;
    }
    const nlohmann::json report = situation::factsReport(sa, req);
    if (*json)
      std::printf("%s\n", report.dump(2).c_str());
    else
      std::printf("%s", situation::factsText(report).c_str());
    return 0;
  };
}

}  // namespace
}  // namespace manava::cli

MANAVA_COMMAND("facts", "Situation assessment: facts, changes, events and belief divergences", 35,
               manava::cli::setupFacts);
