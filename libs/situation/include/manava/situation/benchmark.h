// `manava bench situation`: the 3-agent, 20-object benchmark stream, facts + incremental
// perspective per frame, against the same stream recomputed from scratch each frame (a fresh
// PerspectiveEngine and every detector) in the same run.
#pragma once

#include <nlohmann/json.hpp>

namespace manava::situation {

struct SituationBenchRequest {
  double seconds = 30.0;
  double hz = 20.0;  ///< Overworld's rate
  unsigned seed = 1;
  bool reference = true;  ///< also run the from-scratch reference
};

/// JSON: frames; incremental / reference per-frame wall time {p50_ms, p95_ms, mean_ms, max_ms, fps},
/// the same for the thread's CPU time (incremental_cpu / reference_cpu: one dedicated core, what
/// matters on a shared machine) and the perspective share; incremental_facts(_cpu) and
/// situation_share(_cpu): the situation side of a frame (detectors, beliefs) and its fraction; ratio and cpu_ratio
/// (reference mean / incremental mean); same_facts (final fact sets equal); facts, changes, events.
nlohmann::json runSituationBenchmark(const SituationBenchRequest& req = {});

}  // namespace manava::situation
