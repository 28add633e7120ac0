// Agent–agent task candidates (Eq. 5.5) and the least-effort loop (§5.3) on the thesis scenes:
// S12 (PR2 gives to a human capped at Arm_Torso), S13 (candidate counts on the face-to-face
// scene), independent re-checks of hide (rays from the target's eyes) and give (reach geometry
// and per-state maps), the no-solution case that the loop solves when the target's cap is raised.
#include "manava/affordance/tasks.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "../src/geometry_internal.h"
#include "independent_checks.h"
#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/core/random.h"
#include "manava/perspective/map_algebra.h"
#include "manava/world/raycast.h"
#include "manava/world/scene_loader.h"
#include "manava_build_paths.h"

namespace manava::affordance {
namespace {
using checks::stateUnion;
using checks::withinArmLength;

using perspective::Ability;
using perspective::Effort;
using perspective::EffortCapLevels;

struct Fixture {
  world::Scene scene;
  std::unique_ptr<perspective::PerspectiveEngine> engine;
  explicit Fixture(const std::string& file)
      : scene(world::loadScene(std::string(MANAVA_DATA_DIR) + "/scenes/" + file)) {
    engine = std::make_unique<perspective::PerspectiveEngine>(scene);
    engine->computeAll();
  }
  AgentId agent(const std::string& n) const { return *scene.findAgent(n); }
  EntityId entity(const std::string& n) const { return *scene.findEntity(n); }
};

Fixture& s13() {
  static Fixture f("s13-fig5.8-hrp2-human-bottle.yaml");
  return f;
}
Fixture& defaultScene() {
  static Fixture f("table-two-humans-pr2.yaml");
  return f;
}

TEST(Tasks, LibraryHasTheSixBasicTasks) {
  const auto& lib = defaultTaskLibrary();
  for (const char* n : {"give", "show", "hide", "make-accessible", "put-away", "hide-away"})
    EXPECT_NE(lib.find(n), nullptr) << n;
}

TEST(Tasks, BadTaskFilesAreRejectedWithKeyAndLine) {
  const auto& h = perspective::defaultEffortHierarchy();
  const std::string dir = ::testing::TempDir();
  auto write = [&](const std::string& name, const std::string& text) {
    writeFileAtomic(dir + "/" + name, text);
    return dir + "/" + name;
  };
  const std::string base = "tasks:\n  t:\n    domain: free\n    kind: cooperative\n    constraints:\n";
  EXPECT_THROW(loadTaskLibrary(write("a.yaml", base + "      - {agent: target, ability: see, value: true, effort: "
                                                      "Arm_Torso}\n"),
                               h),
               InputError);  // Arm_Torso is a reach level, not a see level
  EXPECT_THROW(loadTaskLibrary(write("b.yaml", base + "      - {agent: judge, ability: see, value: true}\n"), h),
               InputError);
  // hidden is a see relation; harder takes no effort (the object's level now).
  EXPECT_THROW(loadTaskLibrary(write("h.yaml", base + "      - {agent: target, ability: reach, value: hidden}\n"), h),
               InputError);
  EXPECT_THROW(loadTaskLibrary(write("k.yaml", base + "      - {agent: target, ability: reach, value: harder, effort: "
                                                      "Arm}\n"),
                               h),
               InputError);
  EXPECT_THROW(loadTaskLibrary(write("c.yaml", base + "      - {agent: target, ability: see, value: true}\n"
                                                      "    weights: {beauty: 1}\n"),
                               h),
               InputError);
  try {
    loadTaskLibrary(write("d.yaml", base + "      - {agent: target, ability: smell, value: true}\n"), h);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ability"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(":6:"), std::string::npos) << e.what();
  }
}

// S12 (Fig. 5.6/5.7): PR2 gives to a human (human2, at the table's side next to the PR2; human1
// across the table is out of the PR2's reach without displacement) whose desired effort is at
// most Arm_Torso: every
// candidate is seen and reached by both at the efforts reported, and the counts agree with a
// per-cell scalar evaluation.
TEST(Tasks, S12Pr2GivesToHumanCappedAtArmTorso) {
  Fixture& f = defaultScene();
  TaskEvaluator ev(*f.engine);
  const TaskQuery q{"give", f.agent("pr2"), f.agent("human2"), std::nullopt};
  const EffortCapLevels human_cap{Effort::kLimbTorso, Effort::kLimbTorso};
  const TaskResult r = ev.leastEffort(q, EffortCapLevels{}, human_cap, EffortCriterion::kMinTarget);
  ASSERT_EQ(r.outcome.status, Status::kExact) << (r.outcome.failures.empty() ? "" : r.outcome.failures[0].message);
  EXPECT_LE(r.target_efforts.reach, Effort::kLimbTorso);
  EXPECT_LE(r.target_efforts.see, Effort::kLimbTorso);
  const auto& e = *f.engine;
  const Bitset hs = e.map(q.target, Ability::kSee, r.target_efforts.see);
  const Bitset hr = e.map(q.target, Ability::kReach, r.target_efforts.reach);
  const Bitset ps = e.map(q.performer, Ability::kSee, r.performer_efforts.see);
  const Bitset pr = e.map(q.performer, Ability::kReach, r.performer_efforts.reach);
  ASSERT_FALSE(r.candidates.empty());
  for (const auto& c : r.candidates) {
    EXPECT_TRUE(hs.test(c.cell) && hr.test(c.cell) && ps.test(c.cell) && pr.test(c.cell));
    EXPECT_FALSE(e.grid().occupied().test(c.cell));
  }
  for (std::size_t i = 1; i < r.candidates.size(); ++i) EXPECT_GE(r.candidates[i - 1].weight, r.candidates[i].weight);
  EXPECT_EQ(r.candidates.size(), ev.scalarCount(q, r.performer_efforts, r.target_efforts));
  // The least effort really is least: one target step lower (at the same performer step) is empty.
  if (r.target_efforts.see > Effort::kNone) {
    const int k = static_cast<int>(r.target_efforts.see) - 1;
    EXPECT_EQ(ev.evaluate(q, r.performer_efforts, effortsAtStep(k), false).outcome.status, Status::kInfeasible);
  }
}

// Give candidates lie within both agents' reach, by the per-state maps and by arm-length geometry.
TEST(Tasks, EveryGiveCandidateIsWithinBothAgentsReach) {
  Fixture& f = s13();
  TaskEvaluator ev(*f.engine);
  const TaskQuery q{"give", f.agent("hrp2"), f.agent("human"), std::nullopt};
  const TaskResult r = ev.leastEffort(q, EffortCapLevels{}, EffortCapLevels{}, EffortCriterion::kMinTarget);
  ASSERT_EQ(r.outcome.status, Status::kExact);
  const Bitset hr = stateUnion(*f.engine, q.target, Ability::kReach, r.target_efforts.reach);
  const Bitset pr = stateUnion(*f.engine, q.performer, Ability::kReach, r.performer_efforts.reach);
  for (const auto& c : r.candidates) {
    EXPECT_TRUE(hr.test(c.cell) && pr.test(c.cell));
    EXPECT_TRUE(withinArmLength(*f.engine, q.target, r.target_efforts.reach, c.xyz));
    EXPECT_TRUE(withinArmLength(*f.engine, q.performer, r.performer_efforts.reach, c.xyz));
  }
}

// Every hide candidate is hidden from every see-state eye of the target up to the effort used,
// re-checked with Embree rays against the true shapes (not the grid): the line of sight from that
// eye to the cell — the segment to the cell centre, or a tube of one cell around it (the grid's
// resolution: a voxelised occluder reaches up to a cell beyond its surface) — meets an occluder
// before the candidate's own cell,
// or the cell is outside that state's field of view (ambiguity 19). Cells the engine marks neither
// visible nor occluded inside the field of view (no ray of its fan reached them), and cells it
// marks occluded with a clear line of sight both in the shapes and in the grid, are counted,
// printed and must stay under 5 % of the checks (a perspective-engine matter, reported). Default scene: PR2 hides the
// tape (3 cm high) from human1.
struct HideCheck {
  std::size_t candidates = 0;
  int centre = 0, tube = 0, out_of_view = 0, unsampled = 0, disagree = 0, checks = 0;
};

HideCheck checkHide(Fixture& f, const TaskQuery& q) {
  HideCheck out;
  TaskEvaluator ev(*f.engine);
  const TaskResult r = ev.leastEffort(q, EffortCapLevels{}, EffortCapLevels{}, EffortCriterion::kMinTarget);
  EXPECT_EQ(r.outcome.status, Status::kExact);
  out.candidates = r.candidates.size();
  const world::RayCaster rays(f.scene);
  const auto& sem = f.scene.agent(q.target).model->semantics;
  const EntityId self = f.scene.agent(q.target).entity;
  const double cell = f.engine->grid().cell();
  const auto& ap = f.engine->agent(q.target);
  int centre = 0, tube = 0, out_of_view = 0, unsampled = 0, disagree = 0, checks = 0;
  for (const auto& c : r.candidates) {
    for (std::size_t si = 0; si < ap.see_states.size(); ++si) {
      const auto& st = ap.states[static_cast<std::size_t>(ap.see_states[si])];
      if (st.spec->level > r.target_efforts.see) continue;
      ++checks;
      const Vec3 eye = st.X_WE.translation();
      const Vec3 d = c.xyz - eye;
      const Vec3 local = st.X_WE.linear().transpose() * d;
      const bool in_view = local.x() > 0 && std::abs(local.y() / local.x()) <= std::tan(0.5 * sem.fov_h) &&
                           std::abs(local.z() / local.x()) <= std::tan(0.5 * sem.fov_v);
      if (!in_view) {
        ++out_of_view;
        continue;
      }
      const Vec3 u = d.normalized();
      const Vec3 a = u.cross(std::abs(u.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX()).normalized(), b = u.cross(a);
      bool hit_centre = false, hit_tube = false;
      std::vector<Vec3> offsets = {Vec3::Zero()};
      for (int k = 0; k < 8; ++k) offsets.push_back(cell * (std::cos(k * kPi / 4) * a + std::sin(k * kPi / 4) * b));
      for (const Vec3& off : offsets) {
        world::Ray ray;
        ray.origin = (eye + off).cast<float>();
        ray.direction = u.cast<float>();
        ray.t_max = static_cast<float>(d.norm() - cell);
        const bool hit = rays.cast(ray, self).hit();
        if (off.isZero()) hit_centre = hit;
        hit_tube |= hit;
      }
      centre += hit_centre;
      tube += hit_tube && !hit_centre;
      const bool engine_unsampled = !ap.see[si].occluded.test(c.cell);
      if (!hit_tube && engine_unsampled) {
        ++unsampled;
        continue;
      }
      // The engine marked it occluded, yet neither the true shapes nor the grid cells on the line of
      // sight hold an occluder: a disagreement of the engine's ray fan, counted and kept rare.
      bool grid_blocked = false;
      perspective::marchSegment(f.engine->grid(), eye, d, 1.0, [&](std::size_t idx, double) {
        const auto o = f.engine->grid().owner(idx);
        grid_blocked |= idx != c.cell && o >= 0 && static_cast<std::uint32_t>(o) != self.value();
        return !grid_blocked;
      });
      if (!hit_tube && !grid_blocked) {
        ++disagree;
        std::printf("hide: engine occluded, line of sight clear: cell %zu at (%.3f %.3f %.3f) from %s\n", c.cell,
                    c.xyz.x(), c.xyz.y(), c.xyz.z(), st.spec->code.c_str());
        continue;
      }
      EXPECT_TRUE(hit_tube) << "cell " << c.cell << " at " << c.xyz.transpose() << " seen from state " << st.spec->code
                            << " (the grid holds an occluder on the line, the shapes do not)";
    }
  }
  std::printf(
      "hide %s: %zu candidates, %d eye checks: %d occluded on the centre ray, %d more within one cell, %d outside "
      "the field of view, %d unsampled by the engine's ray fan, %d engine-only occlusions\n",
      f.scene.name.c_str(), r.candidates.size(), checks, centre, tube, out_of_view, unsampled, disagree);
  out.centre = centre, out.tube = tube, out.out_of_view = out_of_view, out.unsampled = unsampled;
  out.disagree = disagree, out.checks = checks;
  return out;
}

TEST(Tasks, EveryHideCandidateIsOccludedOrOutOfViewByIndependentRays) {
  Fixture& f = defaultScene();
  const HideCheck c = checkHide(f, {"hide", f.agent("pr2"), f.agent("human1"), f.entity("tape")});
  EXPECT_GT(c.centre, 0);
  EXPECT_LE((c.unsampled + c.disagree) * 20, c.checks);
}

// S13's hide places (bare table, the bottle the only object): the same independent ray check,
// reported for bench/RESULTS.md (the explanation of the count's gap to Fig. 5.9).
TEST(Tasks, S13HidePlacesByIndependentRays) {
  Fixture& f = s13();
  const HideCheck c = checkHide(f, {"hide", f.agent("hrp2"), f.agent("human"), f.entity("bottle")});
  EXPECT_GT(c.candidates, 0u);
  EXPECT_EQ(c.centre + c.tube + c.out_of_view + c.unsampled + c.disagree, c.checks);
}

// S13 (Fig. 5.8/5.9): HRP2 and a human face to face with a bottle; candidates per task at the least
// efforts. The thesis reports 8 / 33 / 414 / 42 of 144 000 cells (make-accessible / give / show / hide).
TEST(Tasks, S13CandidateCountsAreFarBelowTheGrid) {
  Fixture& f = s13();
  TaskEvaluator ev(*f.engine);
  const std::size_t cells = f.engine->grid().cellCount();
  std::printf("S13 grid: %zu cells (the scene's 3 x 2.4 x 2 m workspace; the thesis quotes 144 000)\n", cells);
  std::map<std::string, std::size_t> n, one_cell;
  const auto& h = f.engine->hierarchy();
  // No object given: an object of one cell (§5.2.4).
  for (const char* task : {"make-accessible", "give", "show", "hide"}) {
    const TaskQuery q{task, f.agent("hrp2"), f.agent("human"), std::nullopt};
    const TaskResult r = ev.leastEffort(q, EffortCapLevels{}, EffortCapLevels{}, EffortCriterion::kMinTarget);
    ASSERT_EQ(r.outcome.status, Status::kExact) << task;
    one_cell[task] = r.candidates.size();
    EXPECT_LT(one_cell[task], cells / 100) << task;
    EXPECT_EQ(one_cell[task], ev.scalarCount(q, r.performer_efforts, r.target_efforts)) << task;
    std::printf("S13 %-16s %6zu candidates, one-cell object (thesis %s) at performer %s/%s, target %s/%s\n", task,
                one_cell[task],
                std::string(task) == "make-accessible" ? "8"
                : std::string(task) == "give"          ? "33"
                : std::string(task) == "show"          ? "414"
                                                       : "42",
                h.name(Ability::kSee, r.performer_efforts.see).c_str(),
                h.name(Ability::kReach, r.performer_efforts.reach).c_str(),
                h.name(Ability::kSee, r.target_efforts.see).c_str(),
                h.name(Ability::kReach, r.target_efforts.reach).c_str());
  }
  // With the bottle (l = 0.25 m), as the thesis ("make bottle accessible", "show bottle"…):
  // cooperative maps grow by 0.5 m, competitive ones by its height.
  for (const char* task : {"make-accessible", "give", "show", "hide"}) {
    const TaskQuery q{task, f.agent("hrp2"), f.agent("human"), f.entity("bottle")};
    const TaskResult r = ev.leastEffort(q, EffortCapLevels{}, EffortCapLevels{}, EffortCriterion::kMinTarget);
    ASSERT_EQ(r.outcome.status, Status::kExact) << task;
    n[task] = r.candidates.size();
    EXPECT_LT(n[task], cells / 100) << task;
    EXPECT_EQ(n[task], ev.scalarCount(q, r.performer_efforts, r.target_efforts)) << task;
    std::printf("S13 %-16s %6zu candidates with the bottle at performer %s/%s, target %s/%s\n", task, n[task],
                h.name(Ability::kSee, r.performer_efforts.see).c_str(),
                h.name(Ability::kReach, r.performer_efforts.reach).c_str(),
                h.name(Ability::kSee, r.target_efforts.see).c_str(),
                h.name(Ability::kReach, r.target_efforts.reach).c_str());
  }
  // Fig. 5.9's order: make-accessible (on the table, both) < give (in space, both) < show (only
  // the human must see).
  EXPECT_LT(n["make-accessible"], n["give"]);
  EXPECT_LT(n["give"], n["show"]);
  EXPECT_LT(n["hide"], n["show"]);
}

// S13 counts at every (performer step, target step): the explanation of the gap to Fig. 5.9 in
// bench/RESULTS.md ("Issue 12"). Cooperative sets only grow with either agent's effort; hide (the
// target must not see) only shrinks as the target's see map grows. Every count equals the per-cell
// scalar evaluation.
TEST(Tasks, S13CountsOverTheEffortSteps) {
  Fixture& f = s13();
  TaskEvaluator ev(*f.engine);
  for (const char* task : {"make-accessible", "give", "show", "hide"}) {
    const TaskQuery q{task, f.agent("hrp2"), f.agent("human"), f.entity("bottle")};
    std::printf("S13 %-16s rows: HRP2 step 0..3, columns: human step 0..3\n", task);
    std::array<std::array<std::size_t, 4>, 4> n{};
    for (int a = 0; a < 4; ++a) {
      std::printf("   ");
      for (int b = 0; b < 4; ++b) {
        n[a][b] = ev.evaluate(q, effortsAtStep(a), effortsAtStep(b), false).cells.count();
        EXPECT_EQ(n[a][b], ev.scalarCount(q, effortsAtStep(a), effortsAtStep(b))) << task << a << b;
        std::printf(" %6zu", n[a][b]);
      }
      std::printf("\n");
    }
    const bool competitive = std::string(task) == "hide";
    for (int a = 0; a < 4; ++a)
      for (int b = 0; b < 4; ++b) {
        if (a > 0) EXPECT_GE(n[a][b], n[a - 1][b]) << task << " performer step " << a;
        if (b > 0 && !competitive) EXPECT_GE(n[a][b], n[a][b - 1]) << task << " target step " << b;
        if (b > 0 && competitive) EXPECT_LE(n[a][b], n[a][b - 1]) << task << " target step " << b;
      }
  }
}

// S1: across the table the seated human at Arm and HRP2 (up to Arm_Torso) share no place on the
// table; the loop raises the human's effort and finds one once the cap allows the torso.
TEST(Tasks, NoSolutionAtLowCapsBecomesSolvableWhenTheTargetCapIsRaised) {
  Fixture f("s1-fig4.2-human-hrp2-table.yaml");
  TaskEvaluator ev(*f.engine);
  const TaskQuery q{"make-accessible", f.agent("hrp2"), f.agent("human"), std::nullopt};
  const EffortCapLevels robot_cap{Effort::kLimbTorso, Effort::kLimbTorso};
  const TaskResult low = ev.leastEffort(q, robot_cap, EffortCapLevels{Effort::kNone, Effort::kLimb});
  EXPECT_EQ(low.outcome.status, Status::kInfeasible);
  ASSERT_FALSE(low.outcome.failures.empty());
  EXPECT_EQ(low.outcome.failures[0].stage, "effort loop");
  const TaskResult high = ev.leastEffort(q, robot_cap, EffortCapLevels{Effort::kLimbTorso, Effort::kLimbTorso});
  ASSERT_EQ(high.outcome.status, Status::kExact);
  EXPECT_GT(high.target_efforts.reach, Effort::kLimb);
  EXPECT_FALSE(high.candidates.empty());
}

// The three effort criteria of the loop: each minimises what it says, checked across the criteria
// (the step of an agent is its see level: (k, min(k + 1, 3))).
TEST(Tasks, EffortCriteriaMinimiseWhatTheySay) {
  Fixture f("s1-fig4.2-human-hrp2-table.yaml");
  TaskEvaluator ev(*f.engine);
  const TaskQuery q{"give", f.agent("hrp2"), f.agent("human"), std::nullopt};
  auto run = [&](EffortCriterion c) { return ev.leastEffort(q, EffortCapLevels{}, EffortCapLevels{}, c); };
  const TaskResult t = run(EffortCriterion::kMinTarget), p = run(EffortCriterion::kMinPerformer),
                   b = run(EffortCriterion::kBalance);
  ASSERT_EQ(t.outcome.status, Status::kExact);
  ASSERT_EQ(p.outcome.status, Status::kExact);
  ASSERT_EQ(b.outcome.status, Status::kExact);
  auto step = [](const AgentEfforts& e) { return static_cast<int>(e.see); };
  EXPECT_LE(step(t.target_efforts), step(p.target_efforts));
  EXPECT_LE(step(t.target_efforts), step(b.target_efforts));
  EXPECT_LE(step(p.performer_efforts), step(t.performer_efforts));
  EXPECT_LE(step(p.performer_efforts), step(b.performer_efforts));
  const auto mx = [&](const TaskResult& r) { return std::max(step(r.performer_efforts), step(r.target_efforts)); };
  EXPECT_LE(mx(b), mx(t));
  EXPECT_LE(mx(b), mx(p));
}

// The evaluator's distance-transform dilation equals the perspective layer's stencil growth.
TEST(Tasks, SphereDilationMatchesTheStencilGrowth) {
  Fixture& f = defaultScene();
  const auto& g = f.engine->grid();
  Bitset m(g.cellCount());
  Rng rng(7);
  for (int k = 0; k < 300; ++k) m.set(static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(g.cellCount()) - 1)));
  for (double r : {0.0, 0.05, 0.12, 0.5}) {
    const Bitset fast = dilateBySphere(m, g.dims(), g.cell(), r);
    const Bitset ref = perspective::growBySphere(m, g, r);
    EXPECT_EQ(fast.count(), ref.count()) << r;
    EXPECT_TRUE(fast == ref) << r;
  }
}

TEST(Tasks, EffortStepsAndCaps) {
  EXPECT_EQ(effortsAtStep(0).see, Effort::kNone);
  EXPECT_EQ(effortsAtStep(0).reach, Effort::kLimb);
  EXPECT_EQ(maxStep(EffortCapLevels{Effort::kLimbTorso, Effort::kLimbTorso}), 1);
  EXPECT_EQ(maxStep(EffortCapLevels{Effort::kNone, Effort::kNone}), -1);
  EXPECT_EQ(maxStep(EffortCapLevels{}), 3);
  EXPECT_EQ(effortCriterionFrom("balance"), EffortCriterion::kBalance);
  EXPECT_FALSE(effortCriterionFrom("lazy").has_value());
}

// put-away's "harder to reach than now" (ch. 10): on jido-give the human reaches the bottle now at
// some maintained level L; every candidate cell, and the l-high column above it (the object
// stands there), lies outside the human's per-state reach union up to L, the human still sees the
// cell, and Jido reaches it. Where the human cannot reach the object now (human1 and the default
// scene's bottle), nothing is harder: no candidate, and the failure says why.
TEST(Tasks, PutAwayPlacesAreHarderToReachThanNow) {
  Fixture f("../manipulation/scenes/jido-give.yaml");
  TaskEvaluator ev(*f.engine);
  const TaskQuery q{"put-away", f.agent("jido"), f.agent("human"), f.entity("bottle")};
  const Effort now = f.engine->leastEffort(q.target, *q.object, Ability::kReach).effort;
  ASSERT_LT(static_cast<int>(now), perspective::kMapLevels);
  const TaskResult r = ev.leastEffort(q, EffortCapLevels{}, EffortCapLevels{});
  ASSERT_EQ(r.outcome.status, Status::kExact) << r.outcome.summary();
  EXPECT_EQ(r.cells.count(), ev.scalarCount(q, r.performer_efforts, r.target_efforts));
  const Bitset reach_now = stateUnion(*f.engine, q.target, Ability::kReach, now);
  const Bitset sees = stateUnion(*f.engine, q.target, Ability::kSee, r.target_efforts.see);
  const Bitset robot = stateUnion(*f.engine, q.performer, Ability::kReach, r.performer_efforts.reach);
  const auto& g = f.engine->grid();
  const double l = f.scene.entityAabb(*q.object).size().maxCoeff();
  for (const auto& c : r.candidates) {
    EXPECT_TRUE(sees.test(c.cell) && robot.test(c.cell));
    for (double dz = 0; dz <= l + 1e-9; dz += g.cell()) {
      std::array<int, 3> ijk{};
      if (g.cellOf(c.xyz + Vec3(0, 0, dz), ijk))
        EXPECT_FALSE(reach_now.test(g.index(ijk[0], ijk[1], ijk[2])))
            << "cell " << c.cell << " +" << dz << " m reached at level " << int(now);
    }
  }
  std::printf("put-away jido-give: human reaches the bottle now at level %d; %zu candidates\n", int(now),
              r.candidates.size());
  Fixture& d = defaultScene();
  TaskEvaluator dev(*d.engine);
  const TaskResult none = dev.leastEffort({"put-away", d.agent("pr2"), d.agent("human1"), d.entity("bottle")}, {}, {});
  EXPECT_EQ(none.outcome.status, Status::kInfeasible);
  const TaskResult one = dev.evaluate({"put-away", d.agent("pr2"), d.agent("human1"), d.entity("bottle")},
                                      effortsAtStep(0), effortsAtStep(0), false);
  ASSERT_FALSE(one.outcome.failures.empty());
  EXPECT_NE(one.outcome.failures[0].message.find("cannot reach the object now"), std::string::npos)
      << one.outcome.failures[0].message;
}

// hide-behind's "hidden" relation: every candidate is occluded, by an independent ray from the eye
// of one of the target's see states up to Head against the true shapes, not merely out of view.
TEST(Tasks, HideBehindPlacesAreOccludedByIndependentRays) {
  Fixture& f = defaultScene();
  TaskEvaluator ev(*f.engine);
  const TaskQuery q{"hide-behind", f.agent("pr2"), f.agent("human1"), f.entity("tape")};
  const TaskResult r = ev.leastEffort(q, EffortCapLevels{}, EffortCapLevels{});
  ASSERT_EQ(r.outcome.status, Status::kExact) << r.outcome.summary();
  const world::RayCaster rays(f.scene);
  const auto& ap = f.engine->agent(q.target);
  const EntityId self = f.scene.agent(q.target).entity;
  const double cell = f.engine->grid().cell();
  int blocked = 0;
  for (const auto& c : r.candidates) {
    bool any = false;
    for (int s : ap.see_states) {
      const auto& st = ap.states[static_cast<std::size_t>(s)];
      if (st.spec->level > Effort::kLimb) continue;  // up to Head
      const Vec3 eye = st.X_WE.translation(), d = c.xyz - eye;
      world::Ray ray;
      ray.origin = eye.cast<float>();
      ray.direction = d.normalized().cast<float>();
      ray.t_max = static_cast<float>(d.norm() - cell);
      any |= rays.cast(ray, self).hit();
    }
    blocked += any;
    EXPECT_TRUE(any) << "cell " << c.cell << " at " << c.xyz.transpose() << " has a clear line of sight";
  }
  std::printf("hide-behind default scene: %zu candidates, %d blocked on the centre ray\n", r.candidates.size(),
              blocked);
}

}  // namespace
}  // namespace manava::affordance
