// Agent–agent task candidates on Mightability Maps (Eq. 5.5) and the least-effort loop (§5.3).
#include "manava/affordance/tasks.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <mutex>

#include "geometry_internal.h"
#include "manava/core/file_io.h"
#include "manava/core/yaml_input.h"

namespace manava::affordance {

using perspective::Ability;
using perspective::Effort;

const char* roleName(Role r) { return r == Role::kPerformer ? "performer" : "target"; }

namespace {

std::map<std::string, Criterion>& criteria();

double gaussian(double d, double sigma) { return std::exp(-0.5 * d * d / (sigma * sigma)); }

// Least map level (0..3) holding the cell, or −1.
int leastLevel(const std::array<const Bitset*, perspective::kMapLevels>& maps, std::size_t cell) {
  for (int l = 0; l < perspective::kMapLevels; ++l)
    if (maps[static_cast<std::size_t>(l)] && maps[static_cast<std::size_t>(l)]->test(cell)) return l;
  return -1;
}

std::map<std::string, Criterion>& criteria() {
  static std::map<std::string, Criterion> c = [] {
    std::map<std::string, Criterion> m;
    // Comfort: places the target sees and reaches with lower effort first (1 at No_Effort/Arm).
    m["comfort"] = [](const WeightContext& w, std::size_t cell, const Vec3&) {
      const int ls = leastLevel(w.target_see, cell);
      const int lr = leastLevel(w.target_reach, cell);
      const double s = ls < 0 ? 0.0 : 1.0 - ls / 3.0;
      const double r = lr < 0 ? 0.0 : 1.0 - std::max(0, lr - 1) / 2.0;
      return 0.5 * (s + r);
    };
    // Closeness to the target object's current position (ch. 9; σ = 0.3 m [INTERP]).
    m["object"] = [](const WeightContext& w, std::size_t, const Vec3& p) {
      return w.object_position ? gaussian((p - *w.object_position).norm(), 0.3) : 0.0;
    };
    // Closeness to the performer's shoulder: less arm travel for the one who acts (σ = 0.4 m).
    m["performer"] = [](const WeightContext& w, std::size_t, const Vec3& p) {
      return gaussian((p - w.performer_shoulder).norm(), 0.4);
    };
    return m;
  }();
  return c;
}

std::string effortLabel(const perspective::EffortHierarchy& h, Ability a, Effort e) { return h.name(a, e); }

Vec3 eyeOf(const world::Agent& a) {
  const auto& sem = a.model->semantics;
  return (a.X_WL.at(static_cast<std::size_t>(sem.eye_link)) * sem.X_LE).translation();
}
Vec3 shoulderOf(const world::Agent& a) {
  const auto& sem = a.model->semantics;
  if (sem.arms.empty()) return a.X_WB.translation();
  Vec3 s = Vec3::Zero();
  for (const auto& arm : sem.arms) s += a.X_WL.at(static_cast<std::size_t>(arm.shoulder_link)).translation();
  return s / static_cast<double>(sem.arms.size());
}

}  // namespace

void registerCriterion(const std::string& name, Criterion c) { criteria()[name] = std::move(c); }
bool hasCriterion(const std::string& name) { return criteria().count(name) > 0; }

std::optional<EffortCriterion> effortCriterionFrom(const std::string& s) {
  if (s == "balance") return EffortCriterion::kBalance;
  if (s == "min-target") return EffortCriterion::kMinTarget;
  if (s == "min-performer") return EffortCriterion::kMinPerformer;
  return std::nullopt;
}

const TaskSpec* TaskLibrary::find(const std::string& name) const {
  for (const auto& t : tasks)
    if (t.name == name) return &t;
  return nullptr;
}
std::vector<std::string> TaskLibrary::names() const {
  std::vector<std::string> n;
  for (const auto& t : tasks) n.push_back(t.name);
  return n;
}

TaskLibrary loadTaskLibrary(const std::filesystem::path& file, const perspective::EffortHierarchy& h) {
  const YamlValue root = loadYamlFile(file);
  root.allowOnly({"tasks", "params"});
  const YamlValue tasks = root.at("tasks");
  if (!tasks.isMap()) tasks.fail("a map of task name -> definition", tasks.describe());
  TaskLibrary lib;
  IssueCollector issues;
  for (const std::string& name : tasks.keys()) {
    const YamlValue t = tasks.at(name);
    try {
      t.allowOnly({"domain", "kind", "constraints", "weights"});
      TaskSpec spec;
      spec.name = name;
      spec.domain = t.at("domain").asEnum({"free", "support"}) == "support" ? TaskDomain::kSupport : TaskDomain::kFree;
      spec.cooperative = t.at("kind").asEnum({"cooperative", "competitive"}) == "cooperative";
      const YamlValue cs = t.at("constraints");
      if (!cs.isSequence() || cs.size() == 0) cs.fail("a non-empty list of constraints", cs.describe());
      for (std::size_t i = 0; i < cs.size(); ++i) {
        const YamlValue c = cs[i];
        c.allowOnly({"agent", "ability", "value", "effort"});
        TaskConstraint tc;
        tc.role = c.at("agent").asEnum({"performer", "target"}) == "performer" ? Role::kPerformer : Role::kTarget;
        tc.ability = c.at("ability").asEnum({"see", "reach"}) == "see" ? Ability::kSee : Ability::kReach;
        const std::string rel = c.at("value").asEnum({"true", "false", "hidden", "harder"});
        tc.relation = rel == "true"     ? Relation::kIn
                      : rel == "false"  ? Relation::kNotIn
                      : rel == "hidden" ? Relation::kHidden
                                        : Relation::kHarderThanNow;
        tc.value = tc.relation == Relation::kIn;
        if (tc.relation == Relation::kHidden && tc.ability != Ability::kSee)
          c.at("value").fail("true, false or harder (hidden is a see relation)", "'hidden'");
        if (tc.relation == Relation::kHarderThanNow && c.find("effort"))
          c.at("effort").fail("no effort (harder takes the level the object needs now)", c.at("effort").describe());
        if (auto e = c.find("effort")) {
          Effort lvl;
          const std::string s = e->asString();
          if (!h.parse(tc.ability, s, lvl) || static_cast<int>(lvl) >= perspective::kMapLevels)
            e->fail(
                "an effort of the " + std::string(perspective::abilityName(tc.ability)) + " hierarchy up to Whole_Body",
                "'" + s + "'");
          tc.effort = lvl;
        }
        spec.constraints.push_back(tc);
      }
      if (auto w = t.find("weights")) {
        for (const std::string& k : w->keys()) {
          const YamlValue v = w->at(k);
          if (!hasCriterion(k)) v.fail("a registered criterion (comfort, object, performer)", "'" + k + "'");
          spec.weights[k] = v.asDouble();
        }
      }
      lib.tasks.push_back(std::move(spec));
    } catch (const InputError& e) {
      for (const auto& i : e.issues()) issues.add(i);
    }
  }
  issues.throwIfAny();
  return lib;
}

TaskParams loadTaskParams(const std::filesystem::path& file) {
  const YamlValue root = loadYamlFile(file);
  TaskParams p;
  if (const auto v = root.find("params")) params::readYaml(*v, p);
  return p;
}

const TaskLibrary& defaultTaskLibrary() {
  static const TaskLibrary lib =
      loadTaskLibrary(dataDir() / "affordance" / "tasks.yaml", perspective::defaultEffortHierarchy());
  return lib;
}

AgentEfforts effortsAtStep(int k) {
  AgentEfforts e;
  e.see = static_cast<Effort>(std::clamp(k, 0, 3));
  e.reach = static_cast<Effort>(std::clamp(k + 1, 1, 3));
  return e;
}

int maxStep(const perspective::EffortCapLevels& cap) {
  int best = -1;
  for (int k = 0; k < perspective::kMapLevels; ++k) {
    const AgentEfforts e = effortsAtStep(k);
    if (e.see <= cap.see && e.reach <= cap.reach) best = k;
  }
  return best;
}

TaskEvaluator::TaskEvaluator(const perspective::PerspectiveEngine& engine, const TaskLibrary& library,
                             TaskParams params)
    : engine_(engine), library_(library), params_(params) {
  free_ = ~engine.grid().occupied();
  support_ = engine.grid().supportCells();
}

const Bitset& TaskEvaluator::constraintMap(const TaskSpec& t, const TaskConstraint& c, AgentId agent, Effort e,
                                           std::optional<EntityId> object) {
  // Object size (§5.2.4.1, ambiguity 18): the target's maps grow by a sphere of 2·l for
  // cooperative tasks. For competitive ones the object stands on the candidate cell and rises l
  // above it, so the target's map behind a `false` constraint grows downwards by l (a cell is
  // taken when no cell of that column is seen / reached) before it is complemented. The
  // performer's maps are used as they are, unless grow_performer (cooperative tasks) says otherwise.
  const bool hidden = c.relation == Relation::kHidden;
  const Bitset& raw = hidden ? notHiddenMap(agent, e) : baseMap(agent, c.ability, e);
  if (!object) return raw;
  if (c.role != Role::kTarget && !(params_.grow_performer && t.cooperative && c.value)) return raw;
  const double l = engine_.scene().entityAabb(*object).size().maxCoeff();
  const bool grow = t.cooperative && c.value;
  const bool column = !t.cooperative && !c.value;
  if (!grow && !column) return raw;
  const double radius = (grow ? params_.grow_factor : params_.shrink_factor) * l;
  const int mm = static_cast<int>(std::lround(radius * 1000.0)) * (grow ? 1 : -1);
  const auto key = std::make_tuple(static_cast<int>(agent.value()), static_cast<int>(c.ability), static_cast<int>(e),
                                   mm, static_cast<int>(hidden));
  auto it = grown_.find(key);
  if (it != grown_.end()) return it->second;
  if (grow)
    return grown_.emplace(key, dilateBySphere(raw, engine_.grid().dims(), engine_.grid().cell(), radius)).first->second;
  const auto dims = engine_.grid().dims();
  const std::size_t layer = static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]);
  const auto n = static_cast<std::size_t>(std::ceil(radius / engine_.grid().cell() - 1e-9));
  Bitset down = raw;
  raw.forEach([&](std::size_t idx) {
    for (std::size_t k = 1; k <= n && k * layer <= idx; ++k) down.set(idx - k * layer);
  });
  return grown_.emplace(key, std::move(down)).first->second;
}

