// Agent states (§5.4.1, A18–A20, ambiguity 24) and proxemics: posture from the hip and knee joints
// against the model's sitting reference, hand mode and occupancy from hand contacts and the hand's
// motion in the torso frame, Hall's proxemic zones between agents.
#include <algorithm>
#include <cmath>

#include "common.h"
#include "manava/situation/motion.h"

namespace manava::situation::detail {
namespace {

/// A18: sitting iff every revolute joint that the sitting posture bends away from standing is bent
/// at least sitting_fraction of the way (the human: hips and knees, 90° → 45°).
class Posture final : public Detector {
 public:
  std::vector<std::string> predicates() const override { return {"hasPosture"}; }
  void run(const FrameContext& c, FactWriter& out) override {
    for (const auto& a : c.scene.agents()) {
      if (!c.isChanged(a.entity)) continue;
      const auto& sem = a.model->semantics;
      const auto sit = sem.postures.find("sitting"), stand = sem.postures.find("standing");
      if (sit == sem.postures.end() || stand == sem.postures.end()) continue;
      const auto& kin = a.model->kinematics;
      bool sitting = true;
      int tested = 0;
      for (const auto& [joint, value] : sit->second) {
        const int j = kin.jointIndex(joint);
        if (j < 0 || kin.joints[j].type == world::JointType::Prismatic || kin.joints[j].q_index < 0) continue;
        const auto st = stand->second.find(joint);
        const double ref = value - (st == stand->second.end() ? 0.0 : st->second);
        if (std::abs(ref) < 1e-6) continue;
        const double bend = (a.q[kin.joints[j].q_index] - (st == stand->second.end() ? 0.0 : st->second)) / ref;
        sitting = sitting && bend >= c.params.agents.sitting_fraction;
        ++tested;
      }
      if (tested == 0) continue;
      out.replace("hasPosture", a.name,
                  {{a.name, "hasPosture", "", "", std::string(sitting ? "sitting" : "standing")}});
    }
  }
};

/// A19/A20: per hand, isHolding (objects in hand: isInHandOf from the object states) and
/// hasHandMode: manipulation when holding; restByPosture when the arm hangs straight down;
/// restOnSupport X when the hand, still in the torso frame for t2, touches X (furniture, a body, or
/// an object that itself rests on something); manipulation otherwise.
class Hands final : public Detector {
 public:
  std::vector<std::string> predicates() const override { return {"hasHandMode", "isHolding"}; }

  void run(const FrameContext& c, FactWriter& out) override {
    const world::Scene& s = c.scene;
    if (body_frame_.empty()) init(c);
    for (std::size_t ai = 0; ai < s.agents().size(); ++ai) {
      const world::Agent& a = s.agents()[ai];
      const auto& arms = a.model->semantics.arms;
      bool refresh = c.isChanged(a.entity);
      for (const auto& t : body_frame_[ai]) refresh = refresh || t.active();
      const Aabb body = grown(c.geometry.hull(a.entity).box, 0.05);
      refresh = refresh || anyChangedTouches(c, [&](const Aabb& b) { return b.overlaps(body); });
      if (!refresh) continue;
      const Pose X_WT = torsoPose(a);
      std::vector<Assertion> modes, holding;
      for (std::size_t h = 0; h < arms.size(); ++h) {
        const Vec3 p_WH = a.X_WL.at(arms[h].hand_link).translation();
        body_frame_[ai][h].stepPosition(c.t, X_WT.inverse() * p_WH);
        const std::string part = handPart(a, static_cast<int>(h));
        std::vector<std::string> held, supports;
        for (EntityId e : c.geometry.contacts(agentId(ai), static_cast<int>(h))) {
          const std::string& n = s.entity(e).name;
          if (c.facts.find(FactKey{kRobotOwner, n, "isInHandOf", a.name, part})) {
            held.push_back(n);
            holding.push_back({a.name, "isHolding", n, part, true});
          } else if (supported(c, e)) {
            supports.push_back(n);
          }
        }
        Assertion m{a.name, "hasHandMode", "", part, std::string("manipulation")};
        if (held.empty() && armDown(c, a, static_cast<int>(h), X_WT)) {
          m.value = std::string("restByPosture");
        } else if (held.empty() && !supports.empty() && body_frame_[ai][h].state() == MotionState::kNotMoving) {
          m.value = std::string("restOnSupport");
          m.target = supports.front();
        }
        modes.push_back(m);
      }
      out.replace("hasHandMode", a.name, modes);
      out.replace("isHolding", a.name, holding);
    }
  }

