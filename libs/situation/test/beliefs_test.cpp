// Theory of mind: each agent's beliefs come from what it perceives (No_Effort sight, hand contact).
// Sally-Anne: while human2 looks away, human1 moves the tape from the table into the box.
#include <gtest/gtest.h>

#include "manava/perspective/perspective_engine.h"
#include "manava/situation/scenarios.h"
#include "test_util.h"

namespace manava::situation {
namespace {

TEST(Beliefs, SallyAnneHuman2StillBelievesTheTapeIsOnTheTable) {
  const Scenario s = sallyAnneScenario();
  const auto r = testing::replay(s.scene_yaml, s.stream_jsonl, true);
  const FactStore& st = r->sa->store();
  // The robot knows where the tape is.
  EXPECT_EQ(
      testing::factSet(st, {"isOn", "isIn", "isInHandOf", "isFloating"}).count("isIn(grey_tape, box)=lyingInside"), 1u);
  EXPECT_EQ(testing::valueOf(st, "grey_tape", "isOn", "box"), "true");
  // human2 saw it on the table before turning away; the belief is stale since then.
  const Fact* b = st.find(FactKey{"human2", "grey_tape", "isOn", "table", ""});
  ASSERT_NE(b, nullptr);
  EXPECT_TRUE(b->stale);
  EXPECT_LE(b->last_seen, s.marks.at("turn_end"));
  EXPECT_GE(b->last_seen, 0.0);
  // human1 did it and knows.
  EXPECT_EQ(testing::factSet(st, {"isOn", "isIn"}, "human1").count("isIn(grey_tape, box)=lyingInside"), 1u);
  // Exactly one divergence, naming that pair.
  const auto d = r->sa->divergences();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].agent, "human2");
  EXPECT_EQ(d[0].subject, "grey_tape");
  EXPECT_EQ(d[0].fact, "isOn(grey_tape, table)");
  EXPECT_EQ(d[0].believed, (std::vector<std::string>{"isOn(grey_tape, table)"}));
  EXPECT_EQ(std::set<std::string>(d[0].actual.begin(), d[0].actual.end()),
            (std::set<std::string>{"isIn(grey_tape, box)=lyingInside", "isOn(grey_tape, box)"}));
  EXPECT_DOUBLE_EQ(d[0].last_seen, b->last_seen);
}

/// The same stream with human2 watching throughout: no false belief.
TEST(Beliefs, SallyAnneWithHuman2WatchingHasNoDivergence) {
  const Scenario s = sallyAnneScenario();
  world::Scene scene = testing::sceneFromText(s.scene_yaml);
  auto frames = world::parseWorldStream(s.stream_jsonl, "s.jsonl");
  SituationAssessor sa(scene);
  sa.start(0.0);
  for (auto& f : frames) {
    f.poses.erase("human2");
    sa.step(f, "s.jsonl");
  }
  EXPECT_TRUE(sa.divergences().empty()) << sa.divergences().front().agent << " " << sa.divergences().front().fact;
  EXPECT_EQ(testing::factSet(sa.store(), {"isIn"}, "human2").count("isIn(grey_tape, box)=lyingInside"), 1u);
}

// Learning from absence (issue 11): after the Sally-Anne move, human2 turns back to the table.
// Variants: a tall box hides the tape (human2 sees its old place empty and drops the belief), a
// screen moved in while human2 looked away hides the place (the stale belief stays), and the
// same tall-box run with learning switched off (the stale belief stays).

/// The Sally-Anne stream plus human2 turning back to the table (yaw 0° → 180° over 1 s) and
/// standing 1.5 s; optionally a screen (scene entity "screen") moved between human2 and the table.
std::vector<world::WorldFrame> turnBack(std::vector<world::WorldFrame> frames, bool screen) {
  const double t0 = frames.back().t;
  int line = frames.back().line;
  for (int i = 1; i <= 25; ++i) {
    world::WorldFrame f;
    f.t = t0 + 0.1 * i;
    f.line = ++line;
    const double a = std::min(1.0, 0.1 * i);
    f.poses["human2"] = makePose(Vec3(0.95, 0.1, 0), Vec3(0, 0, deg2rad(180 * a)));
    frames.push_back(f);
  }
  if (screen) frames[frames.size() - 26].poses["screen"] = makePose(Vec3(0.74, 0.1, 0.95));
  return frames;
}

