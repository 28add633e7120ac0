// The one social cost model that the crowd planner, the safety filter and the metrics share:
// the front cone (checked against the angle itself), pass sides for both traffic conventions
// (written out by hand), the named weights of Fig. 6.15 and their YAML forms, and that the
// metrics score the edge of the front cone as the planners cost it.
#include "manava/navigation/social_cost.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "manava/core/error.h"
#include "manava/navigation/metrics.h"
#include "rules_text.h"

namespace manava::navigation {
namespace {

using test::parseRules;
using test::rulesErrorOf;

TEST(SocialCost, FrontConeIsTheAngleWithinFortyFiveDegrees) {
  const SocialCostModel model{RuleSet{}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int front = 0;
  for (int i = 0; i < 20000; ++i) {
    const Vec2 q(u(rng), u(rng));
    const double angle = std::abs(std::atan2(q.y(), q.x()));
    if (std::abs(angle - kPi / 4) < 1e-9) continue;  // the boundary is checked below
    EXPECT_EQ(model.inFront(q), angle < kPi / 4) << q.transpose();
    front += model.inFront(q);
  }
  EXPECT_GT(front, 20000 / 8 - 400);  // a quarter of the angles, so about 1/4 of the points
  // The boundary is in front on both sides; the person's centre and the sides are not.
  EXPECT_TRUE(model.inFront({1.0, 1.0}));
  EXPECT_TRUE(model.inFront({0.7, -0.7}));
  EXPECT_FALSE(model.inFront({0.0, 0.0}));
  EXPECT_FALSE(model.inFront({0.0, 1.0}));
  EXPECT_FALSE(model.inFront({1.0, 1.0 + 1e-6}));
}

TEST(SocialCost, FrontConeWidthIsData) {
  RuleSet wide = parseRules("proximity:\n  front_cone_deg: 60\n");
  EXPECT_DOUBLE_EQ(wide.proximity.front_cone_deg, 60.0);
  const Vec2 at50(std::cos(deg2rad(50.0)), std::sin(deg2rad(50.0)));
  EXPECT_FALSE(SocialCostModel(RuleSet{}).inFront(at50));
  EXPECT_TRUE(SocialCostModel(wide).inFront(at50));
  // The crowd rate follows the same cone.
  const Vec2 q = 0.5 * at50;  // inside personal space (front 1.2, side 0.7)
  EXPECT_DOUBLE_EQ(SocialCostModel(RuleSet{}).occupancyRate(q, RuleSet{}.proximity.personal),
                   CrowdRules{}.personal_side_cost_per_s);
  EXPECT_DOUBLE_EQ(SocialCostModel(wide).occupancyRate(q, wide.proximity.personal),
                   CrowdRules{}.personal_front_cost_per_s);
  const std::string bad = rulesErrorOf("proximity:\n  front_cone_deg: 120\n");
  EXPECT_NE(bad.find("front_cone_deg"), std::string::npos) << bad;
}

TEST(SocialCost, OccupancyRatesByRegion) {
  const RuleSet r;
  const SocialCostModel model(r);
  const CrowdRules& C = r.crowd;
  EXPECT_DOUBLE_EQ(model.occupancyRate({0.2, 0.1}, r.proximity.personal), C.intimate_cost_per_s);
  EXPECT_DOUBLE_EQ(model.occupancyRate({1.0, 0.0}, r.proximity.personal), C.personal_front_cost_per_s);
  EXPECT_DOUBLE_EQ(model.occupancyRate({0.0, 0.6}, r.proximity.personal), C.personal_side_cost_per_s);
  EXPECT_DOUBLE_EQ(model.occupancyRate({-0.48, 0.0}, r.proximity.personal), C.personal_side_cost_per_s);
  EXPECT_DOUBLE_EQ(model.occupancyRate({1.3, 0.0}, r.proximity.personal), 0.0);
  // A grown region (prediction uncertainty) reaches farther.
  EXPECT_DOUBLE_EQ(model.occupancyRate({1.3, 0.0}, r.proximity.personal.grown(0.3, 0.3, 0.3, 0.3)),
                   C.personal_front_cost_per_s);
}

TEST(SocialCost, PassSidesForBothTrafficConventions) {
  // Person at the origin walking +x (heading 0); the robot passes from q_prev to q.
  struct Case {
    const char* what;
    Vec2 q_prev, q;
    double robot_heading;
    TrafficSide traffic;
    EncounterKind kind;
    bool wrong;
  };
  const Case cases[] = {
      // Head-on: the robot comes towards the person (heading pi) from in front.
      {"head-on, person's left, right traffic",
       {0.5, 1.0},
       {-0.1, 1.0},
       kPi,
       TrafficSide::kRight,
       EncounterKind::kHeadOnPass,
       false},
      {"head-on, person's right, right traffic",
       {0.5, -1.0},
       {-0.1, -1.0},
       kPi,
       TrafficSide::kRight,
       EncounterKind::kHeadOnPass,
       true},
      {"head-on, person's right, left traffic",
       {0.5, -1.0},
       {-0.1, -1.0},
       kPi,
       TrafficSide::kLeft,
       EncounterKind::kHeadOnPass,
       false},
      // The robot overtakes from behind (same heading): it belongs on the person's left.
      {"robot overtakes on the left",
       {-0.1, 1.0},
       {0.1, 1.0},
       0.0,
       TrafficSide::kRight,
       EncounterKind::kOvertaking,
       false},
      {"robot overtakes on the right",
       {-0.1, -1.0},
       {0.1, -1.0},
       0.0,
       TrafficSide::kRight,
       EncounterKind::kOvertaking,
       true},
      // The person overtakes the robot (robot ahead, falls behind): the robot belongs on their right.
      {"overtaken, robot on the person's right",
       {0.1, -1.0},
       {-0.1, -1.0},
       0.0,
       TrafficSide::kRight,
       EncounterKind::kOvertaking,
       false},
      {"overtaken, robot on the person's left",
       {0.1, 1.0},
       {-0.1, 1.0},
       0.0,
       TrafficSide::kRight,
       EncounterKind::kOvertaking,
       true},
      // Crossing the flow has no side convention.
      {"crossing", {0.1, 1.0}, {-0.1, 1.0}, kPi / 2, TrafficSide::kRight, EncounterKind::kCrossing, false},
  };
  for (const Case& c : cases) {
    RuleSet r;
    r.traffic = c.traffic;
    const SocialCostModel model(r);
    EXPECT_TRUE(model.passed(c.q_prev, c.q)) << c.what;
    const PassJudgement j = model.judgePass(c.q_prev, c.q, c.robot_heading, 0.0);
    EXPECT_EQ(j.kind, c.kind) << c.what;
    EXPECT_EQ(j.wrongSide(), c.wrong) << c.what;
  }
  const SocialCostModel model{RuleSet{}};
  EXPECT_FALSE(model.passed({0.5, 1.0}, {0.2, 1.0}));   // no sign change
  EXPECT_FALSE(model.passed({0.5, 4.0}, {-0.1, 4.0}));  // outside the social region (side 1.5 m)
}

TEST(SocialCost, NamedWeightsAreFigure615InOrder) {
  const RuleSet r;
  const SocialCostModel model(r);
  // W1..W10 = 1, 2, 4, 3, 3, 1, 4, 3, 2, 1 (thesis Fig. 6.15).
  EXPECT_EQ(model.entryWeight(false, true), 1);
  EXPECT_EQ(model.entryWeight(false, false), 2);
  EXPECT_EQ(model.entryWeight(true, true), 4);
  EXPECT_EQ(model.entryWeight(true, false), 3);
  EXPECT_EQ(model.surpriseWeight(true), 3);
  EXPECT_EQ(model.surpriseWeight(false), 1);
  EXPECT_EQ(model.wrongSideWeight(true, true), 4);
  EXPECT_EQ(model.wrongSideWeight(true, false), 3);
  EXPECT_EQ(model.wrongSideWeight(false, true), 2);
  EXPECT_EQ(model.wrongSideWeight(false, false), 1);
  // The bundled file names them and says the same.
  const DiscomfortWeights b = defaultRuleSet().weights;
  const DiscomfortWeights c = kThesisWeights;
  const double bundled[] = {b.entry_side_narrow,        b.entry_side_open,        b.entry_front_narrow,
                            b.entry_front_open,         b.surprise_moving,        b.surprise_standing,
                            b.wrong_side_behind_narrow, b.wrong_side_behind_open, b.wrong_side_front_narrow,
                            b.wrong_side_front_open};
  const double code[] = {c.entry_side_narrow,        c.entry_side_open,        c.entry_front_narrow,
                         c.entry_front_open,         c.surprise_moving,        c.surprise_standing,
                         c.wrong_side_behind_narrow, c.wrong_side_behind_open, c.wrong_side_front_narrow,
                         c.wrong_side_front_open};
  for (int i = 0; i < 10; ++i) EXPECT_EQ(bundled[i], code[i]) << "W" << i + 1;
}

TEST(SocialCost, WeightsReadAsAListOrByName) {
  const RuleSet list = parseRules("weights: [10, 20, 40, 30, 50, 60, 70, 80, 90, 100]\n");
  EXPECT_EQ(list.weights.entry_front_open, 30);
  EXPECT_EQ(list.weights.wrong_side_front_open, 100);
  const RuleSet named = parseRules("weights:\n  surprise_standing: 7\n");
  EXPECT_EQ(named.weights.surprise_standing, 7);
  EXPECT_EQ(named.weights.surprise_moving, 3);  // the others keep Fig. 6.15
  const std::string unknown = rulesErrorOf("weights:\n  surprise_sitting: 7\n");
  EXPECT_NE(unknown.find("surprise_sitting"), std::string::npos) << unknown;
  const std::string negative = rulesErrorOf("weights:\n  entry_side_open: -1\n");
  EXPECT_NE(negative.find("entry_side_open"), std::string::npos) << negative;
  EXPECT_FALSE(rulesErrorOf("weights: [1, 2, 3]\n").empty());
}

TEST(SocialCost, MetricsScoreTheEdgeOfTheFrontConeAsFront) {
  // The robot walks straight at a standing person (at the origin, facing +x) along the 45° ray
  // below their heading: x = -y exactly at every sample. Its entry into personal space is on the
  // cone's edge; the planners' cost (occupancyRate) calls that front, so must the score (before
  // the shared model the metrics used a strict angle test and called it side: W2 instead of W4).
  const OccupancyGrid map = walledArea(20.0, 10.0);
  const Structure structure = buildStructure(map);
  const RuleSet rules;
  const Vec2 person(10.0, 5.0);
  SimResult run;
  run.success = true;
  run.person_ids = {1};
  run.person_radii = {0.25};
  run.people.emplace_back();
  // Dyadic positions and the resampler's own clock keep q = (d, -d) exact at every sample.
  double t = 0.0;
  for (int k = 0; k <= 40; ++k, t += 0.1) {
    const double d = 3.0 - 0.0625 * k;  // 3 m to 0.5 m along the ray
    const Vec2 p = person + Vec2(d, -d);
    run.robot.push_back({t, p, Vec2(-0.625, 0.625), 0.75 * kPi, true});
    run.people[0].push_back({t, person, Vec2::Zero(), 0.0, true});
  }
  run.time_s = run.robot.back().t_s;
  const Metrics m = computeMetrics(run, MetricsContext{map, structure, rules, 20.0, 0.1});
  ASSERT_EQ(m.discomfort.physical, 1);
  EXPECT_DOUBLE_EQ(m.discomfort.weighted_physical, rules.weights.entry_front_open);
  const SocialCostModel model(rules);
  EXPECT_DOUBLE_EQ(model.occupancyRate({0.5, -0.5}, rules.proximity.personal), rules.crowd.personal_front_cost_per_s);
}

}  // namespace
}  // namespace manava::navigation
