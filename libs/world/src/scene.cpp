// Scene bookkeeping: entities, agents, bodies and revisions.
#include "manava/world/scene.h"

#include <cmath>
#include <stdexcept>

namespace manava::world {

const char* entityKindName(EntityKind k) {
  switch (k) {
    case EntityKind::Object: return "object";
    case EntityKind::Furniture: return "furniture";
    case EntityKind::Agent: return "agent";
  }
  return "?";
}

std::array<int, 3> Workspace::dims() const {
  std::array<int, 3> d{};
  for (int i = 0; i < 3; ++i) d[i] = std::max(1, static_cast<int>(std::ceil((max[i] - min[i]) / cell - 1e-9)));
  return d;
}

std::size_t Workspace::cellCount() const {
  const auto d = dims();
  return static_cast<std::size_t>(d[0]) * static_cast<std::size_t>(d[1]) * static_cast<std::size_t>(d[2]);
}

// Every member but the body index, which holds pointers into entities_ and is rebuilt (a new
// member of Scene belongs here too; scene_copy_test compares a copy field by field).
Scene::Scene(const Scene& o)
    : name(o.name),
      source(o.source),
      workspace(o.workspace),
      entities_(o.entities_),
      agents_(o.agents_),
      revisions_(o.revisions_) {
  rebuildBodyIndex();
}

Scene& Scene::operator=(const Scene& o) {
  if (this != &o) *this = Scene(o);
  return *this;
}

std::optional<EntityId> Scene::findEntity(const std::string& n) const {
  for (std::size_t i = 0; i < entities_.size(); ++i)
    if (entities_[i].name == n) return EntityId(static_cast<EntityId::value_type>(i));
  return std::nullopt;
}

std::optional<AgentId> Scene::findAgent(const std::string& n) const {
  for (std::size_t i = 0; i < agents_.size(); ++i)
    if (agents_[i].name == n) return AgentId(static_cast<AgentId::value_type>(i));
  return std::nullopt;
}

EntityId Scene::addEntity(Entity e) {
  if (findEntity(e.name)) throw std::invalid_argument("duplicate entity name '" + e.name + "'");
  const EntityId id(static_cast<EntityId::value_type>(entities_.size()));
  entities_.push_back(std::move(e));
  revisions_.push_back(0);
  rebuildBodyIndex();
  return id;
}

AgentId Scene::addAgent(Agent a, SourceLocation where) {
  if (!a.model) throw std::invalid_argument("agent '" + a.name + "' has no model");
  if (a.q.size() != a.model->kinematics.dof()) a.q = a.model->kinematics.neutral();
  const AgentId aid(static_cast<AgentId::value_type>(agents_.size()));
  Entity body;
  body.name = a.name;
  body.kind = EntityKind::Agent;
  body.X_WE = a.X_WB;
  body.agent = aid;
  body.where = std::move(where);
  if (findEntity(body.name)) throw std::invalid_argument("duplicate entity name '" + body.name + "'");
  a.entity = EntityId(static_cast<EntityId::value_type>(entities_.size()));
  forwardKinematics(a.model->kinematics, a.X_WB, a.q, a.X_WL);
  agents_.push_back(std::move(a));
  entities_.push_back(std::move(body));
  revisions_.push_back(0);
  rebuildBodyIndex();
  return aid;
}

void Scene::setEntityPose(EntityId id, const Pose& X_WE) {
  Entity& e = entities_.at(id.value());
  if (e.kind == EntityKind::Agent) {
    setAgentBase(e.agent, X_WE);
    return;
  }
  e.X_WE = X_WE;
  ++revisions_[id.value()];
  refreshBodies(id);
}

void Scene::setAgentBase(AgentId id, const Pose& X_WB) {
  Agent& a = agents_.at(id.value());
  a.X_WB = X_WB;
  entities_[a.entity.value()].X_WE = X_WB;
  forwardKinematics(a.model->kinematics, a.X_WB, a.q, a.X_WL);
  ++revisions_[a.entity.value()];
  refreshBodies(a.entity);
}

void Scene::setAgentJoints(AgentId id, const Eigen::VectorXd& q) {
  Agent& a = agents_.at(id.value());
  if (q.size() != a.model->kinematics.dof()) throw std::invalid_argument("configuration size mismatch for " + a.name);
  a.q = q;
  forwardKinematics(a.model->kinematics, a.X_WB, a.q, a.X_WL);
  ++revisions_[a.entity.value()];
  refreshBodies(a.entity);
}

bool Scene::setAgentJoint(AgentId id, const std::string& joint, double value) {
  const Agent& a = agents_.at(id.value());
  const int j = a.model->kinematics.jointIndex(joint);
  if (j < 0 || a.model->kinematics.joints[j].q_index < 0) return false;
  Eigen::VectorXd q = a.q;
  q[a.model->kinematics.joints[j].q_index] = value;
  setAgentJoints(id, q);
  return true;
}

std::vector<EntityId> Scene::changedSince(const std::vector<std::uint64_t>& snapshot) const {
  std::vector<EntityId> out;
  for (std::size_t i = 0; i < revisions_.size(); ++i) {
    if (i >= snapshot.size() || snapshot[i] != revisions_[i]) out.emplace_back(static_cast<EntityId::value_type>(i));
  }
  return out;
}

Aabb Scene::entityAabb(EntityId id) const {
  Aabb box;
  const auto [first, count] = bodyRange(id);
  for (std::size_t i = first; i < first + count; ++i) box.extend(shapeAabb(*bodies_[i].shape, bodies_[i].X_WG));
  return box;
}

void Scene::refreshBodies(EntityId id) {
  const Entity& e = entities_[id.value()];
  const auto [first, count] = body_ranges_[id.value()];
  if (e.kind != EntityKind::Agent) {
    bodies_[first].X_WG = e.X_WE;
    return;
  }
  const Agent& a = agents_[e.agent.value()];
  for (std::size_t i = first; i < first + count; ++i) {
    Body& b = bodies_[i];
    b.X_WG = a.X_WL[b.link] * a.model->kinematics.links[b.link].geometry[b.geom].X_LG;
  }
}

void Scene::rebuildBodyIndex() {
  bodies_.clear();
  body_ranges_.assign(entities_.size(), {0, 0});
  for (std::size_t i = 0; i < entities_.size(); ++i) {
    const EntityId id(static_cast<EntityId::value_type>(i));
    const Entity& e = entities_[i];
    const std::size_t first = bodies_.size();
    if (e.kind != EntityKind::Agent) {
      bodies_.push_back(Body{id, -1, -1, &e.shape, e.X_WE});
    } else {
      const Agent& a = agents_[e.agent.value()];
      const auto& links = a.model->kinematics.links;
      for (std::size_t l = 0; l < links.size(); ++l)
        for (std::size_t g = 0; g < links[l].geometry.size(); ++g)
          bodies_.push_back(Body{id, static_cast<int>(l), static_cast<int>(g), &links[l].geometry[g].shape,
                                 a.X_WL[l] * links[l].geometry[g].X_LG});
    }
    body_ranges_[i] = {first, bodies_.size() - first};
  }
}

}  // namespace manava::world
