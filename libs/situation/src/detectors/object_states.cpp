// Object states (§5.4.2, A22, ambiguity 23): lying on (first entity met moving straight down within
// on_gap), inside with its four subtypes (hull inclusion, then the vertical sweep relative to the
// container under test), in hand of (in contact with a hand and resting on nothing else),
// floating (none of these and off the floor).
#include <algorithm>

#include "common.h"

namespace manava::situation::detail {
namespace {

class ObjectStates final : public Detector {
 public:
  std::vector<std::string> predicates() const override { return {"isOn", "isIn", "isInHandOf", "isFloating"}; }

  void run(const FrameContext& c, FactWriter& out) override {
    const world::Scene& s = c.scene;
    for (std::size_t i = 0; i < s.entities().size(); ++i) {
      const EntityId o = entityId(i);
      if (isAgent(s, o) || !needsRefresh(c, o)) continue;
      refresh(c, o, out);
    }
  }

 private:
  /// The sweeps see only o's vertical column; contacts only agents that touch o's box.
  static bool needsRefresh(const FrameContext& c, EntityId o) {
    if (c.isChanged(o)) return true;
    const Aabb mine = c.geometry.hull(o).box;
    const Aabb near = grown(mine, c.params.agents.hand_contact_distance + 0.01);
    for (std::size_t i = 0; i < c.changed.size(); ++i) {
      if (!c.changed[i]) continue;
      const EntityId e = entityId(i);
      const Aabb now = c.geometry.hull(e).box, before = c.geometry.previousBox(e);
      if (isAgent(c.scene, e)) {
        if (now.overlaps(near) || before.overlaps(near)) return true;
      } else if (columnOverlap(now, mine) || columnOverlap(before, mine)) {
        return true;
      }
    }
    return false;
  }

  static void refresh(const FrameContext& c, EntityId o, FactWriter& out) {
    const world::Scene& s = c.scene;
    const auto& p = c.params.objects;
    const std::string& name = s.entity(o).name;
    const WorldHull& h = c.geometry.hull(o);
    const SweepHit down = c.geometry.sweepDown(o);
    const SweepHit up = c.geometry.sweepUp(o);
    const bool on = down.entity.valid() && down.gap <= p.on_gap;
    const double floor_gap = h.box.min.z() - p.floor_height;
    const bool on_floor = !on && floor_gap <= p.on_gap && (!down.entity.valid() || down.gap >= floor_gap - 1e-6);

    std::vector<Assertion> on_facts, in_facts, hand_facts, floating;
    if (on) on_facts.push_back({name, "isOn", s.entity(down.entity).name, "", true});
    if (!on && !on_floor) {
      for (std::size_t a = 0; a < s.agents().size(); ++a) {
        const world::Agent& ag = s.agents()[a];
        for (std::size_t arm = 0; arm < ag.model->semantics.arms.size(); ++arm) {
          const auto& touch = c.geometry.contacts(agentId(a), static_cast<int>(arm));
          if (std::find(touch.begin(), touch.end(), o) != touch.end())
            hand_facts.push_back({name, "isInHandOf", ag.name, handPart(ag, static_cast<int>(arm)), true});
        }
      }
      if (hand_facts.empty() && s.entity(o).kind == world::EntityKind::Object)
        floating.push_back({name, "isFloating", "", "", true});
    }
    for (std::size_t j = 0; j < s.entities().size(); ++j) {
      const EntityId box = entityId(j);
      if (box == o || isAgent(s, box)) continue;
      const WorldHull& outer = c.geometry.hull(box);
      const Aabb loose = grown(outer.box, p.inside_tolerance);
      if (!loose.contains(h.box.min) || !loose.contains(h.box.max)) continue;
      const bool inside = std::all_of(h.vertices.begin(), h.vertices.end(),
                                      [&](const Vec3& v) { return outer.contains(v, p.inside_tolerance); });
      if (!inside) continue;
      // Ambiguity 23: the upward collision counts only when it is with the container under test.
      const bool base = down.entity == box, cover = up.entity == box;
      const char* sub = base && cover ? "closedInside" : cover ? "coveredBy" : base ? "lyingInside" : "enclosedBy";
      in_facts.push_back({name, "isIn", s.entity(box).name, "", std::string(sub)});
    }
    out.replace("isOn", name, on_facts);
    out.replace("isIn", name, in_facts);
    out.replace("isInHandOf", name, hand_facts);
    out.replace("isFloating", name, floating);
  }
};

/// isNextTo between objects (SPARK rule) and the agent-relative directions of every object.
class SpatialRelations final : public Detector {
 public:
  std::vector<std::string> predicates() const override {
    return {"isNextTo", "isLeftOf", "isRightOf", "isInFrontOf", "isBehind", "isNear", "isFar"};
  }

