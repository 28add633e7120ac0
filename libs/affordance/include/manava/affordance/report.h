// JSON of the affordance layer (keys documented in docs/affordance.md): task candidates as
// `manava affordances --task` prints them and the object property database as `manava grasps`.
#pragma once

#include <nlohmann/json.hpp>

#include "manava/affordance/object_database.h"
#include "manava/affordance/tasks.h"

namespace manava::affordance {

/// {task, performer, target, object, status, efforts{performer{see, reach}, target{see, reach}},
/// count, candidates[]{xyz, weight, support}, reduction[]{constraint, cells}, failures[]}.
/// `max_candidates` > 0 truncates candidates[] (count stays the full size).
nlohmann::json taskJson(const TaskResult& r, const perspective::PerspectiveEngine& engine,
                        std::size_t max_candidates = 0);

/// {object, hand, cache, build_ms, shape{hash, com, bounds, longest_side}, grasps[]{type, xyz,
/// quat, approach, closing, opening, depth, antipodality, com_distance, quality}, placements[]
/// {normal, stability, area, xyz, quat}, yaws_deg[]}.
nlohmann::json propertiesJson(const ObjectProperties& p, const std::string& object);

}  // namespace manava::affordance