 private:
  void init(const FrameContext& c) {
    const auto& m = c.params.motion;
    body_frame_.resize(c.scene.agents().size());
    for (std::size_t i = 0; i < c.scene.agents().size(); ++i)
      body_frame_[i].assign(c.scene.agents()[i].model->semantics.arms.size(),
                            MotionTracker(MotionTracker::Quantity::kPosition, m.thresholds.hand_position, m.t2, m.t3,
                                          m.smoothing_frames));
  }
  static Pose torsoPose(const world::Agent& a) {
    const auto& sem = a.model->semantics;
    const int j = sem.torso_lean >= 0 ? sem.torso_lean : sem.torso_yaw;
    return j >= 0 ? a.X_WL.at(a.model->kinematics.joints[j].child_link) : a.X_WB;
  }
  /// Objects count as supports when they rest on something (isOn or the floor), never when held or
  /// floating; furniture and bodies always.
  static bool supported(const FrameContext& c, EntityId e) {
    const world::Entity& ent = c.scene.entity(e);
    if (ent.kind != world::EntityKind::Object) return true;
    return c.facts.group(kRobotOwner, "isInHandOf", ent.name).empty() &&
           c.facts.group(kRobotOwner, "isFloating", ent.name).empty();
  }
  static bool armDown(const FrameContext& c, const world::Agent& a, int h, const Pose& X_WT) {
    const auto& arm = a.model->semantics.arms.at(h);
    const Vec3 d = a.X_WL.at(arm.hand_link).translation() - a.X_WL.at(arm.shoulder_link).translation();
    if (arm.reach_length <= 0 || d.norm() < c.params.agents.rest_arm_stretch * arm.reach_length) return false;
    const Vec3 down = -X_WT.linear().col(2);
    return std::acos(std::clamp(d.normalized().dot(down), -1.0, 1.0)) <= deg2rad(c.params.agents.rest_arm_angle_deg);
  }
  std::vector<std::vector<MotionTracker>> body_frame_;  ///< [agent][arm]: hand in the torso frame
};

/// Hall's zones between agents' bases (xy): intimate < 0.45 m ≤ personal < 1.2 m ≤ social < 3.6 m ≤ public.
class Proxemics final : public Detector {
 public:
  std::vector<std::string> predicates() const override { return {"isInProxemicZoneOf"}; }
  void run(const FrameContext& c, FactWriter& out) override {
    const auto& ag = c.scene.agents();
    bool any = c.full;
    for (const auto& a : ag) any = any || c.changed[a.entity.value()];
    if (!any) return;
    const auto& p = c.params.agents.proxemics;
    for (const auto& a : ag) {
      std::vector<Assertion> facts;
      for (const auto& b : ag) {
        if (&a == &b) continue;
        const double d = (a.X_WB.translation() - b.X_WB.translation()).head<2>().norm();
        const char* zone = d < p.intimate   ? "intimate"
                           : d < p.personal ? "personal"
                           : d < p.social   ? "social"
                                            : "public";
        facts.push_back({a.name, "isInProxemicZoneOf", b.name, "", std::string(zone)});
      }
      out.replace("isInProxemicZoneOf", a.name, facts);
    }
  }
};

}  // namespace

std::unique_ptr<Detector> makePosture() { return std::make_unique<Posture>(); }
std::unique_ptr<Detector> makeHands() { return std::make_unique<Hands>(); }
std::unique_ptr<Detector> makeProxemics() { return std::make_unique<Proxemics>(); }

}  // namespace manava::situation::detail
