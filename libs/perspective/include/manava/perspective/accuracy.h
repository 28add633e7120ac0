// Accuracy of the perspective engine against its exact reference (same scene, same states):
// object verdicts and least efforts compared item by item, place maps cell by cell within the
// view distance of the eye / shoulder. Used by the accuracy test and `manava bench perspective`.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "manava/perspective/perspective_params.h"
#include "manava/world/scene.h"

namespace manava::perspective {

/// Compares a full computation with the exact reference (ComputeRequest::naive) on `scene`.
/// JSON: {scene, cells, agents: [{id, see|reach: {verdicts, verdict_mismatches, least_mismatches,
/// map_agreement[level], map_iou[level], map_cells}}], verdict_mismatches, least_mismatches,
/// min_map_agreement, min_map_iou, fast_ms, reference_ms}. Map agreement = cells on which both
/// maps agree / cells whose centre lies within `radius` (3 m) of the agent's current eye (see) or
/// shoulders (reach); IoU = |fast ∩ ref| / |fast ∪ ref| over the same cells.
nlohmann::json perspectiveAccuracy(const world::Scene& scene, const PerspectiveParams& params = {},
                                   double radius = 3.0);

/// A seeded random scene for accuracy and incremental tests: a table (sometimes two), boxes,
/// objects nested in boxes, touching and stacked objects, 1–3 agents (seated or standing humans,
/// the PR2). `cell` is the workspace cell (m).
std::string randomPerspectiveScene(std::uint64_t seed, double cell = 0.05);

}  // namespace manava::perspective
