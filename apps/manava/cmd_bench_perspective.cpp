// `manava bench perspective [--json]`: the perspective engine's benchmark (runner in libs/perspective).
#include <cstdio>

#include "bench_registry.h"
#include "cli_checks.h"
#include "manava/perspective/benchmark.h"

MANAVA_BENCH_TARGET(
    "perspective", "Mightability Maps on the default scene vs the exact reference, accuracy, scaling table",
    [](CLI::App& sub) -> manava::cli::Runner {
      auto json = std::make_shared<bool>(false);
      auto repeats = std::make_shared<int>(5);
      auto scene = std::make_shared<std::string>();
      auto no_scaling = std::make_shared<bool>(false);
      auto accuracy = std::make_shared<int>(50);
      sub.add_flag(
          "--json", *json,
          "print JSON (grid_ms, maps_ms, cold_ms, object_moved_ms, naive_maps_ms, ratio, accuracy, scaling[])");
      sub.add_option("--repeats", *repeats, "best-of repeats per timing")
          ->check(manava::cli::integerIn(1, 1000))
          ->capture_default_str();
      sub.add_option("--scene", *scene, "scene file (default: the default scene)");
      sub.add_flag("--no-scaling", *no_scaling, "skip the cell x agents scaling table");
      sub.add_option("--accuracy-scenes", *accuracy,
                     "random scenes of the accuracy section besides the bundled ones (-1: no accuracy section)");
      return [=] {
        const nlohmann::json j =
            manava::perspective::runPerspectiveBenchmark({*scene, *repeats, !*no_scaling, *accuracy});
        if (*json) {
          std::printf("%s\n", j.dump(2).c_str());
          return 0;
        }
        std::printf("scene %s, %zu cells, %zu states\n", j["scene"].get<std::string>().c_str(),
                    j["cells"].get<std::size_t>(), j["states"].get<std::size_t>());
        std::printf(
            "grid set-up      %8.2f ms\nall maps         %8.2f ms\none object moved %8.2f ms\nnaive maps       %8.2f "
            "ms\nratio            %8.1f x\n",
            j["grid_ms"].get<double>(), j["maps_ms"].get<double>(), j.value("object_moved_ms", 0.0),
            j["naive_maps_ms"].get<double>(), j["ratio"].get<double>());
        std::printf("cold (first)     %8.2f ms\n", j["cold_ms"].get<double>());
        if (j.contains("accuracy")) {
          const auto& a = j["accuracy"];
          std::printf("accuracy: %d verdict and %d least-effort mismatches, worst map agreement %.4f (within %.0f m)\n",
                      a["verdict_mismatches"].get<int>(), a["least_mismatches"].get<int>(),
                      a["min_map_agreement"].get<double>(), a["radius_m"].get<double>());
        }
        if (j.contains("scaling")) {
          std::printf("\n%6s %6s %9s %9s %9s\n", "cell", "agents", "cells", "grid_ms", "maps_ms");
          for (const auto& r : j["scaling"])
            std::printf("%6.3f %6d %9zu %9.2f %9.2f\n", r["cell"].get<double>(), r["agents"].get<int>(),
                        r["cells"].get<std::size_t>(), r["grid_ms"].get<double>(), r["maps_ms"].get<double>());
        }
        return 0;
      };
    });
