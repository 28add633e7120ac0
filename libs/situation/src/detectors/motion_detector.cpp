// Motion status per body part (§5.4.1, A21): whole body (base position → moving, base yaw →
// turning), torso and head (orientation → turning), each hand (position → moving); objects
// (position or orientation → isMoving). Trackers of still, settled entities are skipped.
#include "common.h"
#include "manava/situation/motion.h"

namespace manava::situation::detail {
namespace {

struct PartTracker {
  std::string part;
  int link = -1;  ///< -1: the base
  bool has_position = false, has_orientation = false;
  MotionTracker position, orientation;
  const char* status() const { return position.moving() ? "moving" : orientation.moving() ? "turning" : "notMoving"; }
  bool active() const { return (has_position && position.active()) || (has_orientation && orientation.active()); }
};

class Motion final : public Detector {
 public:
  std::vector<std::string> predicates() const override { return {"hasMotionStatus", "isMoving"}; }

  void run(const FrameContext& c, FactWriter& out) override {
    if (trackers_.empty()) init(c);
    const world::Scene& s = c.scene;
    for (std::size_t i = 0; i < s.entities().size(); ++i) {
      auto& parts = trackers_[i];
      const EntityId e = entityId(i);
      bool active = c.isChanged(e);
      for (const auto& p : parts) active = active || p.active();
      if (!active && !c.full) continue;
      const world::Entity& ent = s.entity(e);
      std::vector<Assertion> facts;
      for (auto& p : parts) {
        const Pose X = poseOf(s, ent, p.link);
        const bool was = p.position.moving() || p.orientation.moving();
        if (p.has_position) p.position.stepPosition(c.t, X.translation());
        if (p.has_orientation) p.orientation.stepOrientation(c.t, X.linear());
        const bool now = p.position.moving() || p.orientation.moving();
        if (was != now && (ent.kind != world::EntityKind::Agent || p.part == "whole_body"))
          out.event(Event{now ? Event::Kind::kStartMoving : Event::Kind::kStopMoving, ent.name,
                          ent.kind == world::EntityKind::Agent ? p.part : "", c.t});
        if (ent.kind == world::EntityKind::Agent) {
          facts.push_back({ent.name, "hasMotionStatus", "", p.part, std::string(p.status())});
        } else if (now) {
          facts.push_back({ent.name, "isMoving", "", "", true});
        }
      }
      out.replace(ent.kind == world::EntityKind::Agent ? "hasMotionStatus" : "isMoving", ent.name, facts);
      // Entering or leaving the workspace (objects parked outside, as the original code hid them).
      const bool in = Aabb{s.workspace.min, s.workspace.max}.contains(c.geometry.hull(e).box.center());
      if (inside_[i] != static_cast<int>(in)) {
        if (inside_[i] >= 0) out.event(Event{in ? Event::Kind::kAppear : Event::Kind::kDisappear, ent.name, "", c.t});
        inside_[i] = in ? 1 : 0;
      }
    }
  }

 private:
  static Pose poseOf(const world::Scene& s, const world::Entity& ent, int link) {
    if (ent.kind != world::EntityKind::Agent) return ent.X_WE;
    const world::Agent& a = s.agent(ent.agent);
    return link < 0 ? a.X_WB : a.X_WL.at(link);
  }

  void init(const FrameContext& c) {
    const auto& m = c.params.motion;
    const auto& th = m.thresholds;
    auto tracker = [&](MotionTracker::Quantity q, double thr) {
      return MotionTracker(q, thr, m.t2, m.t3, m.smoothing_frames);
    };
    using Q = MotionTracker::Quantity;
    const world::Scene& s = c.scene;
    trackers_.resize(s.entities().size());
    inside_.assign(s.entities().size(), -1);
    for (std::size_t i = 0; i < s.entities().size(); ++i) {
      const world::Entity& ent = s.entities()[i];
      auto& parts = trackers_[i];
      if (ent.kind != world::EntityKind::Agent) {
        parts.push_back({"", -1, true, true, tracker(Q::kPosition, th.object_position),
                         tracker(Q::kOrientation, th.object_orientation)});
        continue;
      }
      const world::Agent& a = s.agent(ent.agent);
      const auto& sem = a.model->semantics;
      const auto& kin = a.model->kinematics;
      parts.push_back({"whole_body", -1, true, true, tracker(Q::kPosition, th.whole_body_position),
                       tracker(Q::kOrientation, th.whole_body_orientation)});
      const int torso_joint = sem.torso_lean >= 0 ? sem.torso_lean : sem.torso_yaw;
      if (torso_joint >= 0)
        parts.push_back({"torso",
                         kin.joints[torso_joint].child_link,
                         false,
                         true,
                         {},
                         tracker(Q::kOrientation, th.torso_orientation)});
      if (sem.eye_link >= 0)
        parts.push_back({"head", sem.eye_link, false, true, {}, tracker(Q::kOrientation, th.head_orientation)});
      for (std::size_t h = 0; h < sem.arms.size(); ++h)
        parts.push_back({handPart(a, static_cast<int>(h)),
                         sem.arms[h].hand_link,
                         true,
                         false,
                         tracker(Q::kPosition, th.hand_position),
                         {}});
    }
  }

  std::vector<std::vector<PartTracker>> trackers_;  ///< [entity][part]
  std::vector<int> inside_;                         ///< -1 unknown, 0 outside, 1 inside the workspace
};

}  // namespace

std::unique_ptr<Detector> makeMotion() { return std::make_unique<Motion>(); }

}  // namespace manava::situation::detail
