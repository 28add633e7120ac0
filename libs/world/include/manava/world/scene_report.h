// Reports of a Scene: the JSON of `manava scene show --json` (stable keys, docs/scene-format.md)
// and the one-screen text summary of `manava scene check`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "manava/world/scene.h"

namespace manava::world {

/// {"name", "workspace": {min, max, cell, dims, cells}, "entities": [{id, kind, shape, pose: {xyz, rpy},
///  aabb: {min, max}, ...}], "agents": [{id, kind, model, dof, posture, frames: {eye, <arm>_shoulder, <arm>_hand,
///  base}}]}
/// Lengths in metres, angles in degrees.
nlohmann::json sceneToJson(const Scene& scene);

/// Human-readable summary: entity counts, agents with DoF, workspace cells.
std::string sceneSummary(const Scene& scene);

}  // namespace manava::world
