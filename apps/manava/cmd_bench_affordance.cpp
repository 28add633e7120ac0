// `manava bench affordance [--json]`: the affordance benchmark (runner in libs/affordance).
#include <cstdio>

#include "bench_registry.h"
#include "manava/affordance/benchmark.h"

MANAVA_BENCH_TARGET(
    "affordance", "six agent-agent tasks x every ordered agent pair vs the scalar reference; grasp database times",
    [](CLI::App& sub) -> manava::cli::Runner {
      auto json = std::make_shared<bool>(false);
      auto repeats = std::make_shared<int>(5);
      auto scene = std::make_shared<std::string>();
      auto no_grasps = std::make_shared<bool>(false);
      sub.add_flag("--json", *json, "print JSON (tasks_ms, scalar_ms, ratio, least_effort_ms, grasps[] …)");
      sub.add_option("--repeats", *repeats, "best-of repeats per timing");
      sub.add_option("--scene", *scene, "scene file (default: the default scene)");
      sub.add_flag("--no-grasps", *no_grasps, "skip the grasp database timings");
      return [=] {
        manava::affordance::AffordanceBenchRequest req;
        req.scene = *scene;
        req.repeats = *repeats;
        req.grasps = !*no_grasps;
        const nlohmann::json j = manava::affordance::runAffordanceBenchmark(req);
        if (*json) {
          std::printf("%s\n", j.dump(2).c_str());
          return 0;
        }
        std::printf("scene %s, %zu cells, %zu ordered pairs x %zu tasks\n", j["scene"].get<std::string>().c_str(),
                    j["cells"].get<std::size_t>(), j["pairs"].get<std::size_t>(), j["tasks"].get<std::size_t>());
        std::printf(
            "grown maps (once)  %8.3f ms\nall tasks, bitset  %8.3f ms\nall tasks, scalar  %8.3f ms\n"
            "ratio              %8.1f x\nleast-effort loop  %8.3f ms\ncounts equal       %s\n",
            j["prepare_ms"].get<double>(), j["tasks_ms"].get<double>(), j["scalar_ms"].get<double>(),
            j["ratio"].get<double>(), j["least_effort_ms"].get<double>(), j["counts_equal"].get<bool>() ? "yes" : "NO");
        for (const auto& g : j["grasps"])
          std::printf("grasps %-8s %-6s %4zu grasps %3zu placements  cold %8.1f ms  warm %6.2f ms\n",
                      g["object"].get<std::string>().c_str(), g["hand"].get<std::string>().c_str(),
                      g["grasps"].get<std::size_t>(), g["placements"].get<std::size_t>(), g["cold_ms"].get<double>(),
                      g["warm_ms"].get<double>());
        return 0;
      };
    });
