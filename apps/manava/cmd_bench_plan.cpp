// `manava bench plan [--json] [--seeds N] [--reference-seeds N]`: the manipulation planner's
// benchmark (runner in libs/manipulation/src/benchmark.cpp).
#include <cstdio>

#include "bench_registry.h"
#include "manava/manipulation/benchmark.h"

MANAVA_BENCH_TARGET(
    "plan", "Manipulation planner: six tasks x bundled scenes x seeds x robots, staged vs unstaged reference",
    [](CLI::App& sub) -> manava::cli::Runner {
      auto json = std::make_shared<bool>(false);
      auto opt = std::make_shared<manava::manipulation::PlanBenchmarkOptions>();
      sub.add_flag("--json", *json, "print JSON (runs[], success_rate, median_ms, p95_ms, stages[], reference)");
      sub.add_option("--seeds", opt->seeds, "seeds per task and scene")->capture_default_str();
      sub.add_option("--reference-seeds", opt->reference_seeds, "seeds also planned in the reference order")
          ->capture_default_str();
      return [=] {
        const nlohmann::json j = manava::manipulation::runPlanBenchmark(*opt);
        if (*json) {
          std::printf("%s\n", j.dump(2).c_str());
          return 0;
        }
        std::printf("%d plans, success %.0f %%, median %.0f ms, p95 %.0f ms, max %.0f ms\n", j["plans"].get<int>(),
                    100 * j["success_rate"].get<double>(), j["median_ms"].get<double>(), j["p95_ms"].get<double>(),
                    j["max_ms"].get<double>());
        const auto& r = j["reference"];
        std::printf(
            "reference (motion before cheap filters): %d paired plans, verdicts agree %d, %.1fx the staged time\n",
            r["plans"].get<int>(), r["verdicts_agree"].get<int>(), r["ratio"].get<double>());
        std::printf("%-14s %10s %10s %10s\n", "stage", "in", "out", "ms");
        for (const auto& s : j["stages"])
          std::printf("%-14s %10lld %10lld %10.0f\n", s["name"].get<std::string>().c_str(), s["in"].get<long long>(),
                      s["out"].get<long long>(), s["ms"].get<double>());
        return 0;
      };
    });
