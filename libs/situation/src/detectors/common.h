// Helpers shared by the built-in detectors.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "manava/situation/detector.h"
#include "manava/situation/scene_geometry.h"

namespace manava::situation::detail {

inline EntityId entityId(std::size_t i) { return EntityId(static_cast<EntityId::value_type>(i)); }
inline AgentId agentId(std::size_t i) { return AgentId(static_cast<AgentId::value_type>(i)); }
inline bool isAgent(const world::Scene& s, EntityId e) { return s.entity(e).kind == world::EntityKind::Agent; }
/// "right_hand" / "left_hand" for arm i of an agent.
inline std::string handPart(const world::Agent& a, int arm) { return a.model->semantics.arms.at(arm).side + "_hand"; }
/// xy overlap of two boxes (z ignored): does b lie in a's vertical column?
inline bool columnOverlap(const Aabb& a, const Aabb& b) {
  return a.min.x() <= b.max.x() && b.min.x() <= a.max.x() && a.min.y() <= b.max.y() && b.min.y() <= a.max.y();
}
inline Aabb grown(Aabb b, double d) {
  b.min.array() -= d;
  b.max.array() += d;
  return b;
}
/// Does any changed entity (before or after its move) satisfy `touches(box)`?
template <class F>
bool anyChangedTouches(const FrameContext& c, F&& touches) {
  for (std::size_t i = 0; i < c.changed.size(); ++i)
    if (c.changed[i] && (touches(c.geometry.hull(entityId(i)).box) || touches(c.geometry.previousBox(entityId(i)))))
      return true;
  return false;
}

std::unique_ptr<Detector> makeObjectStates();
std::unique_ptr<Detector> makeSpatialRelations();
std::unique_ptr<Detector> makeMotion();
std::unique_ptr<Detector> makePosture();
std::unique_ptr<Detector> makeHands();
std::unique_ptr<Detector> makeProxemics();
std::unique_ptr<Detector> makeAttention();
std::unique_ptr<Detector> makeAbilities();

}  // namespace manava::situation::detail
