// The world model: entities (objects, furniture, agents), their poses and shapes, the workspace
// box, and the rigid bodies that collision checking and ray casting see.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/error.h"
#include "manava/core/ids.h"
#include "manava/core/math.h"
#include "manava/world/agent_model.h"
#include "manava/world/shape.h"

namespace manava::world {

enum class EntityKind { Object, Furniture, Agent };
const char* entityKindName(EntityKind k);

/// Physical and semantic hints. Support/container hints are optional: absent means "detect it".
struct EntityProperties {
  double weight_kg = 0.0;
  bool graspable = false;
  std::optional<bool> is_support;
  std::optional<bool> is_container;
};

struct Entity {
  std::string name;
  EntityKind kind = EntityKind::Object;
  Shape shape = Box{};  ///< the object's shape (unused for agents: their bodies are links)
  Pose X_WE = Pose::Identity();
  EntityProperties props;
  AgentId agent;         ///< valid for agents only
  SourceLocation where;  ///< where it was declared, for messages
};

/// Per-agent effort caps as written in the scene; the perspective layer parses the names.
struct EffortCaps {
  std::string see;
  std::string reach;
  SourceLocation where;
};

struct Agent {
  std::string name;
  EntityId entity;
  std::shared_ptr<const AgentModel> model;
  Pose X_WB = Pose::Identity();  ///< base (root link) pose; for humans on the floor under the pelvis
  Eigen::VectorXd q;             ///< joint configuration, size model->kinematics.dof()
  std::string posture;           ///< "sitting", "standing", … or empty
  double height = 0.0;           ///< stature for humans (m), 0 for robots
  EffortCaps max_effort;
  std::vector<Pose> X_WL;  ///< world pose of every link (kept current by Scene)

  bool isHuman() const { return model && model->semantics.kind == AgentKind::Human; }
};

/// A rigid piece of geometry in the world: an object's shape or one geometry of an agent link.
struct Body {
  EntityId entity;
  int link = -1;                 ///< link index for agents, -1 for objects
  int geom = -1;                 ///< geometry index within the link, -1 for objects
  const Shape* shape = nullptr;  ///< points into the Entity or the AgentModel (stable)
  Pose X_WG = Pose::Identity();
};

/// Axis-aligned box of the world that grids discretise, with its cell size (m).
struct Workspace {
  Vec3 min = Vec3(-1.5, -1.5, 0.0);
  Vec3 max = Vec3(1.5, 1.5, 2.5);
  double cell = 0.05;
  std::array<int, 3> dims() const;
  std::size_t cellCount() const;
};

/// The scene. Entities are never removed, so EntityId/AgentId stay valid for the scene's life.
/// Every mutation bumps the entity's revision, which incremental reasoners compare against.
/// Copies are independent scenes: a copy's bodies point into the copy's own entities (the copy
/// rebuilds its body index); moves keep the addresses (vector buffers move).
class Scene {
 public:
  Scene() = default;
  Scene(const Scene& other);
  Scene& operator=(const Scene& other);
  Scene(Scene&&) noexcept = default;
  Scene& operator=(Scene&&) noexcept = default;
  ~Scene() = default;

  std::string name;
  std::filesystem::path source;  ///< file it was loaded from (may be empty)
  Workspace workspace;

  const std::vector<Entity>& entities() const { return entities_; }
  const std::vector<Agent>& agents() const { return agents_; }
  const Entity& entity(EntityId id) const { return entities_.at(id.value()); }
  const Agent& agent(AgentId id) const { return agents_.at(id.value()); }
  const Agent& agentOf(EntityId id) const { return agents_.at(entity(id).agent.value()); }

  std::optional<EntityId> findEntity(const std::string& name) const;
  std::optional<AgentId> findAgent(const std::string& name) const;

  /// Adds an object or furniture entity. @throws std::invalid_argument on a duplicate name.
  EntityId addEntity(Entity e);
  /// Adds an agent (with its own Agent-kind entity) and computes its link poses.
  AgentId addAgent(Agent a, SourceLocation where = {});

  void setEntityPose(EntityId id, const Pose& X_WE);
  void setAgentBase(AgentId id, const Pose& X_WB);
  void setAgentJoints(AgentId id, const Eigen::VectorXd& q);
  /// Sets one named joint; @returns false if the agent has no such movable joint.
  bool setAgentJoint(AgentId id, const std::string& joint, double value);

  /// Every body, grouped by entity in entity order.
  const std::vector<Body>& bodies() const { return bodies_; }
  /// The bodies of one entity: indices [first, first + count) into bodies().
  std::pair<std::size_t, std::size_t> bodyRange(EntityId id) const { return body_ranges_.at(id.value()); }
  /// World bounds of an entity (all its bodies).
  Aabb entityAabb(EntityId id) const;

  std::uint64_t revision(EntityId id) const { return revisions_.at(id.value()); }
  /// Every entity's revision now: a snapshot to compare against later with changedSince().
  const std::vector<std::uint64_t>& revisions() const { return revisions_; }
  /// Entities changed (or added) since `snapshot` was taken from this scene, in id order: the
  /// change set incremental reasoners recompute.
  std::vector<EntityId> changedSince(const std::vector<std::uint64_t>& snapshot) const;

 private:
  void refreshBodies(EntityId id);
  void rebuildBodyIndex();

  std::vector<Entity> entities_;
  std::vector<Agent> agents_;
  std::vector<Body> bodies_;
  std::vector<std::pair<std::size_t, std::size_t>> body_ranges_;
  std::vector<std::uint64_t> revisions_;
};

}  // namespace manava::world