const Bitset& TaskEvaluator::baseMap(AgentId agent, Ability a, Effort e) {
  // The engine's map(…, hand −1) builds a fresh union per call; the evaluator keeps its own, once.
  const int level = std::min(static_cast<int>(e), perspective::kMapLevels - 1);
  const auto key = std::make_tuple(static_cast<int>(agent.value()), static_cast<int>(a), level);
  if (auto it = base_.find(key); it != base_.end()) return it->second;
  const auto L = static_cast<Effort>(level);
  Bitset m;
  if (a == Ability::kSee) {
    m = engine_.map(agent, a, L);
  } else {
    m = Bitset(engine_.grid().cellCount());
    const std::size_t hands = engine_.scene().agent(agent).model->semantics.arms.size();
    for (std::size_t h = 0; h < hands; ++h) m |= engine_.map(agent, a, L, static_cast<int>(h));
  }
  return base_.emplace(key, std::move(m)).first->second;
}

const Bitset& TaskEvaluator::notHiddenMap(AgentId agent, Effort e) {
  const int level = std::min(static_cast<int>(e), perspective::kMapLevels - 1);
  const auto key = std::make_pair(static_cast<int>(agent.value()), level);
  if (auto it = not_hidden_.find(key); it != not_hidden_.end()) return it->second;
  const auto& ap = engine_.agent(agent);
  Bitset occluded(engine_.grid().cellCount());
  for (std::size_t si = 0; si < ap.see_states.size(); ++si)
    if (static_cast<int>(ap.states[static_cast<std::size_t>(ap.see_states[si])].spec->level) <= level)
      occluded |= ap.see[si].occluded;
  Bitset m = ~occluded;
  m |= baseMap(agent, Ability::kSee, static_cast<Effort>(level));
  return not_hidden_.emplace(key, std::move(m)).first->second;
}

