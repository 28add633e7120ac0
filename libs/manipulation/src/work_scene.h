// The planner's private copy of the scene, with the collision world and ray caster over it, so
// that the object and the robot can be placed virtually (spec ch07 §2.0: "the planner virtually
// places the object and the robot") without touching the caller's scene.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "manava/core/math.h"
#include "manava/world/collision.h"
#include "manava/world/raycast.h"
#include "manava/world/scene.h"

namespace manava::manipulation {

/// Points on an object's surface with outward normals, in the object frame.
struct SurfaceSamples {
  std::vector<Vec3> p, n;
};
/// Area-weighted samples of a shape's tessellation (fixed generator seed: the same points every run).
SurfaceSamples sampleSurface(const world::Shape& shape, int count);

class WorkScene {
 public:
  WorkScene(const world::Scene& scene, AgentId robot, EntityId object);

  const world::Scene& scene() const { return scene_; }
  const world::CollisionWorld& collision() const { return cw_; }

  /// Moves the object (scene and collision world; the ray caster follows lazily).
  void placeObject(const Pose& X_WO);
  /// Poses the robot for ray casting only (collision queries take link poses directly).
  void poseRobot(const Eigen::VectorXd& q);

  /// Robot links `links` at link poses X_WL against everything but the robot and `ignore`;
  /// "" when free, else the first entity's name. Self-collision reports "itself".
  std::string robotContact(const std::vector<Pose>& X_WL, const std::vector<int>& links,
                           const std::vector<EntityId>& ignore, bool self_check) const;
  /// The object (at its current work pose) against every entity but the robot and `ignore`.
  std::string objectContact(const std::vector<EntityId>& ignore) const;

  /// Visible fraction of the object from `eye`: front-facing surface samples whose ray from the eye
  /// first meets the object, over all front-facing samples (the original code's visible / ideal
  /// pixels ratio, spec ch07 §2.6). The viewer's own body is transparent.
  double visibleFraction(const Vec3& eye, EntityId viewer, const SurfaceSamples& s);

 private:
  void syncRays();
  world::Scene scene_;
  world::CollisionWorld cw_;
  world::RayCaster rc_;
  AgentId robot_;
  EntityId robot_entity_, object_;
  bool object_dirty_ = false, robot_dirty_ = false;
  std::vector<Aabb> aabbs_;  ///< entity bounds at construction (everything but the object and robot stays put)
};

}  // namespace manava::manipulation
