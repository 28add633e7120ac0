// Attention behaviours as phase machines over fact patterns (see attention_behaviour.h).
#include "manava/situation/attention_behaviour.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <regex>
#include <set>

#include "manava/core/error.h"
#include "manava/core/file_io.h"
#include "manava/core/params.h"
#include "manava/core/yaml_input.h"
#include "manava/situation/detector.h"
#include "manava/world/kinematics.h"

namespace manava::situation {
namespace {

const std::set<std::string> kRoles = {"human", "robot", "target"};

/// Every predicate some registered detector asserts.
const std::set<std::string>& knownPredicates() {
  static const std::set<std::string> all = [] {
    std::set<std::string> s;
    for (const DetectorSpec& d : detectorRegistry())
      for (const std::string& p : d.make()->predicates()) s.insert(p);
    return s;
  }();
  return all;
}

/// "isLookingAt(human, ?)", "hasHandMode(human.?)=manipulation", joined by " & ".
std::vector<FactPattern> parsePatterns(const YamlValue& v, const std::string& text) {
  static const std::regex one(
      R"(^\s*(?:(\w+)\s*:\s*)?(\w+)\(\s*([\w?*]+)(?:\.([\w?*]+))?\s*(?:,\s*([\w?*]+)\s*)?\)\s*(?:=\s*(\w+))?\s*$)");
  std::vector<FactPattern> out;
  std::size_t from = 0;
  while (from <= text.size()) {
    const std::size_t amp = text.find('&', from);
    const std::string piece = text.substr(from, amp == std::string::npos ? std::string::npos : amp - from);
    std::smatch m;
    if (!std::regex_match(piece, m, one))
      v.fail("a fact pattern like isLookingAt(human, ?) or hasHandMode(human.?)=manipulation", "'" + piece + "'");
    FactPattern p{m[2], m[3], m[4], m[5], m[6], piece, m[1]};
    if (!knownPredicates().count(p.predicate)) v.fail("a predicate some detector asserts", "'" + p.predicate + "'");
    out.push_back(std::move(p));
    if (amp == std::string::npos) break;
    from = amp + 1;
  }
  return out;
}

GazeTerm parseTerm(const YamlValue& v) {
  GazeTerm t;
  t.text = v.asString();
  if (t.text.find('(') == std::string::npos) {
    if (!kRoles.count(t.text)) v.fail("a role (human, robot, target) or a fact pattern", "'" + t.text + "'");
    t.role = t.text;
    return t;
  }
  t.patterns = parsePatterns(v, t.text);
  bool looks_for = false;
  for (const FactPattern& p : t.patterns) looks_for = looks_for || p.part == "?" || p.target == "?";
  if (!looks_for) v.fail("a pattern with ? where the gaze target goes", "'" + t.text + "'");
  return t;
}

AttentionPhase parsePhase(const YamlValue& v) {
  v.allowOnly({"phase", "look_at", "until", "min_s", "max_s", "on_timeout"});
  AttentionPhase ph;
  ph.name = v.at("phase").asString();
  const YamlValue look = v.at("look_at");
  if (!look.isSequence() || look.size() == 0) look.fail("a non-empty list of gaze terms", look.describe());
  for (std::size_t i = 0; i < look.size(); ++i) ph.look_at.push_back(parseTerm(look[i]));
  if (auto u = v.find("until"); u && u->asString() != "never") ph.until = parsePatterns(*u, u->asString());
  if (auto m = v.find("min_s")) ph.min_s = m->asNonNegative();
  if (auto m = v.find("max_s")) ph.max_s = m->asNonNegative();
  if (auto o = v.find("on_timeout")) {
    const std::string a = o->asEnum({"next", "fail", "stay"});
    ph.on_timeout = a == "next" ? TimeoutAction::kNext : a == "fail" ? TimeoutAction::kFail : TimeoutAction::kStay;
  }
  return ph;
}

/// Does slot text `want` (role already replaced) accept the fact's value `have`, binding "?"?
bool slotMatches(const std::string& want, const std::string& have, std::string& bound) {
  if (want.empty() || want == "*") return true;
  if (want == "?") {
    if (!bound.empty()) return bound == have;
    bound = have;
    return true;
  }
  return want == have;
}

}  // namespace

AttentionRules loadAttentionRules(const std::filesystem::path& file) {
  const YamlValue root = loadYamlFile(file);
  if (!root.isMap()) root.fail("a mapping of behaviour names to phase lists", root.describe());
  AttentionRules r;
  for (const std::string& name : root.keys()) {
    const YamlValue list = root.at(name);
    if (!list.isSequence() || list.size() == 0) list.fail("a non-empty list of phases", list.describe());
    for (std::size_t i = 0; i < list.size(); ++i) r.behaviours[name].push_back(parsePhase(list[i]));
  }
  return r;
}

const AttentionRules& defaultAttentionRules() {
  static const AttentionRules r = loadAttentionRules(dataDir() / "situation" / "attention.yaml");
  return r;
}

Pose eyePose(const world::Agent& a) {
  const auto& sem = a.model->semantics;
  if (sem.eye_link < 0) return a.X_WB;
  return a.X_WL.at(sem.eye_link) * sem.X_LE;
}

AttentionBehaviour::AttentionBehaviour(const world::Scene& scene, AttentionRequest request, const AttentionRules& rules)
    : scene_(scene), req_(std::move(request)) {
  const SourceLocation here{"attention request", 0, 0};
  auto it = rules.behaviours.find(req_.behaviour);
  if (it == rules.behaviours.end()) {
    std::string names;
    for (const auto& [n, p] : rules.behaviours) names += (names.empty() ? "" : ", ") + n;
    throw InputError(InputIssue{here, "behaviour", "one of " + names, "'" + req_.behaviour + "'"});
  }
  phases_ = it->second;
  for (const auto& [key, name] : {std::pair{"robot", req_.robot}, std::pair{"human", req_.human}})
    if (!scene_.findAgent(name)) throw InputError(InputIssue{here, key, "an agent of the scene", "'" + name + "'"});
  if (scene_.agent(*scene_.findAgent(req_.robot)).model->semantics.eye_link < 0)
    throw InputError(InputIssue{here, "robot", "an agent with an eye (a head to turn)", "'" + req_.robot + "'"});
  bool needs_target = false;
  for (const AttentionPhase& ph : phases_) {
    for (const GazeTerm& t : ph.look_at) needs_target = needs_target || t.role == "target";
    for (const FactPattern& p : ph.until) needs_target = needs_target || p.subject == "target" || p.target == "target";
  }
  for (const AttentionPhase& ph : phases_) {
    std::vector<FactPattern> all = ph.until;
    for (const GazeTerm& t : ph.look_at) all.insert(all.end(), t.patterns.begin(), t.patterns.end());
    for (const FactPattern& p : all)
      if (!p.owner.empty() && !scene_.findAgent(slot(p.owner)))
        throw InputError(InputIssue{here, "owner", "an agent whose beliefs " + p.text + " reads", "'" + p.owner + "'"});
  }
  if (needs_target && !scene_.findEntity(req_.target))
    throw InputError(InputIssue{here, "target", "an entity of the scene (" + req_.behaviour + " needs one)",
                                "'" + req_.target + "'"});
}

const std::string& AttentionBehaviour::phase() const {
  static const std::string none;
  return outcome_ || phase_ >= phases_.size() ? none : phases_[phase_].name;
}

std::string AttentionBehaviour::slot(const std::string& s) const {
  if (s == "human") return req_.human;
  if (s == "robot") return req_.robot;
  if (s == "target") return req_.target;
  return s;
}

std::string AttentionBehaviour::ownerOf(const FactPattern& p) const {
  return p.owner.empty() ? std::string(kRobotOwner) : slot(p.owner);
}

bool AttentionBehaviour::holds(const std::vector<FactPattern>& conj, const FactStore& facts,
                               const std::string& bound_in) const {
  for (const FactPattern& p : conj) {
    bool any = false;
    for (const Fact* f : facts.group(ownerOf(p), p.predicate, slot(p.subject))) {
      std::string bound = bound_in;
      if (slotMatches(slot(p.part), f->key.part, bound) && slotMatches(slot(p.target), f->key.target, bound) &&
          (p.value.empty() || valueText(f->value) == p.value)) {
        any = true;
        break;
      }
    }
    if (!any) return false;
  }
  return true;
}

Vec3 AttentionBehaviour::pointOf(const std::string& entity, const std::string& part) const {
  const EntityId e = *scene_.findEntity(entity);
  const world::Entity& ent = scene_.entity(e);
  if (ent.kind == world::EntityKind::Agent) {
    const world::Agent& a = scene_.agent(ent.agent);
    for (const auto& arm : a.model->semantics.arms)
      if (!part.empty() && arm.side + "_hand" == part) return a.X_WL.at(arm.hand_link).translation();
    if (a.model->semantics.eye_link >= 0) return eyePose(a).translation();
  }
  return scene_.entityAabb(e).center();
}

bool AttentionBehaviour::resolve(const GazeTerm& term, const FactStore& facts, GazeCommand& cmd) const {
  if (!term.role.empty()) {
    const std::string e = slot(term.role);
    if (e == req_.robot) return false;
    cmd.entity = e;
  } else {
    const FactPattern& first = term.patterns.front();
    const bool part_slot = first.part == "?";
    bool found = false;
    for (const Fact* f : facts.group(ownerOf(first), first.predicate, slot(first.subject))) {
      std::string bound;
      if (!slotMatches(slot(first.part), f->key.part, bound) ||
          !slotMatches(slot(first.target), f->key.target, bound) ||
          (!first.value.empty() && valueText(f->value) != first.value))
        continue;
      const std::vector<FactPattern> rest(term.patterns.begin() + 1, term.patterns.end());
      if (bound.empty() || !holds(rest, facts, bound)) continue;
      if (!part_slot && bound == req_.robot) continue;  // the robot cannot look at itself
      cmd.entity = part_slot ? slot(first.subject) : bound;
      cmd.part = part_slot ? bound : "";
      found = true;
      break;
    }
    if (!found) return false;
  }
  if (!scene_.findEntity(cmd.entity)) return false;
  cmd.point = pointOf(cmd.entity, cmd.part);
  cmd.term = term.text;
  return true;
}

void AttentionBehaviour::enter(std::size_t phase, double t) {
  phase_ = phase;
  since_ = t;
  history_.emplace_back(t, phases_[phase].name);
}

void AttentionBehaviour::finish(double t, Outcome o) {
  history_.emplace_back(t, o.ok() ? "done" : "failed");
  outcome_ = std::move(o);
}

GazeCommand AttentionBehaviour::step(const FactStore& facts, double t) {
  if (!started_) {
    started_ = true;
    enter(0, t);
  }
  GazeCommand cmd;
  cmd.t = t;
  if (!outcome_) {
    const AttentionPhase& ph = phases_[phase_];
    const double elapsed = t - since_;
    bool advance = !ph.until.empty() && elapsed >= ph.min_s - 1e-9 && holds(ph.until, facts, "");
    if (!advance && ph.max_s > 0 && elapsed >= ph.max_s - 1e-9 && ph.on_timeout != TimeoutAction::kStay) {
      std::string until;
      for (const FactPattern& p : ph.until) until += (until.empty() ? "" : " & ") + p.text;
      FailureRecord r{ph.name, until, {}, "no " + until + " within " + params::detail::formatNumber(ph.max_s) + " s"};
      if (ph.on_timeout == TimeoutAction::kFail) {
        std::vector<FailureRecord> all = relaxed_;
        all.push_back(r);
        finish(t, Outcome{Status::kTimeout, all});
      } else {
        relaxed_.push_back(r);
        advance = true;
      }
    }
    if (advance && !outcome_) {
      if (phase_ + 1 < phases_.size())
        enter(phase_ + 1, t);
      else
        finish(t, Outcome{relaxed_.empty() ? Status::kExact : Status::kApproximate, relaxed_});
    }
  }
  cmd.finished = outcome_.has_value();
  if (cmd.finished) return cmd;
  cmd.phase = phases_[phase_].name;
  for (const GazeTerm& term : phases_[phase_].look_at)
    if (resolve(term, facts, cmd)) break;
  return cmd;
}

std::map<std::string, double> lookAtJoints(const world::Scene& scene, AgentId agent, const Vec3& p_W) {
  const world::Agent& a = scene.agent(agent);
  const auto& sem = a.model->semantics;
  const auto& kin = a.model->kinematics;
  std::vector<int> joints;
  for (int j : {sem.neck_pan, sem.neck_tilt})
    if (j >= 0) joints.push_back(j);
  std::vector<Pose> X_WL;
  // Azimuth and elevation of p_W in the eye frame of configuration q (forward kinematics only:
  // the scene is not touched).
  auto error = [&](const Eigen::VectorXd& q) {
    world::forwardKinematics(kin, a.X_WB, q, X_WL);
    const Vec3 d = (X_WL.at(sem.eye_link) * sem.X_LE).inverse() * p_W;
    return Eigen::Vector2d(std::atan2(d.y(), d.x()), std::atan2(d.z(), d.head<2>().norm()));
  };
  Eigen::VectorXd q = a.q;
  for (int it = 0; it < 12 && !joints.empty() && sem.eye_link >= 0; ++it) {
    const Eigen::Vector2d e = error(q);
    if (e.norm() < 1e-6) break;
    Eigen::MatrixXd J(2, static_cast<Eigen::Index>(joints.size()));
    for (std::size_t c = 0; c < joints.size(); ++c) {
      Eigen::VectorXd qd = q;
      qd[kin.joints[joints[c]].q_index] += 1e-5;
      J.col(static_cast<Eigen::Index>(c)) = (error(qd) - e) / 1e-5;
    }
    const Eigen::VectorXd step = J.completeOrthogonalDecomposition().solve(-e);
    for (std::size_t c = 0; c < joints.size(); ++c) {
      const auto& jt = kin.joints[joints[c]];
      q[jt.q_index] = std::clamp(q[jt.q_index] + step[static_cast<Eigen::Index>(c)], jt.lower, jt.upper);
    }
  }
  std::map<std::string, double> out;
  for (int j : joints) out[kin.joints[j].name] = q[kin.joints[j].q_index];
  return out;
}

}  // namespace manava::situation
