// `manava bench navigation [--json]`: every planner on the scripted suite and the real-track replays.
#include <cstdio>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>

#include "bench_registry.h"
#include "cli_checks.h"
#include "manava/core/file_io.h"
#include "manava/navigation/eval_stats.h"
#include "manava/navigation/scenarios.h"
#include "metric_json.h"
#include "progress_bar.h"

namespace {
/// `--eval SET`: every planner on an issue-16 evaluation set (yielding people); medians and 95 %
/// bootstrap intervals per planner, and the must-show comparison of social against predictive.
int runEvaluation(const std::string& set, int limit, const std::vector<int>& shard,
                  const std::vector<manava::navigation::PlannerKind>& kinds, bool json) {
  using namespace manava::navigation;
  const RuleSet rules = defaultRuleSet();
  std::vector<Scenario> suite = evaluationScenarios(manava::sharedDataDir(), set);
  if (suite.empty()) {
    std::fprintf(stderr, "manava bench navigation: evaluation set '%s' needs the shared data (none found)\n",
                 set.c_str());
    return 2;
  }
  if (limit > 0 && static_cast<std::size_t>(limit) < suite.size()) {
    // An even spread over the set (every k-th run), not its first windows only.
    std::vector<Scenario> picked;
    const double step = static_cast<double>(suite.size()) / limit;
    for (int i = 0; i < limit; ++i) picked.push_back(std::move(suite[static_cast<std::size_t>(i * step)]));
    suite = std::move(picked);
  }
  if (shard.size() == 2) {  // runs i with i mod N = K: N processes share the set
    std::vector<Scenario> mine;
    for (std::size_t i = 0; i < suite.size(); ++i) {
      if (static_cast<int>(i % static_cast<std::size_t>(shard[1])) == shard[0]) mine.push_back(std::move(suite[i]));
    }
    suite = std::move(mine);
  }
  nlohmann::json j;
  j["set"] = set;
  j["runs_per_planner"] = suite.size();
  struct Series {
    std::vector<double> disc, ratio, time, success, reached, robot_coll, appear, work, deviation;
  };
  std::map<std::string, Series> series;
  int done = 0;
  const int total = static_cast<int>(suite.size() * kinds.size());
  manava::cli::ProgressBar bar("bench navigation --eval " + set);
  for (const Scenario& s : suite) {
    for (PlannerKind k : kinds) {
      const ScenarioRun r = runScenario(s, k, rules, 1);
      const Metrics& m = r.metrics;
      Series& x = series[toString(k)];
      x.disc.push_back(m.weighted_discomfort);
      if (m.path_ratio && m.reached) x.ratio.push_back(*m.path_ratio);
      x.time.push_back(m.time_to_goal_s);
      x.success.push_back(m.success);
      x.reached.push_back(m.reached);
      x.robot_coll.push_back(m.collisions_robot_caused);
      x.appear.push_back(m.collisions_at_appearance);
      x.work.push_back(m.social_work);
      x.deviation.push_back(m.people_deviation_m);
      nlohmann::json run{{"planner", toString(k)}, {"scenario", s.name}};
      for (const auto& [name, v] : metricFields(m)) run["metrics"][name] = manava::cli::metricJson(v);
      if (json) j["runs"].push_back(std::move(run));
      bar.update(static_cast<double>(++done) / total, s.name);
    }
  }
  bar.finish();
  const auto est = [](const Estimate& e) {
    return nlohmann::json{{"value", e.value}, {"ci95", {e.lo, e.hi}}, {"n", e.n}};
  };
  if (!json)
    std::printf("%-12s %5s %-24s %-22s %-22s %-20s %6s %6s %-18s\n", "planner", "runs", "discomfort median [CI]",
                "success rate [CI]", "path ratio med [CI]", "time median [CI]", "robotC", "appear", "social work med");
  for (PlannerKind k : kinds) {
    const Series& x = series[toString(k)];
    const Estimate d = bootstrapMedian(x.disc), sr = bootstrapMean(x.success), pr = bootstrapMedian(x.ratio),
                   t = bootstrapMedian(x.time), rc = bootstrapMean(x.reached), w = bootstrapMedian(x.work);
    double robot_coll = 0, appear = 0;
    for (double c : x.robot_coll) robot_coll += c;
    for (double c : x.appear) appear += c;
    nlohmann::json& o = j["summary"][toString(k)];
    o["weighted_discomfort_median"] = est(d);
    o["weighted_discomfort_mean"] = est(bootstrapMean(x.disc));
    o["success_rate"] = est(sr);
    o["reached_rate"] = est(rc);
    o["path_ratio_median"] = est(pr);
    o["time_median_s"] = est(t);
    o["social_work_median"] = est(w);
    o["people_deviation_median_m"] = est(bootstrapMedian(x.deviation));
    o["collisions_robot_caused"] = static_cast<long long>(robot_coll);
    o["collisions_at_appearance"] = static_cast<long long>(appear);
    if (!json)
      std::printf(
          "%-12s %5d %6.2f [%6.2f, %6.2f]  %5.3f [%5.3f, %5.3f]  %5.3f [%5.3f, %5.3f]  %5.1f [%5.1f, %5.1f]  %6.0f "
          "%6.0f %6.2f\n",
          toString(k), d.n, d.value, d.lo, d.hi, sr.value, sr.lo, sr.hi, pr.value, pr.lo, pr.hi, t.value, t.lo, t.hi,
          robot_coll, appear, w.value);
  }
  if (json) std::printf("%s\n", j.dump(2).c_str());
  return 0;
}
}  // namespace

