// `manava navigate MAP.yaml --from X,Y[,THETA] --to X,Y …`: one run of a planner in the simulator.
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli_checks.h"
#include "command.h"
#include "manava/core/error.h"
#include "manava/core/file_checks.h"
#include "manava/core/file_io.h"
#include "manava/navigation/behaviours.h"
#include "manava/navigation/controllers.h"
#include "manava/navigation/metrics.h"
#include "manava/navigation/scenarios.h"
#include "manava/navigation/svg.h"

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
        std::string map, from, to, humans, planner = "social", svg, rules, offset = "0,0";
        double rotation_deg = 0.0, time_offset = 0.0, max_time = 90.0;
        bool json = false;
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
      sub.add_option("--planner", o->planner, "social|shortest|voronoi|reactive")
          ->check(CLI::IsMember({"social", "shortest", "voronoi", "reactive"}));
      sub.add_option("--rules", o->rules, "rule-set YAML (default data/navigation/rules.yaml)");
      sub.add_option("--svg", o->svg, "write an SVG picture");
      sub.add_option("--max-time", o->max_time, "simulated seconds")
          ->check(manava::cli::finiteAbove(0.0, 3600.0))
          ->capture_default_str();
      sub.add_option("--seed", o->seed, "random seed")->check(manava::cli::seedValue())->capture_default_str();
      sub.add_flag("--json", o->json, "print JSON");
      return [o] {
        using namespace manava::navigation;
        if (!o->svg.empty()) manava::checkOutputFile(o->svg, "--svg");
        const RuleSet rules = o->rules.empty() ? defaultRuleSet() : loadRuleSet(o->rules);
        Scenario s;
        s.name = "navigate";
        s.map = loadRosMap(o->map);
        const auto from = parseNumbers(o->from, "--from", 2, 3);
        const auto to = parseNumbers(o->to, "--to", 2, 2);
        s.start.p_M = {from[0], from[1]};
        s.start.theta_rad = from.size() > 2 ? from[2] : 0.0;
        s.goal_M = {to[0], to[1]};
        s.max_time_s = o->max_time;
        if (!o->humans.empty()) {
          const auto off = parseNumbers(o->offset, "--humans-offset", 2, 2);
          TrackPlacement pl{{off[0], off[1]}, manava::deg2rad(o->rotation_deg), o->time_offset};
          int dropped = 0;
          for (const Track& t : placeTracks(loadTracksCsv(o->humans), pl)) {
            if (t.end() < 0.0) continue;
            // A recorded walker placed where this map has walls or unknown space would walk through
            // them: such tracks are left out (and counted), as in the replay scenarios.
            bool on_free = true;
            for (const auto& q : t.p) on_free = on_free && !s.map.blocked(s.map.cellAt(q));
            if (!on_free) {
              ++dropped;
              continue;
            }
            s.people.push_back(replayedPerson(t));
          }
          if (dropped > 0) {
            std::fprintf(
                stderr,
                "manava navigate: %d of the tracks cross blocked or unknown cells of the map and were left out\n",
                dropped);
          }
        }
        const ScenarioRun r = runScenario(s, *plannerKindFromString(o->planner), rules, o->seed);
        if (!o->svg.empty()) {
          manava::writeFileAtomic(o->svg, renderSvg(s.map, r.structure, rules, &r.sim, r.sim.last_path_M));
        }
        nlohmann::json j;
        j["planner"] = o->planner;
        j["seed"] = o->seed;
        j["path"] = nlohmann::json::array();
        for (const auto& sm : r.sim.robot) j["path"].push_back({{"x", sm.p_M.x()}, {"y", sm.p_M.y()}, {"t", sm.t_s}});
        for (const auto& [k, v] : metricFields(r.metrics)) j["metrics"][k] = v;
        j["metrics"]["success"] = r.metrics.success;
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
          std::printf("%s\n", j.dump(2).c_str());
        } else {
          std::printf(
              "planner %s: %s in %.1f s, path %.2f m (shortest %.2f m), collisions %d, replans %d, weighted discomfort "
              "%.1f\n",
              o->planner.c_str(), r.metrics.success ? "reached the goal" : "did not reach the goal",
              r.metrics.time_to_goal_s, r.metrics.path_length_m, r.metrics.shortest_length_m, r.metrics.collisions,
              r.metrics.replans, r.metrics.weighted_discomfort);
        }
        return r.metrics.success ? 0 : 1;
      };
    });
