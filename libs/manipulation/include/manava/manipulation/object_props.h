// What the planner takes from the affordance layer's object property database (thesis §7.4,
// Eq. 7.3; libs/affordance object_database.h): the robot hand's ranked grasps, the human hand's
// grasps with the simultaneous compatible grasps of Eq. 7.5, and the stable placements with their
// yaw variations. The planner keeps no grasp or placement code of its own.
//
// Grasp frame G (affordance convention): x is the approach (palm towards the object), y the
// closing axis. The robot's tool pose for a grasp is affordance::handLinkPose.
#pragma once

#include <string>
#include <vector>

#include "manava/affordance/object_database.h"
#include "manava/core/math.h"
#include "manava/world/shape.h"

namespace manava::manipulation {

struct ObjectProps {
  affordance::HandModel robot_hand, human_hand;
  std::vector<affordance::Grasp> robot_grasps;          ///< best quality first (the database's order)
  std::vector<Pose> X_OT;                               ///< robot tool (hand link) pose per grasp, object frame
  std::vector<affordance::Grasp> human_grasps;          ///< filled when `with_human`
  std::vector<std::vector<int>> compatible;             ///< per robot grasp: compatible human grasps (Eq. 7.5)
  std::vector<affordance::StablePlacement> placements;  ///< most stable first
  std::vector<double> yaws;                             ///< yaw variations per placement (rad)
  double longest_side = 0.0;
};

/// The object's properties for the robot hand `robot_hand` ("pr2", "jido"); with `with_human`
/// also the human hand's grasps and Eq. 7.5 against them (modes holding `weight_kg`). Served by
/// objectDatabase() (computed once per shape and hand, cached on disk).
/// @throws InputError for a hand the affordance layer does not know.
ObjectProps objectProps(const world::Shape& shape, const std::string& robot_hand, bool with_human, double weight_kg,
                        const std::string& label);

/// The process-wide object property database: cache in affordance::defaultCacheDir(), hand
/// models from the bundled data. Access is serialised.
affordance::ObjectDatabase& objectDatabase();

/// Approach direction of grasp frame X (its x axis).
inline Vec3 approachAxis(const Pose& X) { return X.linear().col(0); }

/// Index of the placement whose facet points down under rotation R_WO (the current resting facet).
int restingFacet(const std::vector<affordance::StablePlacement>& placements, const Mat3& R_WO);

}  // namespace manava::manipulation
