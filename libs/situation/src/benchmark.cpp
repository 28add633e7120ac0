// The situation benchmark (see benchmark.h).
#include "manava/situation/benchmark.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <numeric>

#include "manava/core/file_io.h"
#include "manava/situation/assessor.h"
#include "manava/situation/scenarios.h"
#include "manava/world/scene_loader.h"

namespace manava::situation {
namespace {

nlohmann::json summary(std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  auto pct = [&](double p) { return ms[std::min(ms.size() - 1, static_cast<std::size_t>(p * (ms.size() - 1) + 0.5))]; };
  const double mean = std::accumulate(ms.begin(), ms.end(), 0.0) / static_cast<double>(ms.size());
  return {
      {"p50_ms", pct(0.5)}, {"p95_ms", pct(0.95)}, {"mean_ms", mean}, {"max_ms", ms.back()}, {"fps", 1000.0 / mean}};
}

double mean(const std::vector<double>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(std::max<std::size_t>(1, v.size()));
}

struct Run {
  std::vector<double> total_ms, perspective_ms, facts_ms, cpu_ms, facts_cpu_ms;
  std::map<std::string, std::string> facts;
  std::size_t changes = 0, events = 0;
};

Run replay(const Scenario& s, bool from_scratch) {
  world::Scene scene = world::parseScene(s.scene_yaml, s.name + ".yaml", dataDir() / "scenes");
  const auto frames = world::parseWorldStream(s.stream_jsonl, s.name + ".jsonl");
  world::validateWorldStream(scene, frames, s.name + ".jsonl");
  SituationAssessor sa(scene, defaultSituationParams(), {true, from_scratch});
  sa.start(frames.front().t);
  Run r;
  for (std::size_t i = 1; i < frames.size(); ++i) {
    const FrameStats st = sa.step(frames[i], s.name + ".jsonl");
    r.total_ms.push_back(st.total_ms);
    r.perspective_ms.push_back(st.perspective_ms);
    r.facts_ms.push_back(st.facts_ms);
    r.cpu_ms.push_back(st.cpu_ms);
    r.facts_cpu_ms.push_back(st.facts_cpu_ms);
  }
  for (const auto& [k, f] : sa.store().current()) r.facts[k.owner + " " + k.text()] = valueText(f.value);
  r.changes = sa.store().changes().size();
  r.events = sa.store().events().size();
  return r;
}

}  // namespace

nlohmann::json runSituationBenchmark(const SituationBenchRequest& req) {
  const Scenario s = benchScenario(req.seconds, req.hz, req.seed);
  const Run inc = replay(s, false);
  nlohmann::json j = {{"scene", s.name},
                      {"seconds", req.seconds},
                      {"hz", req.hz},
                      {"frames", inc.total_ms.size()},
                      {"agents", 3},
                      {"objects", 20},
                      {"incremental", summary(inc.total_ms)},
                      {"incremental_perspective", summary(inc.perspective_ms)},
                      {"incremental_cpu", summary(inc.cpu_ms)},
                      // The situation side of a frame (detectors and beliefs, after the
                      // perspective update), and its share of the frame.
                      {"incremental_facts", summary(inc.facts_ms)},
                      {"incremental_facts_cpu", summary(inc.facts_cpu_ms)},
                      {"situation_share", mean(inc.facts_ms) / mean(inc.total_ms)},
                      {"situation_share_cpu", mean(inc.facts_cpu_ms) / mean(inc.cpu_ms)},
                      {"params", situationParamsJson(defaultSituationParams())},
                      {"facts", inc.facts.size()},
                      {"changes", inc.changes},
                      {"events", inc.events}};
  if (req.reference) {
    const Run ref = replay(s, true);
    j["reference"] = summary(ref.total_ms);
    j["reference_perspective"] = summary(ref.perspective_ms);
    j["reference_cpu"] = summary(ref.cpu_ms);
    j["cpu_ratio"] = j["reference_cpu"]["mean_ms"].get<double>() / j["incremental_cpu"]["mean_ms"].get<double>();
    j["ratio"] = j["reference"]["mean_ms"].get<double>() / j["incremental"]["mean_ms"].get<double>();
    j["same_facts"] = ref.facts == inc.facts;
  }
  return j;
}

}  // namespace manava::situation