std::optional<Effort> TaskEvaluator::constraintLevel(const TaskConstraint& c, const TaskQuery& q,
                                                     const AgentEfforts& pe, const AgentEfforts& te) const {
  const AgentId agent = c.role == Role::kPerformer ? q.performer : q.target;
  if (c.relation != Relation::kHarderThanNow)
    return c.effort ? *c.effort : (c.role == Role::kPerformer ? pe : te).of(c.ability);
  if (!q.object) return std::nullopt;
  const Effort now = engine_.leastEffort(agent, *q.object, c.ability).effort;
  if (static_cast<int>(now) >= perspective::kMapLevels) return std::nullopt;
  return now;
}

void TaskEvaluator::prepare(const std::vector<AgentId>& agents, std::optional<EntityId> object) {
  if (!object) return;
  for (const auto& t : library_.tasks)
    for (const auto& c : t.constraints)
      for (AgentId a : agents)
        for (int l = 0; l < perspective::kMapLevels; ++l) constraintMap(t, c, a, static_cast<Effort>(l), object);
}

TaskResult TaskEvaluator::evaluate(const TaskQuery& q, const AgentEfforts& pe, const AgentEfforts& te, bool weigh) {
  TaskResult r;
  r.task = q.task;
  r.performer = q.performer;
  r.target = q.target;
  r.object = q.object;
  r.performer_efforts = pe;
  r.target_efforts = te;
  const TaskSpec* spec = library_.find(q.task);
  if (!spec) {
    r.outcome.status = Status::kInvalidInput;
    r.outcome.failures.push_back({"task", "", {}, "unknown task '" + q.task + "'"});
    return r;
  }
  const auto& h = engine_.hierarchy();
  r.cells = spec->domain == TaskDomain::kSupport ? support_ : free_;
  r.reduction.push_back({spec->domain == TaskDomain::kSupport ? "domain(support)" : "domain(free)", r.cells.count()});
  std::string beyond;  // a harder-than-now constraint whose object is absent or already beyond reach
  for (const auto& c : spec->constraints) {
    const AgentId agent = c.role == Role::kPerformer ? q.performer : q.target;
    const std::string who = std::string(roleName(c.role)) + "." + perspective::abilityName(c.ability);
    const std::optional<Effort> e = constraintLevel(c, q, pe, te);
    if (!e) {
      // Nothing is harder than what the agent cannot do now (or than an object not named).
      r.cells.clear();
      const std::string& name = engine_.scene().agent(agent).name;
      beyond = q.object ? fmt::format("{} cannot {} the object now (beyond {}): no place is harder", name,
                                      perspective::abilityName(c.ability),
                                      effortLabel(h, c.ability, static_cast<Effort>(perspective::kMapLevels - 1)))
                        : "harder than now needs the task's object";
      r.reduction.push_back({who + "(harder than now)", 0});
      continue;
    }
    const Bitset& m = constraintMap(*spec, c, agent, *e, q.object);
    if (c.value)
      r.cells &= m;
    else
      r.cells.subtract(m);
    static constexpr const char* kRel[] = {"true", "false", "hidden", "harder"};
    const std::string label = who + "(" + effortLabel(h, c.ability, *e) +
                              (c.relation == Relation::kHarderThanNow ? " now" : "") +
                              ")=" + kRel[static_cast<int>(c.relation)];
    r.reduction.push_back({label, r.cells.count()});
  }
  if (r.cells.none()) {
    r.outcome.status = Status::kInfeasible;
    const std::string& last = r.reduction.back().constraint;
    r.outcome.failures.push_back(
        {"candidates",
         last,
         {{"cells", 0}},
         beyond.empty() ? "no place satisfies every constraint of " + q.task + " at these efforts" : beyond});
    return r;
  }
  r.outcome.status = Status::kExact;
  if (weigh) weighCandidates(r, *spec, q);
  return r;
}

