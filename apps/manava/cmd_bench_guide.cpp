// `manava bench guide [--json] [--seeds N] [--real]`: the guide against the wait-and-move and
// follow-the-person baselines over every guided-person behaviour × seeds (stochastic variants).
#include <cstdio>

#include "bench_registry.h"
#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/guide/guide_run.h"
#include "progress_bar.h"

MANAVA_BENCH_TARGET(
    "guide", "social guide vs wait-and-move and follow-the-person: behaviours x seeds",
    [](CLI::App& sub) -> manava::cli::Runner {
      auto json = std::make_shared<bool>(false);
      auto seeds = std::make_shared<int>(5);
      auto real = std::make_shared<bool>(false);
      sub.add_flag("--json", *json, "print JSON runs[] and summary[]");
      sub.add_option("--seeds", *seeds, "seeds per behaviour (1..N)");
      sub.add_flag("--real", *real, "use the LAAS map of ../shared/data instead of the synthetic hall");
      return [json, seeds, real] {
        using namespace manava;
        if (*seeds < 1 || *seeds > 100) {
          throw InputError(InputIssue{{"command line", 0, 0}, "--seeds", "1..100", std::to_string(*seeds)});
        }
        auto base = *real ? guide::realMapScenario(sharedDataDir(), "follow") : guide::syntheticHallScenario("follow");
        if (!base)
          throw InputError(InputIssue{{"command line", 0, 0}, "--real", "../shared/data/maps/laas present", "absent"});
        std::vector<std::uint64_t> ss;
        for (int i = 1; i <= *seeds; ++i) ss.push_back(static_cast<std::uint64_t>(i));
        cli::ProgressBar bar("bench guide");
        const auto rows = guide::runSuite(*base, guide::behaviourNames(), ss, guide::defaultGuideParams(),
                                          navigation::defaultRuleSet(), bar.callback());
        bar.finish();
        const auto summary = guide::summarize(rows);
        if (*json) {
          std::printf("%s\n", guide::suiteJson(rows, summary).c_str());
        } else {
          std::printf("%s", guide::suiteMarkdown(summary).c_str());
        }
        return 0;
      };
    });
