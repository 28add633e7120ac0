// Test helpers shared by the rule-file tests: a RuleSet read from YAML text, and the message of
// the InputError that text raises ("" when it loads).
#pragma once

#include <string>

#include "manava/core/error.h"
#include "manava/core/yaml_input.h"
#include "manava/navigation/rules.h"

namespace manava::navigation::test {

inline RuleSet parseRules(const std::string& text) { return ruleSetFromYaml(parseYamlString(text, "rules.yaml")); }

inline std::string rulesErrorOf(const std::string& text) {
  try {
    parseRules(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace manava::navigation::test
