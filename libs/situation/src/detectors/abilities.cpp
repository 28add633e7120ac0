// Ability facts (§4.6, Eq. 3.28): isVisibleBy(object, agent) and isReachableBy(object, agent,
// hand) with the least feasible effort as the value and its enabling actions as details, read from
// the PerspectiveEngine (maintained levels up to Whole_Body; nothing when none is feasible).
#include "common.h"
#include "manava/perspective/perspective_engine.h"

namespace manava::situation::detail {
namespace {

using perspective::Ability;
using perspective::Effort;

class Abilities final : public Detector {
 public:
  std::vector<std::string> predicates() const override { return {"isVisibleBy", "isReachableBy"}; }

  void run(const FrameContext& c, FactWriter& out) override {
    if (!c.engine || !(c.full || c.perspective_updated)) return;
    const auto& eng = *c.engine;
    const world::Scene& s = c.scene;
    for (EntityId o : eng.objects()) {
      const std::string& name = s.entity(o).name;
      std::vector<Assertion> see, reach;
      for (std::size_t ai = 0; ai < s.agents().size(); ++ai) {
        const AgentId a = agentId(ai);
        const world::Agent& ag = s.agent(a);
        const perspective::LeastEffort& ls = eng.leastEffort(a, o, Ability::kSee);
        if (ls.effort <= Effort::kWholeBody)
          see.push_back(
              {name, "isVisibleBy", ag.name, "", eng.hierarchy().name(Ability::kSee, ls.effort), 1.0, ls.actions});
        for (std::size_t h = 0; h < ag.model->semantics.arms.size(); ++h) {
          Effort e;
          std::vector<std::string> actions;
          if (handEffort(eng, a, o, static_cast<int>(h), e, actions))
            reach.push_back({name, "isReachableBy", ag.name, handPart(ag, static_cast<int>(h)),
                             eng.hierarchy().name(Ability::kReach, e), 1.0, actions});
        }
      }
      out.replace("isVisibleBy", name, see);
      out.replace("isReachableBy", name, reach);
    }
  }

 private:
  /// Least effort of one hand: the engine's answer when it chose this hand, else the lowest-level
  /// reach state in which this hand reaches the object.
  static bool handEffort(const perspective::PerspectiveEngine& eng, AgentId a, EntityId o, int h, Effort& e,
                         std::vector<std::string>& actions) {
    const perspective::LeastEffort& lr = eng.leastEffort(a, o, Ability::kReach);
    if (lr.hand == h && lr.effort <= Effort::kWholeBody) {
      e = lr.effort;
      actions = lr.actions;
      return true;
    }
    const perspective::AgentPerspective& ap = eng.agent(a);
    bool found = false;
    for (std::size_t k = 0; k < ap.reach_states.size() && k < ap.reach.size(); ++k) {
      const auto& objs = ap.reach[k].objects;
      if (static_cast<std::size_t>(h) >= objs.size() || o.value() >= objs[h].size()) continue;
      if (objs[h][o.value()].status != perspective::ReachStatus::kReachable) continue;
      const auto& vs = ap.states[static_cast<std::size_t>(ap.reach_states[k])];
      if (!vs.spec || vs.spec->level > ap.caps.reach) continue;
      if (!found || vs.spec->level < e) {
        e = vs.spec->level;
        actions = vs.spec->actions;
        found = true;
      }
    }
    return found;
  }
};

}  // namespace

std::unique_ptr<Detector> makeAbilities() { return std::make_unique<Abilities>(); }

}  // namespace manava::situation::detail