void TaskEvaluator::weighCandidates(TaskResult& r, const TaskSpec& spec, const TaskQuery& q) {
  const auto& scene = engine_.scene();
  WeightContext w{engine_,
                  q,
                  r.performer_efforts,
                  r.target_efforts,
                  eyeOf(scene.agent(q.target)),
                  shoulderOf(scene.agent(q.target)),
                  shoulderOf(scene.agent(q.performer)),
                  std::nullopt};
  if (q.object) w.object_position = scene.entityAabb(*q.object).center();
  for (int l = 0; l < perspective::kMapLevels; ++l) {
    w.target_see[static_cast<std::size_t>(l)] = &baseMap(q.target, Ability::kSee, static_cast<Effort>(l));
    w.target_reach[static_cast<std::size_t>(l)] = &baseMap(q.target, Ability::kReach, static_cast<Effort>(l));
  }
  double total = 0.0;
  std::vector<std::pair<double, const Criterion*>> terms;
  for (const auto& [k, v] : spec.weights) {
    total += std::abs(v);
    terms.emplace_back(v, &criteria().at(k));
  }
  const auto& grid = engine_.grid();
  r.candidates.reserve(r.cells.count());
  r.cells.forEach([&](std::size_t cell) {
    Candidate c;
    c.cell = cell;
    c.xyz = grid.center(cell);
    for (const auto& [v, fn] : terms) c.weight += v * (*fn)(w, cell, c.xyz);
    if (total > 0) c.weight /= total;
    if (grid.supportCells().test(cell) && grid.supportOwner(cell) != perspective::WorkspaceGrid::kFree)
      c.support = EntityId(static_cast<std::uint32_t>(grid.supportOwner(cell)));
    r.candidates.push_back(c);
  });
  std::stable_sort(r.candidates.begin(), r.candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.weight > b.weight; });
  if (params_.max_candidates && r.candidates.size() > params_.max_candidates)
    r.candidates.resize(params_.max_candidates);
}

