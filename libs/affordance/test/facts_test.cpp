// Affordance facts in the situation layer's fact store, checked against the direct affordance
// queries and independently (per-state maps, arm-length geometry, a brute-force grasp collision
// test); taking an object from another agent's hand (a simultaneously compatible grasp pair,
// re-checked by sampling the two hands' boxes).
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <set>

#include "independent_checks.h"
#include "manava/affordance/affordance_facts.h"
#include "manava/situation/fact_store.h"
#include "manava/world/scene_loader.h"
#include "manava_build_paths.h"

namespace manava::affordance {
namespace {
using checks::stateUnion;
using checks::withinArmLength;

using perspective::Ability;
using perspective::Effort;

std::filesystem::path cacheDir() { return std::filesystem::temp_directory_path() / "manava_affordance_facts_test"; }

world::Scene defaultScene() {
  return world::loadScene(std::string(MANAVA_DATA_DIR) + "/scenes/table-two-humans-pr2.yaml");
}

// The detail "key=value" of a fact, or "".
std::string detail(const situation::Fact& f, const std::string& key) {
  for (const auto& d : f.details)
    if (d.rfind(key + "=", 0) == 0) return d.substr(key.size() + 1);
  return "";
}

Effort reachLevel(const perspective::EffortHierarchy& h, const std::string& name) {
  Effort e = Effort::kNoPossibleKnown;
  EXPECT_TRUE(h.parse(Ability::kReach, name, e)) << name;
  return e;
}
Effort seeLevel(const perspective::EffortHierarchy& h, const std::string& name) {
  Effort e = Effort::kNoPossibleKnown;
  EXPECT_TRUE(h.parse(Ability::kSee, name, e)) << name;
  return e;
}

// Points filling an oriented box (n per side), world frame.
std::vector<Vec3> boxPoints(const Pose& X_WB, const Vec3& size, int n) {
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Vec3 s((i + 0.5) / n - 0.5, (j + 0.5) / n - 0.5, (k + 0.5) / n - 0.5);
        pts.push_back(X_WB * Vec3(s.cwiseProduct(size)));
      }
  return pts;
}
bool insideBox(const Pose& X_WB, const Vec3& size, const Vec3& p) {
  const Vec3 l = X_WB.inverse() * p;
  return (l.array().abs() <= 0.5 * size.array()).all();
}

struct FactsFixture {
  world::Scene scene;
  std::unique_ptr<perspective::PerspectiveEngine> engine;
  std::unique_ptr<ObjectDatabase> db;
  std::unique_ptr<TaskEvaluator> ev;
  situation::FactStore store;
  explicit FactsFixture(world::Scene s, GraspParams gp = {}) : scene(std::move(s)) {
    engine = std::make_unique<perspective::PerspectiveEngine>(scene);
    engine->computeAll();
    db = std::make_unique<ObjectDatabase>(cacheDir(), MANAVA_DATA_DIR, gp);
    ev = std::make_unique<TaskEvaluator>(*engine);
  }
  std::vector<situation::Fact> facts(const std::string& predicate, const std::string& subject = "") const {
    situation::FactQuery q;
    q.owner = situation::kRobotOwner;
    q.predicate = predicate;
    q.subject = subject;
    return store.query(q);
  }
};

// Every fact equals the direct query (agentAffordances, leastEffort), both ways; task facts are
// re-checked by the per-cell scalar count, the per-state maps and arm-length geometry, and the
// least effort by one target step less being empty.
TEST(AffordanceFacts, FactsMatchTheDirectQueriesAndIndependentChecks) {
  FactsFixture f(defaultScene());
  const auto& e = *f.engine;
  const auto& h = e.hierarchy();
  const AffordanceParams params;
  const AffordanceFactsRequest req;
  const int changes = writeFacts(f.store, affordanceFacts(e, *f.db, params, *f.ev, req), 0.0);
  EXPECT_GT(changes, 0);
  std::size_t total = 0;
  for (std::size_t ai = 0; ai < f.scene.agents().size(); ++ai) {
    const AgentId a(static_cast<std::uint32_t>(ai));
    const std::string& name = f.scene.agent(a).name;
    const AgentAffordances aff = agentAffordances(e, *f.db, a, params);
    // Agent–object: canTake / canPoint / canCarry exactly where the direct query says so.
    std::set<std::string> take, point, carry;
    for (const auto& o : aff.objects) {
      const std::string& obj = f.scene.entity(o.object).name;
      if (o.take) take.insert(obj + "=" + h.name(Ability::kReach, o.reach));
      if (o.point) point.insert(obj + "=" + h.name(Ability::kSee, o.see));
      if (o.carry) carry.insert(obj);
    }
    std::set<std::string> ftake, fpoint, fcarry;
    for (const auto& fact : f.facts("canTake", name)) {
      ftake.insert(fact.key.target + "=" + std::get<std::string>(fact.value));
      // Independent: the object's cells meet the per-state reach union at the effort, it is seen
      // in some see state up to the see effort, and the witness grasp's hand boxes touch no
      // furniture or object by a brute-force FCL test against every entity.
      const EntityId obj = *f.scene.findEntity(fact.key.target);
      const Bitset reach = stateUnion(e, a, Ability::kReach, reachLevel(h, std::get<std::string>(fact.value)));
      EXPECT_TRUE((e.grid().cellsOf(obj) & reach).any()) << fact.key.text();
      const int gi = std::stoi(detail(fact, "grasp"));
      const std::string hand = handNameOf(f.scene.agent(a));
      const auto& props = f.db->get(f.scene.entity(obj).shape, hand, f.scene.name + "." + fact.key.target);
      const Grasp& g = props.grasps.at(static_cast<std::size_t>(gi));
      const HandModel& hm = f.db->hand(hand);
      const auto boxes = handBoxes(hm, hm.modes.at(g.mode), g.opening, g.depth);
      for (std::size_t k = 0; k < f.scene.entities().size(); ++k) {
        const auto& other = f.scene.entities()[k];
        if (k == obj.value() || other.kind == world::EntityKind::Agent) continue;
        const ObjectGeometry geom(other.shape);
        EXPECT_FALSE(geom.collides(boxes, other.X_WE.inverse() * f.scene.entity(obj).X_WE * g.X_OG))
            << fact.key.text() << " grasp " << gi << " hits " << other.name;
      }
    }
    for (const auto& fact : f.facts("canPoint", name))
      fpoint.insert(fact.key.target + "=" + std::get<std::string>(fact.value));
    for (const auto& fact : f.facts("canCarry", name)) fcarry.insert(fact.key.target);
    EXPECT_EQ(ftake, take) << name;
    EXPECT_EQ(fpoint, point) << name;
    EXPECT_EQ(fcarry, carry) << name;
    // Object–agent: canPutOnto cells equal a per-cell count over support cells of the entity in
    // the per-state reach union at the effort (not the cumulative map placesFor uses).
    for (const char* pred : {"canPutOnto", "canPutInto"})
      for (const auto& fact : f.facts(pred, name)) {
        const EntityId ent = *f.scene.findEntity(fact.key.target);
        const Effort lvl = reachLevel(h, std::get<std::string>(fact.value));
        auto placesWithin = [&](Effort level) {
          const Bitset reach = stateUnion(e, a, Ability::kReach, level);
          std::size_t n = 0;
          for (std::size_t c = 0; c < e.grid().cellCount(); ++c) {
            const bool place = std::string(pred) == "canPutOnto"
                                   ? e.grid().supportOwner(c) == static_cast<std::int32_t>(ent.value())
                                   : e.grid().openSideCellsOf(ent).test(c);
            n += place && reach.test(c);
          }
          return n;
        };
        EXPECT_EQ(std::to_string(placesWithin(lvl)), detail(fact, "cells")) << fact.key.text();
        if (lvl > Effort::kLimb) {
          EXPECT_EQ(placesWithin(static_cast<Effort>(static_cast<int>(lvl) - 1)), 0u)
              << fact.key.text() << " not least";
        }
      }
    // Agent–agent: one fact per feasible (task, target), equal to the loop's answer.
    for (const auto& spec : f.ev->library().tasks) {
      const auto facts = f.facts(taskPredicate(spec.name), name);
      std::size_t feasible = 0;
      for (std::size_t bi = 0; bi < f.scene.agents().size(); ++bi) {
        const AgentId b(static_cast<std::uint32_t>(bi));
        if (b == a) continue;
        const TaskQuery q{spec.name, a, b, std::nullopt};
        const TaskResult r = f.ev->leastEffort(q, e.agent(a).caps, e.agent(b).caps, req.criterion);
        const situation::Fact* fact = nullptr;
        for (const auto& x : facts)
          if (x.key.target == f.scene.agent(b).name) fact = &x;
        if (r.outcome.status != Status::kExact) {
          EXPECT_EQ(fact, nullptr) << spec.name << " " << name << "->" << f.scene.agent(b).name;
          continue;
        }
        ++feasible;
        ASSERT_NE(fact, nullptr) << spec.name << " " << name << "->" << f.scene.agent(b).name;
        EXPECT_EQ(std::get<std::string>(fact->value), h.name(Ability::kReach, r.performer_efforts.reach));
        const AgentEfforts pe{seeLevel(h, detail(*fact, "performer.see")),
                              reachLevel(h, detail(*fact, "performer.reach"))};
        const AgentEfforts te{seeLevel(h, detail(*fact, "target.see")), reachLevel(h, detail(*fact, "target.reach"))};
        // Independent count by the per-cell scalar loop at the fact's efforts.
        EXPECT_EQ(std::to_string(f.ev->scalarCount(q, pe, te)), detail(*fact, "candidates")) << fact->key.text();
        // The target's least: one target step lower (same performer step) has no place.
        const int kt = static_cast<int>(te.see);
        if (kt > 0) {
          EXPECT_EQ(f.ev->scalarCount(q, pe, effortsAtStep(kt - 1)), 0u) << fact->key.text() << " not least";
        }
        // Give's best candidate: in both agents' per-state reach and within arm's length.
        if (spec.name == "give") {
          const Vec3 best = r.candidates.front().xyz;
          EXPECT_EQ(detail(*fact, "best").empty(), false);
          const std::size_t cell = r.candidates.front().cell;
          EXPECT_TRUE(stateUnion(e, a, Ability::kReach, pe.reach).test(cell));
          EXPECT_TRUE(stateUnion(e, b, Ability::kReach, te.reach).test(cell));
          EXPECT_TRUE(withinArmLength(e, a, pe.reach, best));
          EXPECT_TRUE(withinArmLength(e, b, te.reach, best));
        }
      }
      EXPECT_EQ(facts.size(), feasible) << spec.name << " " << name;
      total += facts.size();
    }
  }
  EXPECT_GT(total, 0u);
  std::printf("affordance facts: %zu held, %d changes; agent-agent facts %zu\n", f.store.current().size(), changes,
              total);
  // Writing the same groups again changes nothing; a moved object closes facts that stopped holding.
  EXPECT_EQ(writeFacts(f.store, affordanceFacts(e, *f.db, params, *f.ev, req), 1.0), 0);
  situation::FactKey take{situation::kRobotOwner, "pr2", "canTake", "bottle", ""};
  ASSERT_NE(f.store.find(take), nullptr);
  world::Scene moved = f.scene;
  moved.setEntityPose(*moved.findEntity("bottle"), makePose(Vec3(1.3, -1.3, 0.125)));  // on the floor, far off
  perspective::PerspectiveEngine me(moved);
  me.computeAll();
  TaskEvaluator mev(me);
  EXPECT_GT(writeFacts(f.store, affordanceFacts(me, *f.db, params, mev, req), 2.0), 0);
  EXPECT_EQ(f.store.find(take), nullptr);
  bool closed = false;
  for (const auto& h : f.store.history()) closed |= h.key == take && h.until == 2.0;
  EXPECT_TRUE(closed);
}

// Take from another agent's hand: human2 holds the bottle out over the table in its right hand;
// the other agents can take it only with a grasp simultaneously compatible with human2's (Eq. 7.5),
// re-checked by sampling the two hands' boxes; the fact names human2's hand as the source.
TEST(AffordanceFacts, TakeFromAnotherAgentsHand) {
  world::Scene scene = defaultScene();
  const AgentId h2 = *scene.findAgent("human2");
  const EntityId bottle = *scene.findEntity("bottle");
  ASSERT_TRUE(scene.setAgentJoint(h2, "r_shoulder_pitch", deg2rad(95)));
  const auto& arm = scene.agent(h2).model->semantics.arms.at(0);
  ASSERT_EQ(arm.side, "right");
  const Pose X_WH = scene.agent(h2).X_WL.at(static_cast<std::size_t>(arm.hand_link));
  // Upright, beside the palm (the hand link's y axis is its thickness), touching it, held at its
  // lower part (the palm 6 cm below the bottle's centre) as one offers a bottle.
  const Vec3 n = X_WH.linear().col(1);
  const Vec3 c = X_WH.translation() + 0.035 * n + 0.0175 * n + Vec3(0, 0, 0.06);
  scene.setEntityPose(bottle, makePose(c));
  const auto held = heldObjects(scene);
  ASSERT_TRUE(held.at(bottle.value()).has_value()) << "bottle at " << c.transpose();
  EXPECT_EQ(held[bottle.value()]->agent, h2);
  EXPECT_EQ(held[bottle.value()]->arm, 0);

  // The default 80 best grasps of a cylinder all lie around its middle (quality favours the centre
  // of mass); a hand-over needs grasps along the whole bottle, as for the mustard bottle test.
  GraspParams gp;
  gp.max_grasps = 400;
  FactsFixture f(scene, gp);
  const AffordanceParams params;
  int taken = 0;
  for (const char* who : {"pr2", "human1"}) {
    const AgentId a = *f.scene.findAgent(who);
    const AgentAffordances aff = agentAffordances(*f.engine, *f.db, a, params);
    const ObjectAffordance* o = nullptr;
    for (const auto& x : aff.objects)
      if (x.object == bottle) o = &x;
    ASSERT_NE(o, nullptr);
    ASSERT_TRUE(o->holder.has_value()) << who;
    EXPECT_EQ(*o->holder, h2);
    std::printf("take from human2's hand: %s take %d see %s reach %s grasp %d holder grasp %d%s%s\n", who, o->take,
                f.engine->hierarchy().name(Ability::kSee, o->see).c_str(),
                f.engine->hierarchy().name(Ability::kReach, o->reach).c_str(), o->grasp, o->holder_grasp,
                o->why_not.empty() ? "" : " why not: ", o->why_not.empty() ? "" : o->why_not.front().c_str());
    ASSERT_GE(o->holder_grasp, 0) << who;
    // The matched hold grasp: its hand link lies within hold_match of human2's hand link.
    const HandModel& hh = f.db->hand("human");
    const auto& hprops = f.db->get(f.scene.entity(bottle).shape, "human", f.scene.name + ".bottle");
    const Grasp& gh = hprops.grasps[static_cast<std::size_t>(o->holder_grasp)];
    const Pose X_WO = f.scene.entity(bottle).X_WE;
    EXPECT_LE((X_WO * handLinkPose(hh, gh).translation() - X_WH.translation()).norm(), params.hold_match + 1e-9);
    if (o->grasp < 0) continue;
    // Independent check of Eq. 7.5: no sampled point of one hand's boxes lies in the other's
    // (the holder's boxes grown by the hand clearance less a sampling margin).
    const std::string hand = handNameOf(f.scene.agent(a));
    const HandModel& ha = f.db->hand(hand);
    const Grasp& ga = f.db->get(f.scene.entity(bottle).shape, hand, f.scene.name + ".bottle")
                          .grasps[static_cast<std::size_t>(o->grasp)];
    const auto ba = handBoxes(ha, ha.modes.at(ga.mode), ga.opening, ga.depth);
    const auto bh = handBoxes(hh, hh.modes.at(gh.mode), gh.opening, gh.depth);
    for (const auto& x : ba)
      for (const auto& y : bh) {
        const Pose X_OX = ga.X_OG * x.X_GB, X_OY = gh.X_OG * y.X_GB;
        for (const Vec3& p : boxPoints(X_OX, x.size, 7)) EXPECT_FALSE(insideBox(X_OY, y.size, p)) << who;
        for (const Vec3& p : boxPoints(X_OY, y.size, 7)) EXPECT_FALSE(insideBox(X_OX, x.size, p)) << who;
      }
    taken += o->take;
    EXPECT_EQ(o->take, std::string(who) == "pr2") << who;
    if (o->take) {
      writeFacts(f.store, agentFacts(aff, *f.engine), 0.0);
      const auto facts = f.facts("canTake", who);
      const situation::Fact* fact = nullptr;
      for (const auto& x : facts)
        if (x.key.target == "bottle") fact = &x;
      ASSERT_NE(fact, nullptr);
      EXPECT_EQ(detail(*fact, "from"), "human2.right_hand");
    }
  }
  // The PR2 reaches the bottle with its arm now and has a compatible grasp; human1, across the
  // table corner, reaches it at no maintained effort.
  EXPECT_EQ(taken, 1);
  // human2 itself does not "take" what it already holds.
  const AgentAffordances own = agentAffordances(*f.engine, *f.db, h2, params);
  for (const auto& o : own.objects)
    if (o.object == bottle) {
      EXPECT_FALSE(o.take);
      EXPECT_FALSE(o.holder.has_value());
    }
}

TEST(AffordanceFacts, TaskPredicates) {
  EXPECT_EQ(taskPredicate("give"), "canGive");
  EXPECT_EQ(taskPredicate("make-accessible"), "canMakeAccessible");
  EXPECT_EQ(taskPredicate("hide-away"), "canHideAway");
  const auto all = affordancePredicates();
  EXPECT_NE(std::find(all.begin(), all.end(), "canPutOnto"), all.end());
  EXPECT_NE(std::find(all.begin(), all.end(), "canShow"), all.end());
}

}  // namespace
}  // namespace manava::affordance
