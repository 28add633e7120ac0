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
  /// Accuracy against the exact reference on every bundled scene plus this many seeded random
  /// scenes (0: bundled scenes only; -1: no accuracy section).
  int accuracy_random_scenes = 50;
};

/// Keys: grid_ms, maps_ms, object_moved_ms, naive_maps_ms, ratio (naive / optimised maps),
/// cold_ms (a fresh engine's first computation, stencils included), cold_total_ms (with the grid),
/// cells, states, scaling[] {cell, agents, grid_ms, maps_ms}, accuracy {scenes[] per agent and
/// ability, random {...}}. Times are best-of-repeats, one core.
nlohmann::json runPerspectiveBenchmark(const PerspectiveBenchRequest& req);

}  // namespace manava::perspective