struct AbsenceRun {
  world::Scene scene;
  std::unique_ptr<SituationAssessor> sa;
  double turned = 0.0;  ///< when human2 faced the table again
};

/// The scene with a taller box (walls of the full trash-bin height), a parked screen, and the run.
std::unique_ptr<AbsenceRun> absenceRun(bool screen, bool learn) {
  const Scenario s = sallyAnneScenario();
  std::string yaml = s.scene_yaml;
  const std::string low = "scale: [1.0, 1.0, 0.4]", tall = "scale: [1.0, 1.0, 1.0]";
  yaml.replace(yaml.find(low), low.size(), tall);
  yaml.replace(yaml.find("agents:"), 7,
               "  - {id: screen, type: furniture, shape: {box: [0.04, 1.6, 1.9]}, pose: {xyz: [1.4, 1.3, 0.95]}}\n"
               "agents:");
  auto r = std::make_unique<AbsenceRun>();
  r->scene = testing::sceneFromText(yaml);
  const auto frames = turnBack(world::parseWorldStream(s.stream_jsonl, "s.jsonl"), screen);
  SituationParams p = defaultSituationParams();
  p.beliefs.learn_from_absence = learn;
  r->sa = std::make_unique<SituationAssessor>(r->scene, p);
  r->sa->start(0.0);
  for (const auto& f : frames) r->sa->step(f, "s.jsonl");
  r->turned = frames.back().t - 1.5;
  return r;
}

/// Independent of the grid: is the segment eye → p clear of every entity box but `except`?
bool clearSight(const world::Scene& s, const Vec3& eye, const Vec3& p, const std::set<std::string>& except) {
  for (std::size_t i = 0; i < s.entities().size(); ++i) {
    const EntityId e(static_cast<EntityId::value_type>(i));
    if (except.count(s.entity(e).name)) continue;
    Aabb b = s.entityAabb(e);
    const Vec3 d = p - eye;
    double lo = 0, hi = 1;
    bool hit = true;
    for (int k = 0; k < 3 && hit; ++k) {
      if (std::abs(d[k]) < 1e-12) {
        hit = eye[k] >= b.min[k] && eye[k] <= b.max[k];
        continue;
      }
      double a = (b.min[k] - eye[k]) / d[k], c = (b.max[k] - eye[k]) / d[k];
      if (a > c) std::swap(a, c);
      lo = std::max(lo, a);
      hi = std::min(hi, c);
      hit = lo <= hi;
    }
    if (hit) return false;
  }
  return true;
}

/// Where the tape stood on the table (the scene as loaded) and human2's eye at the end.
std::pair<Vec3, Vec3> placeAndEye(const AbsenceRun& r) {
  const world::Scene first = testing::sceneFromText(sallyAnneScenario().scene_yaml);
  const Vec3 place = first.entityAabb(*first.findEntity("grey_tape")).center();
  const world::Agent& h2 = r.scene.agent(*r.scene.findAgent("human2"));
  return {place, (h2.X_WL[h2.model->semantics.eye_link] * h2.model->semantics.X_LE).translation()};
}

