// Helpers shared by the human builder and the robot loader: arm chains and their stretched reach.
#pragma once

#include <optional>
#include <vector>

#include "manava/world/agent_model.h"

namespace manava::world::detail {

/// Movable joints on the path from `ancestor` down to `link`, top first; nullopt when `ancestor`
/// is not above (or equal to) `link`.
std::optional<std::vector<int>> movableJointsBetween(const KinematicModel& model, int ancestor, int link);

/// Largest shoulder->hand distance over the arm's joints within their limits (other joints at
/// neutral). Coordinate search from the neutral pose and a few seeded starts; for serial arms the
/// maximum is the fully stretched arm, which the search finds exactly when the stretch lies
/// inside the limits. Only the shoulder->hand chain is evaluated, and the search stops after a
/// fixed amount of work (a million joint transforms), so a URDF arm of thousands of links
/// loads in bounded time with the best stretch found by then.
double stretchedReach(const KinematicModel& model, const Arm& arm);

}  // namespace manava::world::detail
