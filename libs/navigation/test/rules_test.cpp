// The rule set as data: the bundled rules.yaml says what the code's defaults say, and the crowd
// block is read strictly (bad values name their key and what was expected).
#include "manava/navigation/rules.h"

#include <gtest/gtest.h>

#include "manava/core/error.h"

namespace manava::navigation {
namespace {

RuleSet parse(const std::string& text) { return ruleSetFromYaml(parseYamlString(text, "rules.yaml")); }

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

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
  const RuleSet r = parse("crowd:\n  enabled: false\n  min_people: 6\n  exit_people: 3\n  wrong_side_cost: 0\n");
  EXPECT_FALSE(r.crowd.enabled);
  EXPECT_EQ(r.crowd.min_people, 6);
  EXPECT_EQ(r.crowd.exit_people, 3);
  EXPECT_DOUBLE_EQ(r.crowd.wrong_side_cost, 0.0);
  EXPECT_DOUBLE_EQ(r.crowd.radius_m, CrowdRules{}.radius_m);  // untouched keys keep their defaults
}

TEST(Rules, BadCrowdValuesNameTheirKey) {
  const std::string hysteresis = errorOf("crowd:\n  min_people: 3\n  exit_people: 5\n");
  EXPECT_NE(hysteresis.find("exit_people"), std::string::npos) << hysteresis;
  EXPECT_NE(hysteresis.find("[0, min_people]"), std::string::npos) << hysteresis;
  const std::string none = errorOf("crowd:\n  min_people: 0\n");
  EXPECT_NE(none.find("min_people"), std::string::npos) << none;
  const std::string unknown = errorOf("crowd:\n  min_peple: 3\n");
  EXPECT_NE(unknown.find("min_peple"), std::string::npos) << unknown;
  const std::string negative = errorOf("crowd:\n  radius_m: -1\n");
  EXPECT_NE(negative.find("radius_m"), std::string::npos) << negative;
}

}  // namespace
}  // namespace manava::navigation
