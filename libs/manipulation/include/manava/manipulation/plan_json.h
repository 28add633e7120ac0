// JSON of a plan (keys in docs/manipulation.md): status, human_effort, arm, grasp, place, support,
// robot_configs, trajectories, visibility, stages, failure.
#pragma once

#include <nlohmann/json.hpp>

#include "manava/manipulation/planner.h"

namespace manava::manipulation {

nlohmann::json planJson(const Plan& plan, const PlanRequest& req, const world::Scene& scene,
                        const perspective::EffortHierarchy& h);
/// One line: "give bottle: ok in 84 ms (Head / Arm_Torso), right arm, ..." or the failure.
std::string planSummary(const Plan& plan, const PlanRequest& req, const world::Scene& scene,
                        const perspective::EffortHierarchy& h);

}  // namespace manava::manipulation
