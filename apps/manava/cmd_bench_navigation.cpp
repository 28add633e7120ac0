// `manava bench navigation [--json]`: every planner on the scripted suite and the real-track replays.
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "bench_registry.h"
#include "cli_checks.h"
#include "manava/core/file_io.h"
#include "manava/navigation/scenarios.h"

MANAVA_BENCH_TARGET("navigation", "planners x scenarios x social metrics (scripted suite + UCY replays)",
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
                      return [json, pairs, extended] {
                        using namespace manava::navigation;
                        const RuleSet rules = defaultRuleSet();
                        std::vector<Scenario> suite = scriptedScenarios();
                        for (Scenario& s : replayScenarios(manava::sharedDataDir(), *pairs))
                          suite.push_back(std::move(s));
                        if (*extended) {
                          for (Scenario& s : extendedReplayScenarios(manava::sharedDataDir()))
                            suite.push_back(std::move(s));
                        }
                        const PlannerKind kinds[] = {PlannerKind::kSocial, PlannerKind::kReactive,
                                                     PlannerKind::kShortest, PlannerKind::kVoronoi};
                        nlohmann::json j;
                        j["runs"] = nlohmann::json::array();
                        std::map<std::string, std::map<std::string, double>> totals;  // planner -> set -> discomfort
                        if (!*json)
                          std::printf("%-26s %-9s %4s %4s %7s %6s %6s %6s %5s %6s %7s %5s\n", "scenario", "planner",
                                      "ok", "coll", "len_m", "ratio", "pers_s", "passOK", "pass", "disc", "plan_ms",
                                      "repl");
                        for (const Scenario& s : suite) {
                          const std::string set = s.name.rfind("ucyx_", 0) == 0 ? "replay_extended"
                                                  : s.name.rfind("ucy_", 0) == 0 || s.name.rfind("laas_", 0) == 0
                                                      ? "replay"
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
                            nlohmann::json run{{"planner", toString(k)}, {"scenario", s.name}, {"set", set}};
                            for (const auto& [name, v] : metricFields(m)) run["metrics"][name] = v;
                            run["metrics"]["success"] = m.success;
                            j["runs"].push_back(run);
                            if (!*json) {
                              std::printf("%-26s %-9s %4d %4d %7.2f %6.3f %6.1f %6d %5d %6.1f %7.2f %5d\n",
                                          s.name.c_str(), toString(k), m.success, m.collisions, m.path_length_m,
                                          m.path_ratio, m.personal_time_s + m.intimate_time_s, m.correct_side_passes,
                                          m.passes, m.weighted_discomfort, m.plan_ms_mean, m.replans);
                            }
                          }
                        }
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
                              std::printf("%s: social discomfort %.1f vs reactive %.1f: %.0f %% lower\n", set,
                                          totals["social"][set], prr, 100.0 * (1.0 - totals["social"][set] / prr));
                          }
                        }
                        return 0;
                      };
                    });
