#include "manava/navigation/rules.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "manava/core/file_io.h"

namespace manava::navigation {

const char* toString(Zone z) {
  switch (z) {
    case Zone::kIntimate: return "intimate";
    case Zone::kPersonal: return "personal";
    case Zone::kSocial: return "social";
    case Zone::kOutside: return "outside";
  }
  return "?";
}

Zone ProximityParams::zoneOf(const Vec2& p) const {
  if (intimate.contains(p)) return Zone::kIntimate;
  if (personal.contains(p)) return Zone::kPersonal;
  if (social.contains(p)) return Zone::kSocial;
  return Zone::kOutside;
}

void DiscomfortWeights::readListOrNames(const YamlValue& v, DiscomfortWeights& w, IssueCollector& issues) {
  if (!v.isSequence()) return params::detail::readFields(v, w, issues);
  const std::vector<double> list = v.asNumbers(10);
  if (std::any_of(list.begin(), list.end(), [](double x) { return x < 0.0; }))
    return issues.add(v.issue("10 weights >= 0 (W1..W10)", v.describe()));
  std::size_t i = 0;
  fields(w, [&](const char*, double& field, const auto&...) { field = list[i++]; });
}

std::vector<std::string> RuleSet::validate() const {
  std::vector<std::string> bad = params::validate(*this);
  const auto number = [](double x) { return params::detail::formatNumber(x); };
  if (robot.nominal_speed_mps > robot.max_speed_mps)
    bad.push_back("robot.nominal_speed_mps: expected a speed <= max_speed_mps (" + number(robot.max_speed_mps) +
                  "), got " + number(robot.nominal_speed_mps));
  if (crowd.exit_people > crowd.min_people)
    bad.push_back("crowd.exit_people: expected an integer in [0, min_people] (min_people " +
                  std::to_string(crowd.min_people) + "), got " + std::to_string(crowd.exit_people));
  return bad;
}

RuleSet ruleSetFromYaml(const YamlValue& doc) {
  RuleSet r;
  if (doc.isNull()) return r;
  params::readYaml(doc, r);
  // Relations between fields, at the later key's line.
  IssueCollector issues;
  if (r.robot.nominal_speed_mps > r.robot.max_speed_mps) {
    const YamlValue robot = doc.at("robot");
    const YamlValue at = robot.find("nominal_speed_mps") ? robot.at("nominal_speed_mps") : robot;
    issues.add(at.issue("a speed <= max_speed_mps", at.describe()));
  }
  if (r.crowd.exit_people > r.crowd.min_people) {
    const YamlValue crowd = doc.at("crowd");
    const YamlValue at = crowd.find("exit_people") ? crowd.at("exit_people") : crowd;
    issues.add(at.issue("an integer in [0, min_people]", std::to_string(r.crowd.exit_people)));
  }
  issues.throwIfAny();
  return r;
}

RuleSet loadRuleSet(const std::filesystem::path& path) { return ruleSetFromYaml(loadYamlFile(path)); }

RuleSet defaultRuleSet() {
  const auto p = dataDir() / "navigation" / "rules.yaml";
  std::error_code ec;
  if (std::filesystem::exists(p, ec)) return loadRuleSet(p);
  return RuleSet{};
}

}  // namespace manava::navigation
