// `manava navigate MAP.yaml --from X,Y[,THETA] --to X,Y …`: one run of a planner in the simulator.
#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_checks.h"
#include "cli_json.h"
#include "command.h"
#include "manava/core/error.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/core/status.h"
#include "manava/navigation/behaviours.h"
#include "manava/navigation/controllers.h"
#include "manava/navigation/metrics.h"
#include "manava/navigation/reactive_people.h"
#include "manava/navigation/scenarios.h"
#include "manava/navigation/svg.h"
#include "metric_json.h"

namespace {

std::vector<double> parseNumbers(const std::string& s, const std::string& opt, std::size_t lo, std::size_t hi) {
  std::vector<double> v;
  std::size_t pos = 0;
  while (pos <= s.size()) {
    const std::size_t e = s.find(',', pos);
    const std::string tok = s.substr(pos, e == std::string::npos ? std::string::npos : e - pos);
    char* end = nullptr;
    const double x = std::strtod(tok.c_str(), &end);
    if (tok.empty() || *end != '\0' || !std::isfinite(x)) {
      throw manava::InputError(
          manava::InputIssue{{"command line", 0, 0}, opt, "comma-separated numbers", "'" + s + "'"});
    }
    v.push_back(x);
    if (e == std::string::npos) break;
    pos = e + 1;
  }
  if (v.size() < lo || v.size() > hi) {
    throw manava::InputError(manava::InputIssue{
        {"command line", 0, 0}, opt, std::to_string(lo) + " to " + std::to_string(hi) + " numbers", "'" + s + "'"});
  }
  return v;
}

}  // namespace

