// Collision checking over a Scene (FCL): agent vs environment (any subset of its links, e.g. the
// upper torso), self-collision, object vs object. Queries may use hypothetical link poses, which
// is how the perspective layer tests virtual states without moving the agent in the scene.
#pragma once

#include <memory>
#include <vector>

#include "manava/core/ids.h"
#include "manava/core/math.h"

namespace manava::world {

class Scene;

/// What a query may ignore, FCL Request-style.
struct CollisionRequest {
  std::vector<EntityId> ignore;  ///< entities treated as absent (e.g. the chair a human sits on)
  bool all_contacts = false;     ///< false: stop at the first contact
};

/// Broad-phase (dynamic AABB tree) over every body; narrow phase by FCL primitives and meshes.
/// Touching counts as collision. Call updateEntity() after moving an entity in the scene.
class CollisionWorld {
 public:
  explicit CollisionWorld(const Scene& scene);
  ~CollisionWorld();
  CollisionWorld(CollisionWorld&&) noexcept;
  CollisionWorld& operator=(CollisionWorld&&) noexcept;
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  void updateEntity(const Scene& scene, EntityId id);

  /// Entities other than the agent itself that the given links of `agent` touch when its links are
  /// at X_WL (world pose of every link, as forwardKinematics gives). Empty `links` = all links.
  std::vector<EntityId> agentContacts(const Scene& scene, AgentId agent, const std::vector<Pose>& X_WL,
                                      const std::vector<int>& links = {}, const CollisionRequest& req = {}) const;
  bool agentCollides(const Scene& scene, AgentId agent, const std::vector<Pose>& X_WL,
                     const std::vector<int>& links = {}, const CollisionRequest& req = {}) const {
    return !agentContacts(scene, agent, X_WL, links, req).empty();
  }
  /// Agent at its current scene configuration vs the environment.
  std::vector<EntityId> agentContacts(const Scene& scene, AgentId agent, const CollisionRequest& req = {}) const;

  /// Self-collision between link pairs that neither share a joint nor touch in the model's
  /// reference postures (the allowed-collision matrix is computed once per model).
  bool selfCollides(const Scene& scene, AgentId agent, const std::vector<Pose>& X_WL) const;

  /// Whether two entities (at their scene poses) touch.
  bool entitiesCollide(EntityId a, EntityId b) const;
  /// Every touching pair of distinct entities, each pair once with a < b.
  std::vector<std::pair<EntityId, EntityId>> allContacts() const;
  /// Minimum distance between two entities (0 when touching).
  double distance(EntityId a, EntityId b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace manava::world
