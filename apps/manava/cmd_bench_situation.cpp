// `manava bench situation [--json] [--seconds S] [--hz F] [--no-reference]`: facts + incremental
// perspective over the 3-agent, 20-object stream vs recomputing each frame from scratch.
#include <cstdio>

#include "bench_registry.h"
#include "manava/situation/benchmark.h"

MANAVA_BENCH_TARGET("situation", "Facts over a 30 s stream of 3 people and 20 objects vs recompute-from-scratch",
                    [](CLI::App& sub) -> manava::cli::Runner {
                      auto json = std::make_shared<bool>(false);
                      auto req = std::make_shared<manava::situation::SituationBenchRequest>();
                      auto no_ref = std::make_shared<bool>(false);
                      sub.add_flag("--json", *json, "print JSON (incremental/reference p50_ms, p95_ms, fps, ratio)");
                      sub.add_option("--seconds", req->seconds, "stream length (s)")->check(CLI::Range(1.0, 600.0));
                      sub.add_option("--hz", req->hz, "frames per second of the stream")->check(CLI::Range(1.0, 100.0));
                      sub.add_flag("--no-reference", *no_ref, "skip the from-scratch reference run");
                      return [=] {
                        req->reference = !*no_ref;
                        const nlohmann::json j = manava::situation::runSituationBenchmark(*req);
                        if (*json) {
                          std::printf("%s\n", j.dump(2).c_str());
                          return 0;
                        }
                        auto row = [&](const char* name, const nlohmann::json& r) {
                          std::printf("%-22s p50 %7.2f ms  p95 %7.2f ms  mean %7.2f ms  %7.1f frames/s\n", name,
                                      r["p50_ms"].get<double>(), r["p95_ms"].get<double>(), r["mean_ms"].get<double>(),
                                      r["fps"].get<double>());
                        };
                        std::printf("%s: %zu frames (%.0f s at %.0f Hz), %zu facts at the end\n",
                                    j["scene"].get<std::string>().c_str(), j["frames"].get<std::size_t>(),
                                    j["seconds"].get<double>(), j["hz"].get<double>(), j["facts"].get<std::size_t>());
                        row("incremental", j["incremental"]);
                        row("  of it perspective", j["incremental_perspective"]);
                        row("incremental, CPU", j["incremental_cpu"]);
                        if (j.contains("reference")) {
                          row("from scratch", j["reference"]);
                          row("from scratch, CPU", j["reference_cpu"]);
                          std::printf("ratio %.1fx (CPU %.1fx), same facts: %s\n", j["ratio"].get<double>(),
                                      j["cpu_ratio"].get<double>(), j["same_facts"].get<bool>() ? "yes" : "NO");
                        }
                        return 0;
                      };
                    });
