// `manava guide MAP.yaml --from X,Y --to X,Y --person BEHAVIOUR|TRACK.csv [--seed N]
// [--controller guide|wait_and_move|follow_person] [--svg OUT.svg] [--json]`: one guided tour in
// the simulator; prints the state timeline and metrics, or the full JSON (docs/guide.md).
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_checks.h"
#include "cli_json.h"
#include "command.h"
#include "manava/core/error.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/guide/guide_run.h"
#include "manava/navigation/grid_map.h"

namespace manava::cli {
namespace {

Vec2 parsePoint(const std::string& text, const char* option) {
  std::istringstream in(text);
  double x = 0.0;
  double y = 0.0;
  char comma = 0;
  if (!(in >> x >> comma >> y) || comma != ',' || !(in >> std::ws).eof() || !std::isfinite(x) || !std::isfinite(y)) {
    throw InputError(InputIssue{{"command line", 0, 0}, option, "X,Y in metres (e.g. 3,4.5)", text});
  }
  return {x, y};
}

Runner setupGuide(CLI::App& sub) {
  struct Options {
    std::string map, from, to, person, svg, controller = "guide", params;
    std::uint64_t seed = 1;
    bool json = false;
    bool no_timings = false;
    bool stochastic = false;
    double max_time = 150.0;
  };
  auto o = std::make_shared<Options>();
  sub.add_option("MAP", o->map, "ROS map YAML (map_server format)")->required();
  sub.add_option("--from", o->from, "robot start X,Y (m, map frame)")->required();
  sub.add_option("--to", o->to, "goal X,Y (m, map frame)")->required();
  sub.add_option("--person", o->person, "guided person: a behaviour name or a track CSV (frame,time_s,ped_id,x_m,y_m)")
      ->required();
  sub.add_option("--seed", o->seed, "seed (behaviour variations, simulator)")
      ->check(seedValue())
      ->capture_default_str();
  sub.add_flag("--stochastic", o->stochastic, "draw the behaviour's durations and offsets from the seed");
  sub.add_option("--controller", o->controller, "guide | wait_and_move | follow_person (baselines)");
  sub.add_option("--params", o->params, "guide parameters YAML (default data/guide/guide.yaml)");
  sub.add_option("--max-time", o->max_time, "simulated seconds at most")
      ->check(finiteAbove(0.0, 3600.0))
      ->capture_default_str();
  sub.add_option("--svg", o->svg, "write an SVG of the run");
  sub.add_flag("--json", o->json, "print the full run as JSON (schema manava.guide/1, docs/cli.md)");
  addNoTimingsFlag(sub, o->no_timings);
  return [o]() {
    if (!o->svg.empty()) checkOutputFile(o->svg, "--svg");
    const auto kind = guide::controllerKindFromString(o->controller);
    if (!kind) {
      throw InputError(
          InputIssue{{"command line", 0, 0}, "--controller", "guide, wait_and_move or follow_person", o->controller});
    }
    if (!(o->max_time > 0.0 && o->max_time <= 3600.0)) {
      throw InputError(
          InputIssue{{"command line", 0, 0}, "--max-time", "seconds in (0, 3600]", std::to_string(o->max_time)});
    }
    guide::GuideScenario sc;
    sc.from_M = parsePoint(o->from, "--from");
    sc.to_M = parsePoint(o->to, "--to");
    sc.person = o->person;
    sc.stochastic = o->stochastic;
    sc.max_time_s = o->max_time;
    const bool is_track = o->person.size() > 4 && o->person.substr(o->person.size() - 4) == ".csv";
    if (!is_track) guide::GuidedPerson probe(o->person, o->seed, false);  // validates the name before loading the map
    sc.map = navigation::loadRosMap(o->map);
    const guide::GuideParams params =
        o->params.empty() ? guide::defaultGuideParams() : guide::loadGuideParams(o->params);
    const navigation::RuleSet rules = navigation::defaultRuleSet();
    const guide::GuideRun run = guide::runGuide(sc, *kind, o->seed, params, rules);
    if (!o->svg.empty()) writeFileAtomic(o->svg, guide::guideRunSvg(run, sc.map));
    if (o->json) {
      nlohmann::json j = nlohmann::json::parse(guide::guideRunJson(run));
      j["params"] = guide::guideParamsJson(params);  // --params FILE takes it back
      j["rules"] = manava::params::toJson(rules);
      std::printf("%s\n", finishJsonDocument(std::move(j), "guide", o->no_timings).c_str());
      return 0;
    }
    std::printf("%s guiding '%s' on %s (seed %llu)\n", guide::toString(run.kind), o->person.c_str(), o->map.c_str(),
                static_cast<unsigned long long>(o->seed));
    for (const auto& s : run.states)
      std::printf("  t=%6.1f s  %-8s %s\n", s.t_s, guide::toString(s.state), s.reason.c_str());
    const auto& m = run.metrics;
    std::printf("goal reached with the person: %s   deviations: %d (unnecessary: %d)   waits: %d\n",
                m.goal_reached ? "yes" : "no", m.deviations, m.unnecessary_deviations, m.waits);
    std::printf("time: %.1f s (direct %.1f s, ratio %.2f)   re-engaged %d of %d leave episodes", m.total_time_s,
                m.direct_time_s, m.time_ratio, m.reengaged, m.leave_episodes);
    if (m.time_to_reengage_s >= 0) std::printf(", mean %.1f s", m.time_to_reengage_s);
    if (m.meeting_point_error_m >= 0) std::printf(", meeting-point error %.2f m", m.meeting_point_error_m);
    std::printf("\n");
    return 0;
  };
}

MANAVA_COMMAND("guide", "Guide a simulated person to a goal (belief, tolerant guiding, re-engagement, search, break)",
               60, setupGuide);

}  // namespace
}  // namespace manava::cli
