// Effort hierarchy file reader and cap parsing (thesis §4.4, Fig. 4.5(a), Fig. 4.7).
#include "manava/perspective/effort.h"

#include <mutex>

#include "manava/core/file_io.h"
#include "manava/core/yaml_input.h"

namespace manava::perspective {

const char* abilityName(Ability a) { return a == Ability::kSee ? "see" : "reach"; }

bool EffortHierarchy::parse(Ability a, const std::string& text, Effort& out) const {
  const auto& row = names[static_cast<int>(a)];
  for (int i = 0; i < kEffortLevels; ++i)
    if (row[static_cast<std::size_t>(i)] == text) {
      out = static_cast<Effort>(i);
      return true;
    }
  return false;
}

EffortHierarchy loadEffortHierarchy(const std::filesystem::path& file) {
  const YamlValue root = loadYamlFile(file);
  IssueCollector issues;
  EffortHierarchy h;
  root.allowOnly({"levels", "states"});
  const YamlValue levels = root.at("levels");
  levels.allowOnly({"see", "reach"});
  for (int a = 0; a < 2; ++a) {
    const YamlValue row = levels.at(a == 0 ? "see" : "reach");
    if (!row.isSequence() || row.size() != kEffortLevels) {
      issues.add(row.issue("a list of 6 level names", row.describe()));
      continue;
    }
    for (std::size_t i = 0; i < kEffortLevels; ++i) h.names[static_cast<std::size_t>(a)][i] = row[i].asString();
  }
  issues.throwIfAny();
  const YamlValue states = root.at("states");
  for (std::size_t i = 0; i < states.size(); ++i) {
    const YamlValue s = states[i];
    s.allowOnly({"code", "ability", "level", "actions", "posture", "head", "torso", "lean"});
    StateSpec spec;
    spec.code = s.at("code").asString();
    spec.ability = s.at("ability").asEnum({"see", "reach"}) == "see" ? Ability::kSee : Ability::kReach;
    const int level = s.at("level").asInt();
    if (level < 0 || level >= kMapLevels) {
      issues.add(s.at("level").issue("a maintained level 0..3", std::to_string(level)));
      continue;
    }
    spec.level = static_cast<Effort>(level);
    const YamlValue acts = s.at("actions");
    for (std::size_t k = 0; k < acts.size(); ++k) spec.actions.push_back(acts[k].asString());
    spec.standing = s.at("posture").asEnum({"current", "standing"}) == "standing";
    if (auto head = s.find("head")) {
      const std::string v = head->asEnum({"current", "straight", "left", "right", "up"});
      spec.head = v == "current"    ? HeadAction::kCurrent
                  : v == "straight" ? HeadAction::kStraight
                  : v == "left"     ? HeadAction::kLeft
                  : v == "up"       ? HeadAction::kUp
                                    : HeadAction::kRight;
    }
    const std::string t = s.at("torso").asEnum({"current", "left", "right"});
    spec.torso = t == "current" ? TorsoTurn::kCurrent : t == "left" ? TorsoTurn::kLeft : TorsoTurn::kRight;
    spec.lean = s.at("lean").asBool();
    h.states.push_back(std::move(spec));
  }
  issues.throwIfAny();
  return h;
}

const EffortHierarchy& defaultEffortHierarchy() {
  static const EffortHierarchy h = loadEffortHierarchy(dataDir() / "perspective" / "efforts.yaml");
  return h;
}

EffortCapLevels parseEffortCaps(const EffortHierarchy& h, const std::string& agent, const std::string& see,
                                const std::string& reach, const SourceLocation& where) {
  EffortCapLevels caps;
  IssueCollector issues;
  const auto one = [&](Ability a, const std::string& text, Effort& out) {
    if (text.empty()) return;
    if (!h.parse(a, text, out)) {
      std::string expected = "one of";
      for (const auto& n : h.names[static_cast<int>(a)]) expected += " " + n;
      issues.add({where, agent + ".max_effort." + abilityName(a), expected, "'" + text + "'"});
    }
  };
  one(Ability::kSee, see, caps.see);
  one(Ability::kReach, reach, caps.reach);
  issues.throwIfAny();
  return caps;
}

}  // namespace manava::perspective
