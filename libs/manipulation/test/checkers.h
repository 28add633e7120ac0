// Independent checkers for plans: they use the world layer directly (scene copies, CollisionWorld,
// RayCaster, analytic ray-shape intersection), never the planner's stages or its work scene.
#pragma once

#include <optional>
#include <string>

#include "manava/manipulation/planner.h"

namespace manava::manipulation::check {

/// First collision found replaying every trajectory segment at `step` rad between samples: the
/// robot's arm links against the other entities (the held object excepted while holding), the
/// robot against itself, and the held object (carried at the grasp) against everything but the
/// robot; its initial support is allowed during "lift" and the place support during "place"
/// (contact at the very start / end). "" when free.
std::string trajectoryCollision(const world::Scene& scene, const PlanRequest& req, const Plan& plan, double step);

/// Fraction of the object seen from the target's eye, by a 64 x 64 pixel grid of rays over the
/// object's bounding sphere: pixels whose ray meets the object's exact shape (analytic) form the
/// ideal silhouette; of those, the visible ones first hit the object in the ray-cast scene (robot
/// posed at q_place for held objects, at its start for put-down tasks).
double visibleFraction(const world::Scene& scene, const PlanRequest& req, const Plan& plan, bool robot_posed);

/// Resting check on the support: lowest point of the object within [0, 2 cm] above the support's
/// top and the centre of mass over the convex footprint of the points within 3 mm of the bottom.
std::string stabilityProblem(const world::Scene& scene, const Plan& plan, EntityId object);

}  // namespace manava::manipulation::check
