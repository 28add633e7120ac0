// Benchmark runner of the perspective engine (used by bench/perspective_bench.cpp and
// `manava bench perspective`): optimised against the in-library naive reference, same run.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

namespace manava::perspective {

struct PerspectiveBenchRequest {
  std::filesystem::path scene;  ///< empty: the default scene
  int repeats = 5;              ///< best-of for each timing
  bool scaling = true;          ///< cell 10/5/2.5 cm x agents 1/3/8 table
};

/// Keys: grid_ms, maps_ms, object_moved_ms, naive_maps_ms, ratio (naive / optimised maps),
/// cells, states, scaling[] {cell, agents, grid_ms, maps_ms}. Times are best-of-repeats, one core.
nlohmann::json runPerspectiveBenchmark(const PerspectiveBenchRequest& req);

}  // namespace manava::perspective