  void run(const FrameContext& c, FactWriter& out) override {
    const world::Scene& s = c.scene;
    bool agent_changed = c.full;
    for (const auto& a : s.agents()) agent_changed = agent_changed || c.changed[a.entity.value()];
    for (std::size_t i = 0; i < s.entities().size(); ++i) {
      const EntityId o = entityId(i);
      if (s.entity(o).kind != world::EntityKind::Object) continue;
      const Aabb reach = grown(c.geometry.hull(o).box, nextToRange(c, o));
      if (c.isChanged(o) || anyChangedTouches(c, [&](const Aabb& b) { return b.overlaps(reach); })) nextTo(c, o, out);
      if (c.isChanged(o) || agent_changed) directions(c, o, out);
    }
  }

 private:
  static double nextToRange(const FrameContext& c, EntityId o) {
    const Vec3 sz = c.geometry.hull(o).box.size();
    return c.params.objects.next_to_factor * std::max({sz.x(), sz.y(), 0.3});
  }

  static bool related(const FrameContext& c, const std::string& a, const std::string& b) {
    for (const char* p : {"isOn", "isIn"})
      if (c.facts.find(FactKey{kRobotOwner, a, p, b, ""}) || c.facts.find(FactKey{kRobotOwner, b, p, a, ""}))
        return true;
    return false;
  }

  static void nextTo(const FrameContext& c, EntityId o, FactWriter& out) {
    const world::Scene& s = c.scene;
    const Aabb a = c.geometry.hull(o).box;
    std::vector<Assertion> facts;
    for (std::size_t j = 0; j < s.entities().size(); ++j) {
      const EntityId q = entityId(j);
      if (q == o || s.entity(q).kind != world::EntityKind::Object) continue;
      const Aabb b = c.geometry.hull(q).box;
      if (a.min.z() > b.max.z() || b.min.z() > a.max.z()) continue;
      const double d = (a.center() - b.center()).head<2>().norm();
      const double ext =
          c.params.objects.next_to_factor * std::max({a.size().x(), a.size().y(), b.size().x(), b.size().y()});
      if (d < ext && !related(c, s.entity(o).name, s.entity(q).name))
        facts.push_back({s.entity(o).name, "isNextTo", s.entity(q).name, "", true});
    }
    out.replace("isNextTo", s.entity(o).name, facts);
  }

  static void directions(const FrameContext& c, EntityId o, FactWriter& out) {
    const world::Scene& s = c.scene;
    const auto& p = c.params.directions;
    const std::string& name = s.entity(o).name;
    std::vector<Assertion> left, right, front, behind, near, far;
    const Vec3 centre = c.geometry.hull(o).box.center();
    for (const auto& ag : s.agents()) {
      const Vec3 local = ag.X_WB.inverse() * centre;
      const double az = std::abs(std::atan2(local.y(), local.x())) * 180.0 / kPi;
      const double dist = local.head<2>().norm();
      const Assertion f{name, "", ag.name, "", true};
      auto add = [&](std::vector<Assertion>& v, const char* pred) {
        v.push_back(f);
        v.back().predicate = pred;
      };
      if (az < p.front_deg) add(front, "isInFrontOf");
      if (az > p.behind_deg) add(behind, "isBehind");
      if (az > p.side_min_deg && az < p.side_max_deg)
        add(local.y() > 0 ? left : right, local.y() > 0 ? "isLeftOf" : "isRightOf");
      if (dist < p.near_distance) add(near, "isNear");
      if (dist > p.far_distance) add(far, "isFar");
    }
    out.replace("isLeftOf", name, left);
    out.replace("isRightOf", name, right);
    out.replace("isInFrontOf", name, front);
    out.replace("isBehind", name, behind);
    out.replace("isNear", name, near);
    out.replace("isFar", name, far);
  }
};

}  // namespace

std::unique_ptr<Detector> makeObjectStates() { return std::make_unique<ObjectStates>(); }
std::unique_ptr<Detector> makeSpatialRelations() { return std::make_unique<SpatialRelations>(); }

}  // namespace manava::situation::detail