TEST(Beliefs, SeeingTheEmptyPlaceDropsTheBelief) {
  const auto r = absenceRun(false, true);
  const FactStore& st = r->sa->store();
  const AgentId h2 = *r->scene.findAgent("human2");
  const EntityId tape = *r->scene.findEntity("grey_tape");
  // Preconditions, checked apart from the belief code: the tape in the tall box is out of
  // human2's sight, and the old place on the table is in plain view (no box on the segment).
  ASSERT_NE(r->sa->engine()->leastEffort(h2, tape, perspective::Ability::kSee).effort, perspective::Effort::kNone);
  const auto [place, eye] = placeAndEye(*r);
  ASSERT_TRUE(clearSight(r->scene, eye, place, {"human2"}));
  // human2 no longer believes the tape is on the table, and does not know where it is.
  EXPECT_EQ(st.find(FactKey{"human2", "grey_tape", "isOn", "table", ""}), nullptr);
  std::set<std::string> tape_beliefs;
  for (const std::string& f : testing::factSet(st, {"isOn", "isIn", "isInHandOf", "isFloating"}, "human2"))
    if (f.find("(grey_tape") != std::string::npos) tape_beliefs.insert(f);
  EXPECT_TRUE(tape_beliefs.empty()) << ::testing::PrintToString(tape_beliefs);
  // What it still sees stays believed (the box on the table).
  EXPECT_NE(st.find(FactKey{"human2", "box", "isOn", "table", ""}), nullptr);
  // The belief ended while human2 was turning back, not before.
  const auto was = st.query({"human2", "grey_tape", "isOn", "table", r->turned - 1.0});
  ASSERT_EQ(was.size(), 1u);
  EXPECT_GT(was[0].until, r->turned - 1.0);
  EXPECT_LE(was[0].until, r->turned + 1e-9);
  // Ignorance is not a false belief.
  for (const Divergence& d : r->sa->divergences()) EXPECT_NE(d.subject, "grey_tape") << d.agent << " " << d.fact;
}

TEST(Beliefs, AHiddenPlaceKeepsTheStaleBelief) {
  const auto r = absenceRun(true, true);
  const auto [place, eye] = placeAndEye(*r);
  ASSERT_FALSE(clearSight(r->scene, eye, place, {"human2"}));  // the screen is in the way
  const Fact* b = r->sa->store().find(FactKey{"human2", "grey_tape", "isOn", "table", ""});
  ASSERT_NE(b, nullptr);
  EXPECT_TRUE(b->stale);
  const auto d = r->sa->divergences();
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].agent, "human2");
  EXPECT_EQ(d[0].fact, "isOn(grey_tape, table)");
}

TEST(Beliefs, WithoutLearningFromAbsenceTheBeliefStays) {
  const auto r = absenceRun(false, false);
  const Fact* b = r->sa->store().find(FactKey{"human2", "grey_tape", "isOn", "table", ""});
  ASSERT_NE(b, nullptr);
  EXPECT_TRUE(b->stale);
  ASSERT_EQ(r->sa->divergences().size(), 1u);
}

TEST(Abilities, VisibleAndReachableFactsCarryTheEnginesLeastEffort) {
  world::Scene scene = world::loadScene(world::defaultScenePath());
  SituationAssessor sa(scene);
  sa.start(0.0);
  const auto& eng = *sa.engine();
  int checked = 0;
  for (EntityId o : eng.objects()) {
    for (std::size_t a = 0; a < scene.agents().size(); ++a) {
      const AgentId id(static_cast<AgentId::value_type>(a));
      const auto& ls = eng.leastEffort(id, o, perspective::Ability::kSee);
      const std::string v = testing::valueOf(sa.store(), scene.entity(o).name, "isVisibleBy", scene.agent(id).name);
      if (ls.effort <= perspective::Effort::kWholeBody) {
        EXPECT_EQ(v, eng.hierarchy().name(perspective::Ability::kSee, ls.effort));
        ++checked;
      } else {
        EXPECT_EQ(v, "");
      }
      const auto& lr = eng.leastEffort(id, o, perspective::Ability::kReach);
      if (lr.effort <= perspective::Effort::kWholeBody && lr.hand >= 0) {
        const std::string part = scene.agent(id).model->semantics.arms[lr.hand].side + "_hand";
        EXPECT_EQ(testing::valueOf(sa.store(), scene.entity(o).name, "isReachableBy", scene.agent(id).name, part),
                  eng.hierarchy().name(perspective::Ability::kReach, lr.effort));
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 4);
}

}  // namespace
}  // namespace manava::situation