MANAVA_BENCH_TARGET(
    "navigation", "planners x scenarios x social metrics (scripted suite + UCY replays)",
    [](CLI::App& sub) -> manava::cli::Runner {
      auto json = std::make_shared<bool>(false);
      auto pairs = std::make_shared<int>(2);
      auto extended = std::make_shared<bool>(false);
      sub.add_flag("--json", *json, "print JSON runs[] with planner, scenario, metrics");
      sub.add_option("--pairs", *pairs, "robot start/goal pairs per replay map")
          ->check(manava::cli::integerIn(0, 100))
          ->capture_default_str();
      sub.add_flag("--extended", *extended,
                   "also run the 60 extended UCY replays (set replay_extended; a few minutes)");
      auto eval = std::make_shared<std::string>();
      auto limit = std::make_shared<int>(0);
      auto planners = std::make_shared<std::vector<std::string>>(
          std::vector<std::string>{"social", "predictive", "dwa", "social_force", "reactive"});
      sub.add_option("--eval", *eval,
                     "run an issue-16 evaluation set instead (people yield): open (216 runs) | "
                     "laas (216 runs)")
          ->check(CLI::IsMember({"open", "laas"}));
      sub.add_option("--limit", *limit, "--eval: at most this many runs per planner, spread over the set")
          ->check(CLI::Range(1, 100000));
      auto shard = std::make_shared<std::vector<int>>();
      sub.add_option("--shard", *shard, "--eval: K,N runs only those whose index mod N is K (N processes share a set)")
          ->delimiter(',')
          ->expected(2)
          ->check(CLI::Range(0, 1000));
      sub.add_option("--planners", *planners, "--eval: planners to compare")
          ->delimiter(',')
          ->check(CLI::IsMember({"social", "predictive", "dwa", "social_force", "reactive", "shortest", "voronoi"}));
      return [json, pairs, extended, eval, limit, shard, planners] {
        if (!eval->empty()) {
          std::vector<manava::navigation::PlannerKind> kinds;
          for (const std::string& p : *planners) kinds.push_back(*manava::navigation::plannerKindFromString(p));
          if (!shard->empty() && (*shard)[0] >= (*shard)[1]) {
            std::fprintf(stderr, "manava bench navigation: --shard K,N needs K < N (got %d,%d)\n", (*shard)[0],
                         (*shard)[1]);
            return 2;
          }
          return runEvaluation(*eval, *limit, *shard, kinds, *json);
        }
        using namespace manava::navigation;
        const RuleSet rules = defaultRuleSet();
        std::vector<Scenario> suite = scriptedScenarios();
        for (Scenario& s : replayScenarios(manava::sharedDataDir(), *pairs)) suite.push_back(std::move(s));
        if (*extended) {
          for (Scenario& s : extendedReplayScenarios(manava::sharedDataDir())) suite.push_back(std::move(s));
        }
        const PlannerKind kinds[] = {PlannerKind::kSocial,      PlannerKind::kPredictive, PlannerKind::kDwa,
                                     PlannerKind::kSocialForce, PlannerKind::kReactive,   PlannerKind::kShortest,
                                     PlannerKind::kVoronoi};
        nlohmann::json j;
        j["runs"] = nlohmann::json::array();
        std::map<std::string, std::map<std::string, double>> totals;  // planner -> set -> discomfort
        if (!*json)
          std::printf("%-26s %-9s %4s %4s %7s %6s %6s %6s %5s %6s %7s %5s\n", "scenario", "planner", "ok", "coll",
                      "len_m", "ratio", "pers_s", "passOK", "pass", "disc", "plan_ms", "repl");
        // With --json nothing is printed until the end: a bar on stderr (a terminal only) shows the runs.
        manava::cli::ProgressBar bar("bench navigation");
        int done = 0;
        const double total = static_cast<double>(suite.size() * std::size(kinds));
        for (const Scenario& s : suite) {
          const std::string set = s.name.rfind("ucyx_", 0) == 0                                   ? "replay_extended"
                                  : s.name.rfind("ucy_", 0) == 0 || s.name.rfind("laas_", 0) == 0 ? "replay"
                                                                                                  : "scripted";
          for (PlannerKind k : kinds) {
            const ScenarioRun r = runScenario(s, k, rules, 1);
            const Metrics& m = r.metrics;
            totals[toString(k)][set] += m.weighted_discomfort;
            totals[toString(k)][set + "_collisions"] += m.collisions;
            totals[toString(k)][set + "_collisions_robot_caused"] += m.collisions_robot_caused;
            totals[toString(k)][set + "_collisions_person_caused"] += m.collisions_person_caused;
            totals[toString(k)][set + "_collisions_at_appearance"] += m.collisions_at_appearance;
            totals[toString(k)][set + "_discomfort_I"] += m.discomfort.weighted_physical;
            totals[toString(k)][set + "_discomfort_II"] += m.discomfort.weighted_unexpected;
            totals[toString(k)][set + "_discomfort_III"] += m.discomfort.weighted_unintuitive;
            totals[toString(k)][set + "_success"] += m.success;
            totals[toString(k)][set + "_reached"] += m.reached;
            nlohmann::json run{{"planner", toString(k)}, {"scenario", s.name}, {"set", set}};
            for (const auto& [name, v] : metricFields(m)) run["metrics"][name] = manava::cli::metricJson(v);
            j["runs"].push_back(run);
            ++done;
            if (*json) bar.update(done / total, s.name);
            if (!*json) {
              std::printf("%-26s %-9s %4d %4d %7.2f %6.3f %6.1f %6d %5d %6.1f %7.2f %5d\n", s.name.c_str(), toString(k),
                          m.success, m.collisions, m.path_length_m, m.path_ratio.value_or(0.0),
                          m.personal_time_s + m.intimate_time_s, m.correct_side_passes, m.passes, m.weighted_discomfort,
                          m.plan_ms_mean, m.replans);
            }
          }
        }
        bar.finish();
        for (const auto& [planner, sets] : totals) {
          for (const auto& [set, v] : sets) j["totals"][planner][set] = v;
        }
        if (*json) {
          std::printf("%s\n", j.dump(2).c_str());
        } else {
          for (const auto& [planner, sets] : totals) {
            std::printf("total %-9s", planner.c_str());
            for (const auto& [set, v] : sets) std::printf("  %s=%.1f", set.c_str(), v);
            std::printf("\n");
          }
          for (const char* set : {"scripted", "replay", "replay_extended"}) {
            const double prr = totals["reactive"][set];
            if (prr > 0)
              std::printf("%s: social discomfort %.1f vs reactive %.1f: %.0f %% lower\n", set, totals["social"][set],
                          prr, 100.0 * (1.0 - totals["social"][set] / prr));
          }
        }
        return 0;
      };
    });
