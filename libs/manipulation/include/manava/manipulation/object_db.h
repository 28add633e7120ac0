// The object property database of thesis §7.4 (Eq. 7.3) as needed by the planner: grasps for a
// robot gripper and for the human hand, simultaneous compatible grasps (Eq. 7.5), stable
// placements on a plane and orientations in space.
//
// This is the planner's own adapter until the affordance layer (issue 12) provides the database:
// grasps are sampled analytically on the object's primitive (cylinder side and top, box faces;
// meshes use their bounding box), placements come from the convex hull's facets. The object frame
// follows the original code: X is the front, Z the top.
#pragma once

#include <vector>

#include "manava/core/math.h"
#include "manava/manipulation/params.h"
#include "manava/world/shape.h"

namespace manava::manipulation {

/// A grasp: the grasp frame G in the object frame (z approach into the object, y closing).
struct Grasp {
  int id = 0;
  Pose X_OG = Pose::Identity();
  double width = 0.0;     ///< object width between the fingers (m)
  double standoff = 0.0;  ///< object half-extent along the approach (m): palm stays behind it
  double quality = 0.0;   ///< higher is better: closeness of the grasp point to the centre of mass
};

/// A stable placement on a horizontal plane (§7.4.3): the object rotation that puts hull facet
/// `facet` down, with the centre of mass projecting strictly inside it.
struct StablePlacement {
  int facet = 0;
  Mat3 R_WO = Mat3::Identity();  ///< object rotation with the facet down (before any yaw)
  double drop = 0.0;             ///< height of the object origin above the plane
  double stability = 0.0;        ///< distance of the COM projection to the facet's nearest edge (m)
  Vec3 normal_O = Vec3::Zero();  ///< outward facet normal in the object frame
  std::vector<Vec2> footprint;   ///< facet polygon in the plane, relative to the origin's projection
};

/// An oriented box (the swept volume of a hand at a grasp, for Eq. 7.5).
struct Obb {
  Pose X = Pose::Identity();
  Vec3 half = Vec3::Zero();
};
/// Separating-axis test between two oriented boxes (touching counts as overlap).
bool obbOverlap(const Obb& a, const Obb& b);

struct ObjectProps {
  std::vector<Grasp> robot_grasps;  ///< best quality first
  std::vector<Grasp> human_grasps;
  std::vector<StablePlacement> placements;  ///< most stable first
  double longest_side = 0.0;
  Vec3 com_O = Vec3::Zero();
};

/// Grasps of a hand on a shape, best first, at most `max_grasps`.
std::vector<Grasp> sampleGrasps(const world::Shape& shape, const HandParams& hand, int max_grasps);
/// Stable placements from the convex hull's facets, most stable first, at most `max_facets`.
std::vector<StablePlacement> stablePlacements(const world::Shape& shape, int max_facets);
/// The volume a hand occupies at a grasp, in the object frame.
Obb handVolume(const Grasp& g, const HandParams& hand);
/// Eq. 7.5: the human grasps compatible with robot grasp `g` (no hand-hand overlap).
std::vector<int> compatibleHumanGrasps(const Grasp& g, const HandParams& robot_hand, const std::vector<Grasp>& human,
                                       const HandParams& human_hand);
/// Index of the placement whose facet points down in the rotation R_WO (the current resting facet).
int restingFacet(const std::vector<StablePlacement>& placements, const Mat3& R_WO);

ObjectProps buildObjectProps(const world::Shape& shape, const HandParams& robot_hand, const PlannerParams& params);

}  // namespace manava::manipulation
