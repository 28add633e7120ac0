// Affordances as situation facts (affordance_facts.h lists the predicates and their values).
#include "manava/affordance/affordance_facts.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <set>

namespace manava::affordance {

using perspective::Ability;
using perspective::Effort;

namespace {

const std::vector<std::string> kAgentPredicates = {"canTake",    "canPoint",  "canCarry",  "canPutOnto",
                                                   "canPutInto", "canMoveTo", "canPointTo"};

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", x);
  return buf;
}

std::string xyz(const Vec3& p) { return number(p.x()) + "," + number(p.y()) + "," + number(p.z()); }

}  // namespace

std::string taskPredicate(const std::string& task) {
  std::string out = "can";
  bool upper = true;
  for (char c : task) {
    if (c == '-' || c == '_' || c == ' ') {
      upper = true;
      continue;
    }
    out += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
    upper = false;
  }
  return out;
}

std::vector<std::string> affordancePredicates(const TaskLibrary& library) {
  std::vector<std::string> out = kAgentPredicates;
  for (const auto& t : library.tasks) out.push_back(taskPredicate(t.name));
  return out;
}

std::vector<FactGroup> agentFacts(const AgentAffordances& a, const perspective::PerspectiveEngine& e) {
  const auto& scene = e.scene();
  const auto& h = e.hierarchy();
  const std::string& agent = scene.agent(a.agent).name;
  std::map<std::string, std::vector<situation::Assertion>> by;
  for (const auto& p : kAgentPredicates) by[p];
  for (const auto& o : a.objects) {
    const std::string& obj = scene.entity(o.object).name;
    const std::string see = h.name(Ability::kSee, o.see), reach = h.name(Ability::kReach, o.reach);
    if (o.take) {
      std::vector<std::string> d = {"see=" + see, "reach=" + reach, "grasp=" + std::to_string(o.grasp)};
      if (o.holder) {
        const auto& holder = scene.agent(*o.holder);
        d.push_back("from=" + holder.name + "." + holder.model->semantics.arms.at(o.holder_arm).side + "_hand");
        d.push_back("holder_grasp=" + std::to_string(o.holder_grasp));
      } else {
        d.push_back("from=support");
      }
      by["canTake"].push_back({agent, "canTake", obj, "", reach, 1.0, d});
    }
    if (o.point) by["canPoint"].push_back({agent, "canPoint", obj, "", see, 1.0, {}});
    if (o.carry)
      by["canCarry"].push_back({agent,
                                "canCarry",
                                obj,
                                "",
                                true,
                                1.0,
                                {"weight_kg=" + number(o.weight_kg), "limit_kg=" + number(o.limit_kg)}});
  }
  for (const auto& p : a.places) {
    if (p.cells == 0 || p.effort > Effort::kWholeBody) continue;
    const char* pred = p.into ? "canPutInto" : "canPutOnto";
    by[pred].push_back({agent,
                        pred,
                        scene.entity(p.entity).name,
                        "",
                        h.name(Ability::kReach, p.effort),
                        1.0,
                        {"cells=" + std::to_string(p.cells)}});
  }
  std::set<std::size_t> seen_move, seen_point;
  for (const auto& l : a.locations) {
    const std::string& ent = scene.entity(l.entity).name;
    if (l.move_to && seen_move.insert(l.entity.value()).second)
      by["canMoveTo"].push_back(
          {agent, "canMoveTo", ent, "", std::round(l.path_m * 1e3) / 1e3, 1.0, {"floor_xyz=" + xyz(l.floor_W)}});
    if (l.point_to && seen_point.insert(l.entity.value()).second)
      by["canPointTo"].push_back({agent, "canPointTo", ent, "", true, 1.0, {"xyz=" + xyz(l.p_W)}});
  }
  std::vector<FactGroup> out;
  for (const auto& p : kAgentPredicates) out.push_back({p, agent, std::move(by[p])});
  return out;
}

std::vector<FactGroup> taskFacts(TaskEvaluator& ev, const perspective::PerspectiveEngine& e, AgentId performer,
                                 const AffordanceFactsRequest& req) {
  const auto& scene = e.scene();
  const auto& h = e.hierarchy();
  const std::string& subject = scene.agent(performer).name;
  std::vector<FactGroup> out;
  for (const auto& spec : ev.library().tasks) {
    FactGroup g{taskPredicate(spec.name), subject, {}};
    for (std::size_t b = 0; b < scene.agents().size(); ++b) {
      const AgentId target(static_cast<std::uint32_t>(b));
      if (target == performer) continue;
      const TaskQuery q{spec.name, performer, target, req.task_object};
      const TaskResult r = ev.leastEffort(q, e.agent(performer).caps, e.agent(target).caps, req.criterion);
      if (r.outcome.status != Status::kExact || r.candidates.empty()) continue;
      std::vector<std::string> d = {"performer.see=" + h.name(Ability::kSee, r.performer_efforts.see),
                                    "performer.reach=" + h.name(Ability::kReach, r.performer_efforts.reach),
                                    "target.see=" + h.name(Ability::kSee, r.target_efforts.see),
                                    "target.reach=" + h.name(Ability::kReach, r.target_efforts.reach),
                                    "candidates=" + std::to_string(r.candidates.size()),
                                    "best=" + xyz(r.candidates.front().xyz)};
      if (req.task_object) d.push_back("object=" + scene.entity(*req.task_object).name);
      g.facts.push_back({subject, g.predicate, scene.agent(target).name, "",
                         h.name(Ability::kReach, r.performer_efforts.reach), 1.0, std::move(d)});
    }
    out.push_back(std::move(g));
  }
  return out;
}

std::vector<FactGroup> affordanceFacts(const perspective::PerspectiveEngine& e, ObjectDatabase& db,
                                       const AffordanceParams& p, TaskEvaluator& ev,
                                       const AffordanceFactsRequest& req) {
  std::vector<FactGroup> out;
  for (std::size_t a = 0; a < e.scene().agents().size(); ++a) {
    const AgentId id(static_cast<std::uint32_t>(a));
    for (auto& g : agentFacts(agentAffordances(e, db, id, p), e)) out.push_back(std::move(g));
    if (req.tasks)
      for (auto& g : taskFacts(ev, e, id, req)) out.push_back(std::move(g));
  }
  return out;
}

int writeFacts(situation::FactStore& store, const std::vector<FactGroup>& groups, double t) {
  int changes = 0;
  for (const auto& g : groups)
    changes += store.replaceGroup(situation::kRobotOwner, g.predicate, g.subject, g.facts, t);
  return changes;
}

}  // namespace manava::affordance
