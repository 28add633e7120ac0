// Geometry that object and agent states share: world convex hulls of objects and furniture,
// vertical sweeps (first entity met moving an object straight down or up), hand contacts.
#pragma once

#include <memory>
#include <vector>

#include "manava/core/math.h"
#include "manava/situation/situation_params.h"
#include "manava/world/raycast.h"
#include "manava/world/scene.h"

namespace manava::situation {

/// A convex hull in world coordinates: vertices and outward facet planes n·p <= d.
struct WorldHull {
  std::vector<Vec3> vertices;
  std::vector<Eigen::Vector4d> planes;  ///< (n, d), |n| = 1
  Aabb box;
  bool contains(const Vec3& p, double tol) const;
  /// The z-interval of the vertical line through (x, y) inside the hull; false when it misses.
  bool verticalSpan(double x, double y, double& z_lo, double& z_hi) const;
  /// Distance from p to the hull (0 inside; a lower bound near edges: the largest facet distance).
  double distance(const Vec3& p) const;
};

/// First entity met when an object moves straight down (or up), and the gap to it.
struct SweepHit {
  EntityId entity;  ///< invalid: nothing (down: the floor may still be below)
  double gap = 0.0;
};

class SceneGeometry {
 public:
  SceneGeometry(const world::Scene& scene, const SituationParams& params);
  ~SceneGeometry();

  /// Re-reads the hulls (and the ray caster) of the entities marked in `changed`.
  void update(const world::Scene& scene, const std::vector<char>& changed);

  /// Hull of an object or furniture entity (empty for agents).
  const WorldHull& hull(EntityId e) const { return hulls_.at(e.value()); }
  /// World bounds before the last update (for "did a mover pass near me" tests).
  const Aabb& previousBox(EntityId e) const { return previous_.at(e.value()); }
  /// Agents' bodies are ignored: a held object is not "on" the hand.
  SweepHit sweepDown(EntityId e) const;
  SweepHit sweepUp(EntityId e) const;
  /// Non-agent entities (and other agents' bodies) within contact distance of a hand link's box.
  std::vector<EntityId> handContacts(const world::Scene& scene, AgentId agent, int arm) const;
  /// Hand contacts of every agent's arms at the last update (what handContacts gives).
  const std::vector<EntityId>& contacts(AgentId agent, int arm) const { return contacts_.at(agent.value()).at(arm); }
  /// Points on the hand link's geometry (its box corners, edge midpoints and face centres).
  std::vector<Vec3> handPoints(const world::Scene& scene, AgentId agent, int arm) const;
  /// Distance from p to entity e's surface (exact for boxes, cylinders and spheres; hull for meshes).
  double distance(const world::Scene& scene, EntityId e, const Vec3& p) const;

 private:
  SweepHit sweep(EntityId e, double dir) const;
  void rebuild(const world::Scene& scene, EntityId e);
  void refreshContacts(const world::Scene& scene);
  std::vector<std::vector<std::vector<EntityId>>> contacts_;  ///< [agent][arm]
  const SituationParams& params_;
  std::vector<WorldHull> hulls_;
  std::vector<Aabb> previous_;
  std::vector<char> is_agent_;
  std::unique_ptr<world::RayCaster> rays_;
};

}  // namespace manava::situation
