// Incremental update() equals a fresh full computation over 2,000 random edits on scenes with
// nested, touching and enclosed objects: objects moved into and onto others, nudged within their
// cells, heads turned, agents moved. Everything is compared: owners, state bits, maps, object
// verdicts with occluders and obstructors, least efforts with hands and blockers.
#include <gtest/gtest.h>

#include <cstdlib>

#include "manava/core/random.h"
#include "manava/perspective/accuracy.h"
#include "manava/perspective/perspective_engine.h"
#include "test_util.h"

namespace manava::perspective {
namespace {

/// First difference between two engines ("" when none).
std::string difference(const PerspectiveEngine& a, const PerspectiveEngine& b) {
  if (a.grid().owners() != b.grid().owners()) return "grid owners";
  for (std::size_t i = 0; i < a.agents().size(); ++i) {
    const AgentPerspective& x = a.agents()[i];
    const AgentPerspective& y = b.agents()[i];
    const std::string who = "agent " + std::to_string(i) + " ";
    if (x.states.size() != y.states.size()) return who + "states";
    for (std::size_t k = 0; k < x.see.size(); ++k) {
      if (!(x.see[k].visible == y.see[k].visible) || !(x.see[k].occluded == y.see[k].occluded))
        return who + "see bits " + std::to_string(k);
      for (std::size_t e = 0; e < x.see[k].objects.size(); ++e) {
        const ObjectSee &p = x.see[k].objects[e], &q = y.see[k].objects[e];
        if (p.status != q.status || p.occluders != q.occluders || p.score != q.score ||
            p.visible_cells != q.visible_cells || p.fov_fraction != q.fov_fraction)
          return who + "see object " + std::to_string(e) + " in state " + std::to_string(k);
      }
    }
    for (std::size_t k = 0; k < x.reach.size(); ++k)
      for (std::size_t h = 0; h < x.reach[k].reachable.size(); ++h) {
        if (!(x.reach[k].reachable[h] == y.reach[k].reachable[h]) ||
            !(x.reach[k].obstructed[h] == y.reach[k].obstructed[h]))
          return who + "reach bits " + std::to_string(k);
        for (std::size_t e = 0; e < x.reach[k].objects[h].size(); ++e) {
          const ObjectReach &p = x.reach[k].objects[h][e], &q = y.reach[k].objects[h][e];
          if (p.status != q.status || p.obstructors != q.obstructors || p.reachable_cells != q.reachable_cells ||
              p.distance != q.distance)
            return who + "reach object " + std::to_string(e) + " in state " + std::to_string(k);
        }
      }
    for (int L = 0; L < kMapLevels; ++L)
      if (!(x.see_maps[static_cast<std::size_t>(L)] == y.see_maps[static_cast<std::size_t>(L)]) ||
          !(x.reach_maps[static_cast<std::size_t>(L)] == y.reach_maps[static_cast<std::size_t>(L)]))
        return who + "maps";
    for (std::size_t e = 0; e < x.least.size(); ++e)
      for (int ab = 0; ab < 2; ++ab) {
        const LeastEffort &p = x.least[e][static_cast<std::size_t>(ab)], &q = y.least[e][static_cast<std::size_t>(ab)];
        if (p.effort != q.effort || p.state != q.state || p.hands != q.hands || p.blockers != q.blockers ||
            p.score != q.score)
          return who + "least effort of entity " + std::to_string(e);
      }
  }
  return "";
}

TEST(Incremental, EqualsFullOverTwoThousandRandomEdits) {
  int edits = 0;
  for (std::uint64_t seed = 1; edits < 2000; ++seed) {
    world::Scene s = test::sceneFromText(randomPerspectiveScene(100 + seed, 0.1));
    PerspectiveEngine inc(s);
    inc.computeAll();
    const auto objs = inc.objects();
    Rng rng(seed);
    for (int k = 0; k < 100 && !objs.empty(); ++k, ++edits) {
      SceneChange ch;
      const int kind = rng.uniformInt(0, 9);
      const EntityId o = objs[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(objs.size()) - 1))];
      Pose X = s.entity(o).X_WE;
      if (kind <= 3) {  // into / onto another object
        const EntityId other = objs[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(objs.size()) - 1))];
        const Aabb b = s.entityAabb(other);
        X.translation() = b.center() + Vec3(0, 0, rng.uniform(-0.5, 0.7) * (b.max.z() - b.min.z()));
        ch.moved_entities.push_back(o);
      } else if (kind <= 6) {  // a nudge (often within the same cells) or a jump on the table
        X.translation() += kind == 6
                               ? Vec3(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), 0)
                               : Vec3(rng.uniform(-0.01, 0.01), rng.uniform(-0.01, 0.01), rng.uniform(-0.005, 0.005));
        ch.moved_entities.push_back(o);
      } else if (kind <= 8) {
        const AgentId a(static_cast<std::uint32_t>(rng.uniformInt(0, static_cast<int>(s.agents().size()) - 1)));
        const bool human = s.agent(a).isHuman();
        if (!s.setAgentJoint(a, human ? "neck_pan" : "head_pan", rng.uniform(-0.6, 0.6))) continue;
        ch.head_turned.push_back(a);
      } else {
        const AgentId a(static_cast<std::uint32_t>(rng.uniformInt(0, static_cast<int>(s.agents().size()) - 1)));
        Pose B = s.agent(a).X_WB;
        B.translation() += Vec3(rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05), 0);
        s.setAgentBase(a, B);
        ch.moved_agents.push_back(a);
      }
      if (!ch.moved_entities.empty()) s.setEntityPose(o, X);
      inc.update(ch);
      PerspectiveEngine full(s);
      full.computeAll();
      const std::string d = difference(inc, full);
      ASSERT_EQ(d, "") << "scene seed " << 100 + seed << " edit " << k << " kind " << kind;
    }
  }
  EXPECT_GE(edits, 2000);
}

}  // namespace
}  // namespace manava::perspective
