// The planner benchmark behind `manava bench plan`: every task on the bundled scenes for each
// robot, several seeds, the staged order against the unstaged reference (same checks, motion
// planning before the cheap filters) in the same run. Maps are computed once per scene, outside
// the timed plan (the world model keeps them up to date, spec ch07 §2.2).
#pragma once

#include <nlohmann/json.hpp>

namespace manava::manipulation {

struct PlanBenchmarkOptions {
  int seeds = 10;
  int reference_seeds = 1;  ///< seeds also run in the reference order (it is slow by design)
  double deadline_ms = 10000;
};

nlohmann::json runPlanBenchmark(const PlanBenchmarkOptions& opt);

}  // namespace manava::manipulation
