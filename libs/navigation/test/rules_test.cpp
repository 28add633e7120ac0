// The rule set as data: the bundled rules.yaml says what the code's defaults say, and the crowd
// block is read strictly (bad values name their key and what was expected).
#include "manava/navigation/rules.h"

#include <gtest/gtest.h>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/navigation/reactive_people.h"
#include "rules_text.h"

namespace manava::navigation {
namespace {

using test::parseRules;
using test::rulesErrorOf;

TEST(Rules, BundledCrowdBlockMatchesTheCodeDefaults) {
  const RuleSet bundled = defaultRuleSet();
  const CrowdRules code;
  EXPECT_EQ(bundled.crowd.enabled, code.enabled);
  EXPECT_EQ(bundled.crowd.min_people, code.min_people);
  EXPECT_EQ(bundled.crowd.exit_people, code.exit_people);
  EXPECT_DOUBLE_EQ(bundled.crowd.radius_m, code.radius_m);
  EXPECT_DOUBLE_EQ(bundled.crowd.personal_front_cost_per_s, code.personal_front_cost_per_s);
  EXPECT_DOUBLE_EQ(bundled.crowd.personal_side_cost_per_s, code.personal_side_cost_per_s);
  EXPECT_DOUBLE_EQ(bundled.crowd.intimate_cost_per_s, code.intimate_cost_per_s);
  EXPECT_DOUBLE_EQ(bundled.crowd.wrong_side_cost, code.wrong_side_cost);
  EXPECT_DOUBLE_EQ(bundled.crowd.prediction_growth_mps, code.prediction_growth_mps);
}

TEST(Rules, CrowdBlockIsRead) {
  const RuleSet r = parseRules("crowd:\n  enabled: false\n  min_people: 6\n  exit_people: 3\n  wrong_side_cost: 0\n");
  EXPECT_FALSE(r.crowd.enabled);
  EXPECT_EQ(r.crowd.min_people, 6);
  EXPECT_EQ(r.crowd.exit_people, 3);
  EXPECT_DOUBLE_EQ(r.crowd.wrong_side_cost, 0.0);
  EXPECT_DOUBLE_EQ(r.crowd.radius_m, CrowdRules{}.radius_m);  // untouched keys keep their defaults
}

TEST(Rules, BadCrowdValuesNameTheirKey) {
  const std::string hysteresis = rulesErrorOf("crowd:\n  min_people: 3\n  exit_people: 5\n");
  EXPECT_NE(hysteresis.find("exit_people"), std::string::npos) << hysteresis;
  EXPECT_NE(hysteresis.find("[0, min_people]"), std::string::npos) << hysteresis;
  const std::string none = rulesErrorOf("crowd:\n  min_people: 0\n");
  EXPECT_NE(none.find("min_people"), std::string::npos) << none;
  const std::string unknown = rulesErrorOf("crowd:\n  min_peple: 3\n");
  EXPECT_NE(unknown.find("min_peple"), std::string::npos) << unknown;
  const std::string negative = rulesErrorOf("crowd:\n  radius_m: -1\n");
  EXPECT_NE(negative.find("radius_m"), std::string::npos) << negative;
}

// Every rule-set field on the params facility: the bundled file reads to the code's defaults
// (so results are unchanged), the echo reads back to the same rule set, and errors carry key and line.
TEST(Rules, BundledFileEqualsTheCodeDefaultsFieldByField) {
  EXPECT_EQ(params::toJson(defaultRuleSet()).dump(), params::toJson(RuleSet{}).dump());
  const std::vector<std::string> keys = params::keys<RuleSet>();
  for (const char* k : {"traffic_side", "rules.C3", "robot.max_reverse_speed_mps", "proximity.personal.side_m",
                        "proximity.front_cone_deg", "groups.max_heading_diff_deg", "structure.corner_window_m",
                        "weights.wrong_side_front_open", "crowd.prediction_growth_mps", "encounter.pass_within_deg"})
    EXPECT_NE(std::find(keys.begin(), keys.end(), k), keys.end()) << k;
}

TEST(Rules, EchoReadsBackToTheSameRuleSet) {
  RuleSet r = parseRules(
      "traffic_side: left\nrules: {S2: false}\nrobot: {radius_m: 0.25}\nproximity:\n  personal: {side_m: 0.9, right_m: "
      "1.1}\n"
      "groups: {link_distance_m: 1.5}\nstructure: {narrow_width_m: 2.0}\nweights: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]\n"
      "encounter: {pass_within_deg: 30}\n");
  EXPECT_EQ(r.traffic, TrafficSide::kLeft);
  EXPECT_FALSE(r.enabled.s2);
  EXPECT_DOUBLE_EQ(r.proximity.personal.left_m, 0.9);  // side_m, then right_m overrides one side
  EXPECT_DOUBLE_EQ(r.proximity.personal.right_m, 1.1);
  EXPECT_DOUBLE_EQ(r.weights.wrong_side_front_open, 10.0);
  EXPECT_DOUBLE_EQ(r.encounter.pass_within_deg, 30.0);
  EXPECT_DOUBLE_EQ(r.structure.narrow_width_m, 2.0);
  const nlohmann::json echo = params::toJson(r);
  EXPECT_FALSE(echo.at("proximity").at("personal").contains("side_m"));
  const RuleSet back = parseRules(echo.dump());
  EXPECT_EQ(params::toJson(back), echo);
  EXPECT_TRUE(back.validate().empty());
  r.robot.nominal_speed_mps = 2.0;
  r.crowd.exit_people = 9;
  const auto bad = r.validate();
  ASSERT_EQ(bad.size(), 2u);
  EXPECT_NE(bad[0].find("robot.nominal_speed_mps"), std::string::npos) << bad[0];
  EXPECT_NE(bad[1].find("crowd.exit_people"), std::string::npos) << bad[1];
}

TEST(Rules, EveryPartNamesKeyAndLine) {
  EXPECT_EQ(rulesErrorOf("robot:\n  radius_m: 0\n"),
            "rules.yaml:2:13: key 'robot.radius_m': expected a number > 0, got 0");
  EXPECT_EQ(
      rulesErrorOf("proximity:\n  social: {front_m: 3, sides_m: 1}\n"),
      "rules.yaml:2:24: key 'proximity.social.sides_m': expected one of the keys front_m, back_m, side_m, left_m, "
      "right_m, got unknown key 'sides_m'");
  EXPECT_EQ(rulesErrorOf("proximity:\n  front_cone_deg: 95\n"),
            "rules.yaml:2:19: key 'proximity.front_cone_deg': expected a number in (0, 90], got 95");
  EXPECT_EQ(rulesErrorOf("groups:\n  moving_speed_mps: -0.2\n"),
            "rules.yaml:2:21: key 'groups.moving_speed_mps': expected a number > 0, got -0.2");
  EXPECT_EQ(rulesErrorOf("structure:\n  corridor_parallel_deg: 120\n"),
            "rules.yaml:2:26: key 'structure.corridor_parallel_deg': expected a number in (0, 90], got 120");
  EXPECT_EQ(rulesErrorOf("encounter:\n  overtake_within_deg: 100\n"),
            "rules.yaml:2:24: key 'encounter.overtake_within_deg': expected a number in [0, 90], got 100");
  EXPECT_EQ(rulesErrorOf("robot:\n  nominal_speed_mps: 1.5\n"),
            "rules.yaml:2:22: key 'robot.nominal_speed_mps': expected a speed <= max_speed_mps, got '1.5'");
  EXPECT_EQ(rulesErrorOf("max_static_iterations: 0\n"),
            "rules.yaml:1:24: key 'max_static_iterations': expected an integer >= 1, got 0");
  EXPECT_NE(rulesErrorOf("weights: [1, 2, 3]\n").find("key 'weights'"), std::string::npos);
  EXPECT_NE(rulesErrorOf("weights: [1, 2, 3, 4, 5, 6, 7, 8, 9, -1]\n").find("10 weights >= 0"), std::string::npos);
}

TEST(PeopleParams, BundledFileEqualsTheCodeDefaultsAndIsStrict) {
  const auto file = dataDir() / "navigation" / "people.yaml";
  EXPECT_EQ(params::toJson(loadPeopleParams(file)).dump(), params::toJson(PeopleParams{}).dump());
  EXPECT_EQ(params::toJson(defaultPeopleParams()).dump(), params::toJson(PeopleParams{}).dump());
  const auto error = [](const std::string& text) {
    try {
      PeopleParams p;
      params::readYaml(parseYamlString(text, "people.yaml"), p);
      if (const auto bad = p.validate(); !bad.empty()) return bad.front();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(error("social_force:\n  relaxation_s: 0\n"),
            "people.yaml:2:17: key 'social_force.relaxation_s': expected a number > 0, got 0");
  EXPECT_EQ(error("yield: {max_catch_up: 0.5}\n"),
            "people.yaml:1:23: key 'yield.max_catch_up': expected a number >= 1, got 0.5");
  EXPECT_NE(error("yeld: {}\n").find("unknown key 'yeld'"), std::string::npos);
  EXPECT_EQ(error("yield: {stop_gap_m: 2}\n"), "yield.stop_gap_m: expected a gap <= slow_gap_m (1.2), got 2");
}

}  // namespace
}  // namespace manava::navigation