MANAVA_COMMAND(
    "navigate", "plan and simulate a robot run on a ROS map with optional recorded people", 50,
    [](CLI::App& sub) -> manava::cli::Runner {
      struct Opts {
        std::string map, from, to, humans, planner = "social", svg, rules, params, offset = "0,0", people = "replay";
        double rotation_deg = 0.0, time_offset = 0.0, max_time = 90.0;
        bool json = false;
        bool no_timings = false;
        std::uint64_t seed = 1;
      };
      auto o = std::make_shared<Opts>();
      sub.add_option("map", o->map, "ROS map_server YAML")->required();
      sub.add_option("--from", o->from, "start X,Y[,THETA] (m, rad)")->required();
      sub.add_option("--to", o->to, "goal X,Y (m)")->required();
      sub.add_option("--humans", o->humans, "tracks CSV frame,time_s,ped_id,x_m,y_m");
      CLI::Option* humans = sub.get_option("--humans");
      sub.add_option("--humans-offset", o->offset, "X,Y added to the tracks (m)")->needs(humans);
      sub.add_option("--humans-rotation", o->rotation_deg, "rotation of the tracks (deg)")
          ->check(manava::cli::finiteIn(-3600.0, 3600.0))
          ->needs(humans);
      sub.add_option("--humans-time", o->time_offset, "track time that becomes t = 0 (s)")
          ->check(manava::cli::finiteIn(-1e9, 1e9))
          ->needs(humans);
      sub.add_option("--planner", o->planner, "social|predictive|dwa|social_force|reactive|shortest|voronoi")
          ->check(CLI::IsMember({"social", "predictive", "dwa", "social_force", "reactive", "shortest", "voronoi"}));
      sub.add_option("--people", o->people, "replay (recorded, never yield) | yielding (recorded, yield to the robot)")
          ->check(CLI::IsMember({"replay", "yielding"}));
      sub.add_option("--params", o->params,
                     "controller parameters YAML (ControllerParams; default data/navigation/controller.yaml values)");
      sub.add_option("--rules", o->rules, "rule-set YAML (default data/navigation/rules.yaml)");
      sub.add_option("--svg", o->svg, "write an SVG picture");
      sub.add_option("--max-time", o->max_time, "simulated seconds")
          ->check(manava::cli::finiteAbove(0.0, 3600.0))
          ->capture_default_str();
      sub.add_option("--seed", o->seed, "random seed")->check(manava::cli::seedValue())->capture_default_str();
      sub.add_flag("--json", o->json, "print JSON (schema manava.navigate/1, docs/cli.md)");
      manava::cli::addNoTimingsFlag(sub, o->no_timings);
      return [o] {
        using namespace manava::navigation;
        if (!o->svg.empty()) manava::checkOutputFile(o->svg, "--svg");
        const RuleSet rules = o->rules.empty() ? defaultRuleSet() : loadRuleSet(o->rules);
        const ControllerParams cparams = o->params.empty() ? ControllerParams{} : loadControllerParams(o->params);
        Scenario s;
        s.name = "navigate";
        s.map = loadRosMap(o->map);
        const auto from = parseNumbers(o->from, "--from", 2, 3);
        const auto to = parseNumbers(o->to, "--to", 2, 2);
        s.start.p_M = {from[0], from[1]};
        s.start.theta_rad = from.size() > 2 ? from[2] : 0.0;
        s.goal_M = {to[0], to[1]};
        s.max_time_s = o->max_time;
        // Before simulating: a start or goal off the map, in a wall, in unknown space or in another
        // free region than the start is the caller's mistake: exit 2 with the reason, at once.
        if (const manava::Outcome ends = checkEndpoints(s.map, s.start.p_M, s.goal_M); !ends.ok()) {
          std::fprintf(stderr, "manava navigate: %s: %s (map %s)\n", std::string(manava::toString(ends.status)).c_str(),
                       ends.summary().c_str(), o->map.c_str());
          return manava::exitCode(ends.status);
        }
        if (!o->humans.empty()) {
          const auto off = parseNumbers(o->offset, "--humans-offset", 2, 2);
          TrackPlacement pl{{off[0], off[1]}, manava::deg2rad(o->rotation_deg), o->time_offset};
          // A recorded walker placed where this map has walls or unknown space would walk through
          // them: each track is cut there and its free segments are kept (and counted).
          ClipStats clip;
          for (const Track& t : clipTracksToFree(placeTracks(loadTracksCsv(o->humans), pl), s.map, 5, &clip)) {
            if (t.end() < 0.0) continue;
            PersonSpec p = replayedPerson(t);
            if (o->people == "yielding") p.kind = PersonSpec::Kind::kYieldingReplay;
            s.people.push_back(std::move(p));
          }
          if (clip.samples_kept < clip.samples_in) {
            std::fprintf(stderr,
                         "manava navigate: tracks clipped to the map's free space: %d tracks -> %d free segments "
                         "(%d dropped), %d of %d samples kept\n",
                         clip.tracks_in, clip.segments_out, clip.tracks_dropped, clip.samples_kept, clip.samples_in);
          }
        }
        const ScenarioRun r = runScenario(s, *plannerKindFromString(o->planner), rules, o->seed, cparams);
        // No first plan (e.g. no passage wide enough for the robot): the run stopped at once; say why.
        if (!r.plans.empty() && !r.plans.front().ok()) {
          const PlanResult& p = r.plans.front();
          std::fprintf(stderr, "manava navigate: %s: %s (map %s)\n", std::string(manava::toString(p.status)).c_str(),
                       p.failures.empty() ? "no path" : p.failures.front().format().c_str(), o->map.c_str());
          return manava::exitCode(p.status);
        }
        if (!o->svg.empty()) {
          manava::writeFileAtomic(o->svg, renderSvg(s.map, r.structure, rules, &r.sim, r.sim.last_path_M));
        }
        // Rules the plans had to relax (C.3 when every way crosses a passage narrower than d3).
        std::vector<std::string> relaxed;
        for (const PlanResult& p : r.plans) {
          for (const std::string& rule : p.relaxed_rules) {
            if (std::find(relaxed.begin(), relaxed.end(), rule) != relaxed.end()) continue;
            relaxed.push_back(rule);
            for (const manava::FailureRecord& f : p.failures) {
              if (f.constraint == rule)
                std::fprintf(stderr, "manava navigate: %s relaxed: %s\n", rule.c_str(), f.message.c_str());
            }
          }
        }
        nlohmann::json j;
        j["planner"] = o->planner;
        j["relaxed_rules"] = relaxed;
        j["params"] = manava::params::toJson(cparams);
        j["rules"] = manava::params::toJson(rules);  // --rules FILE takes it back
        j["plan_status"] = r.plans.empty() ? "none" : std::string(manava::toString(r.plans.front().status));
        j["seed"] = o->seed;
        j["path"] = nlohmann::json::array();
        for (const auto& sm : r.sim.robot) j["path"].push_back({{"x", sm.p_M.x()}, {"y", sm.p_M.y()}, {"t", sm.t_s}});
        j["map"] = o->map;  // so `manava view --run` finds the map without --map
        j["people"] = nlohmann::json::array();
        for (std::size_t i = 0; i < r.sim.people.size(); ++i) {
          nlohmann::json samples = nlohmann::json::array();
          for (const auto& sm : r.sim.people[i])
            samples.push_back({{"t", sm.t_s}, {"x", sm.p_M.x()}, {"y", sm.p_M.y()}, {"active", sm.active}});
          j["people"].push_back({{"id", i < r.sim.person_ids.size() ? r.sim.person_ids[i] : static_cast<int>(i)},
                                 {"radius", i < r.sim.person_radii.size() ? r.sim.person_radii[i] : 0.25},
                                 {"samples", std::move(samples)}});
        }
        for (const auto& [k, v] : metricFields(r.metrics)) j["metrics"][k] = manava::cli::metricJson(v);
        j["events"] = nlohmann::json::array();
        for (const auto& e : r.sim.events) {
          j["events"].push_back({{"t", e.t_s},
                                 {"type", e.type},
                                 {"reason", e.reason},
                                 {"person", e.person},
                                 {"side", e.side},
                                 {"distance_m", e.distance_m}});
        }
        if (o->json) {
          std::printf("%s\n", manava::cli::finishJsonDocument(std::move(j), "navigate", o->no_timings).c_str());
        } else {
          std::printf(
              "planner %s: %s in %.1f s, path %.2f m (shortest %.2f m), collisions %d (+%d at a person's appearance), "
              "SocNavBench success %s, replans %d, weighted discomfort %.1f\n",
              o->planner.c_str(), r.metrics.reached ? "reached the goal" : "did not reach the goal",
              r.metrics.time_to_goal_s, r.metrics.path_length_m, r.metrics.shortest_length_m, r.metrics.collisions,
              r.metrics.collisions_at_appearance, r.metrics.success ? "yes" : "no", r.metrics.replans,
              r.metrics.weighted_discomfort);
        }
        return r.metrics.reached ? 0 : 1;
      };
    });
