// Attention (§5.4.3, A23, ambiguity 28): isLookingAt — the entity in the head's focus-of-attention
// cone nearest to its axis (an agent by its eye point: looking someone in the face counts),
// asserted once it stayed the best one for t3 and dropped after t2 with none; isPointingAt — for every agent with an
// arm (people and robots alike), with a stretched, empty arm in manipulation mode, the entity nearest to the
// shoulder→hand axis within the pointing tolerance.
#include <cmath>

#include "common.h"
#include "manava/situation/attention_behaviour.h"

namespace manava::situation::detail {
namespace {

struct Gaze {
  std::string asserted, pending;
  double pending_since = 0.0;
  bool has_pending = false;
};

class Attention final : public Detector {
 public:
  std::vector<std::string> predicates() const override { return {"isLookingAt", "isPointingAt"}; }

  void run(const FrameContext& c, FactWriter& out) override {
    const world::Scene& s = c.scene;
    gaze_.resize(s.agents().size());
    for (std::size_t ai = 0; ai < s.agents().size(); ++ai) {
      Gaze& g = gaze_[ai];
      if (!c.anyChanged() && !g.has_pending) continue;
      const world::Agent& a = s.agents()[ai];
      look(c, a, g, out);
      point(c, a, out);  // every agent with an arm: a robot pointing for a person reads the same way
    }
  }

 private:
  /// The entity (not the agent itself) whose box centre lies in the cone nearest to its axis.
  static std::string best(const FrameContext& c, const world::Agent& a, const Pose& X_WE, double half_h, double half_v,
                          double range, bool cone_is_pyramid) {
    std::string name;
    double best_angle = 1e9;
    for (std::size_t i = 0; i < c.scene.entities().size(); ++i) {
      const EntityId e = entityId(i);
      if (e == a.entity) continue;
      // An agent is looked at in the face (its eye point), anything else at its box centre.
      const world::Entity& ent = c.scene.entity(e);
      const bool face = ent.kind == world::EntityKind::Agent && c.scene.agent(ent.agent).model->semantics.eye_link >= 0;
      const Vec3 p =
          X_WE.inverse() * (face ? eyePose(c.scene.agent(ent.agent)).translation() : c.geometry.hull(e).box.center());
      if (p.x() <= 0 || p.norm() > range) continue;
      const double az = std::atan2(p.y(), p.x()), el = std::atan2(p.z(), p.head<2>().norm());
      const double off = std::acos(std::clamp(p.x() / p.norm(), -1.0, 1.0));
      const bool in = cone_is_pyramid ? std::abs(az) < half_h && std::abs(el) < half_v : off < half_h;
      if (in && off < best_angle) {
        best_angle = off;
        name = c.scene.entity(e).name;
      }
    }
    return name;
  }

  void look(const FrameContext& c, const world::Agent& a, Gaze& g, FactWriter& out) const {
    const auto& sem = a.model->semantics;
    if (sem.eye_link < 0) return;
    const Pose X_WE = eyePose(a);
    const double half = 0.5 * deg2rad(c.params.agents.attention_foa_deg);
    const std::string now = best(c, a, X_WE, half, 0.75 * half, c.params.agents.attention_range, true);
    if (now == g.asserted) {
      g.has_pending = false;
    } else if (!g.has_pending || g.pending != now) {
      g.pending = now;
      g.pending_since = c.t;
      g.has_pending = true;
    }
    const double window = now.empty() ? c.params.motion.t2 : c.params.motion.t3;
    if (g.has_pending && c.t - g.pending_since >= window - 1e-9) {
      g.asserted = g.pending;
      g.has_pending = false;
    }
    std::vector<Assertion> facts;
    if (!g.asserted.empty()) facts.push_back({a.name, "isLookingAt", g.asserted, "", true});
    out.replace("isLookingAt", a.name, facts);
  }

  static void point(const FrameContext& c, const world::Agent& a, FactWriter& out) {
    std::vector<Assertion> facts;
    const auto& arms = a.model->semantics.arms;
    for (std::size_t h = 0; h < arms.size(); ++h) {
      const std::string part = handPart(a, static_cast<int>(h));
      const Fact* mode = c.facts.find(FactKey{kRobotOwner, a.name, "hasHandMode", "", part});
      if (!mode || mode->value != FactValue(std::string("manipulation"))) continue;
      if (!c.facts.group(kRobotOwner, "isHolding", a.name).empty()) continue;
      const Vec3 sh = a.X_WL.at(arms[h].shoulder_link).translation(), hand = a.X_WL.at(arms[h].hand_link).translation();
      if (arms[h].reach_length <= 0 || (hand - sh).norm() < c.params.agents.pointing_stretch * arms[h].reach_length)
        continue;
      // A frame at the hand looking along the arm: the cone test of best() with a round cone.
      const Vec3 x = (hand - sh).normalized();
      const Vec3 helper = std::abs(x.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
      const Vec3 y = helper.cross(x).normalized();
      Pose X_WP = Pose::Identity();
      X_WP.linear() << x, y, x.cross(y);
      X_WP.translation() = hand;
      const std::string target = best(c, a, X_WP, deg2rad(c.params.agents.pointing_tolerance_deg), 0, 1e9, false);
      if (!target.empty()) facts.push_back({a.name, "isPointingAt", target, part, true});
    }
    out.replace("isPointingAt", a.name, facts);
  }

  std::vector<Gaze> gaze_;
};

}  // namespace

std::unique_ptr<Detector> makeAttention() { return std::make_unique<Attention>(); }

}  // namespace manava::situation::detail
