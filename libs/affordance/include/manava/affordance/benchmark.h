// Benchmark runner of the affordance layer (bench/affordance_bench.cpp, `manava bench affordance`):
// the six agent–agent tasks for every ordered agent pair of a scene once the Mightability Maps
// exist, against a per-cell scalar reference in the same run; grasp database cold build and warm
// load per object and hand.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

namespace manava::affordance {

struct AffordanceBenchRequest {
  std::filesystem::path scene;    ///< empty: the default scene
  std::string object = "bottle";  ///< task object (maps grown / shrunk by its size); "" for none
  int repeats = 5;                ///< best-of for each timing
  bool grasps = true;             ///< also time the grasp database (cold build into a fresh temp dir, warm load)
};

/// Times are this thread's CPU milliseconds (best of repeats). Keys: scene, clock, cells, pairs, tasks, evaluations,
/// prepare_ms (grown maps), tasks_ms (all tasks at the agents' top steps, bit operations, no weighting), scalar_ms (the
/// same sets by a per-cell loop), ratio (scalar / bitset), least_effort_ms (the §5.3 loop with weighting and sorting
/// for every task and pair), counts_equal, grasps[]{object, hand, grasps, placements, cold_ms, warm_ms}.
nlohmann::json runAffordanceBenchmark(const AffordanceBenchRequest& req);

}  // namespace manava::affordance