TaskResult TaskEvaluator::leastEffort(const TaskQuery& q, const perspective::EffortCapLevels& pcap,
                                      const perspective::EffortCapLevels& tcap, EffortCriterion criterion) {
  const int kp = maxStep(pcap), kt = maxStep(tcap);
  std::vector<std::pair<int, int>> order;  // (performer step, target step)
  for (int a = 0; a <= kp; ++a)
    for (int b = 0; b <= kt; ++b) order.emplace_back(a, b);
  std::stable_sort(order.begin(), order.end(), [&](const auto& x, const auto& y) {
    switch (criterion) {
      case EffortCriterion::kMinTarget: return std::tie(x.second, x.first) < std::tie(y.second, y.first);
      case EffortCriterion::kMinPerformer: return std::tie(x.first, x.second) < std::tie(y.first, y.second);
      case EffortCriterion::kBalance: break;
    }
    const int mx = std::max(x.first, x.second), my = std::max(y.first, y.second);
    return std::make_tuple(mx, x.first + x.second, x.second) < std::make_tuple(my, y.first + y.second, y.second);
  });
  TaskResult last;
  for (const auto& [a, b] : order) {
    last = evaluate(q, effortsAtStep(a), effortsAtStep(b), false);
    if (last.outcome.status == Status::kInvalidInput) return last;
    if (last.outcome.status == Status::kExact) {
      weighCandidates(last, *library_.find(q.task), q);
      return last;
    }
  }
  if (order.empty()) {
    last.task = q.task;
    last.performer = q.performer;
    last.target = q.target;
    last.object = q.object;
  }
  last.outcome.status = Status::kInfeasible;
  last.outcome.failures.clear();
  last.outcome.failures.push_back({"effort loop",
                                   "caps",
                                   {{"tried", static_cast<std::int64_t>(order.size())}},
                                   "no effort pair within the caps gives a place for " + q.task + " (" +
                                       std::to_string(order.size()) + " pairs tried)"});
  return last;
}

std::size_t TaskEvaluator::scalarCount(const TaskQuery& q, const AgentEfforts& pe, const AgentEfforts& te) {
  const TaskSpec* spec = library_.find(q.task);
  if (!spec) return 0;
  std::vector<std::pair<const Bitset*, bool>> maps;
  for (const auto& c : spec->constraints) {
    const AgentId agent = c.role == Role::kPerformer ? q.performer : q.target;
    const std::optional<Effort> e = constraintLevel(c, q, pe, te);
    if (!e) return 0;
    maps.emplace_back(&constraintMap(*spec, c, agent, *e, q.object), c.value);
  }
  const Bitset& domain = spec->domain == TaskDomain::kSupport ? support_ : free_;
  std::size_t n = 0;
  for (std::size_t cell = 0; cell < domain.size(); ++cell) {
    if (!domain.test(cell)) continue;
    bool ok = true;
    for (const auto& [m, v] : maps)
      if (m->test(cell) != v) {
        ok = false;
        break;
      }
    n += ok;
  }
  return n;
}

}  // namespace manava::affordance
