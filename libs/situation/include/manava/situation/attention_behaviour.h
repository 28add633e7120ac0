// Attention behaviours of a robot (thesis §5.4.3, spec A23, scenario S16): requests a supervisor
// makes of the robot's gaze, built on the facts of the situation layer.
//   share  — look where the human is looking (isLookingAt, else isPointingAt, else at the human);
//   fetch  — look at the human until they look back, then at the target until they look at it;
//   focus  — look at the human's hand that is in manipulation mode (a holding hand first).
// Each behaviour is data (data/situation/attention.yaml): a list of phases, each with the gaze
// terms it tries in order and the fact that ends it. A behaviour only says where to look; moving
// the head there is the robot's controller (lookAtJoints gives the neck angles for a point).
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/math.h"
#include "manava/core/status.h"
#include "manava/situation/fact_store.h"
#include "manava/world/scene.h"

namespace manava::situation {

/// One fact pattern of a rule, parsed from "pred(subject, target)=value" or "pred(subject.part)",
/// optionally prefixed by whose facts it reads: "human:isOn(target, table)" is the human's belief
/// (theory of mind), no prefix the robot's own facts. Slots hold a role (human, robot, target), an
/// entity name, "?" (what the rule looks for) or "*" (anything). Several patterns joined by " & "
/// must all hold with the same "?".
struct FactPattern {
  std::string predicate, subject, part, target, value;  ///< empty part/target/value: no constraint
  std::string text;                                     ///< as written, for messages
  std::string owner;                                    ///< a role or agent; empty: the robot
};

/// Where a phase looks: a role ("human", "robot", "target") or a conjunction of patterns whose
/// "?" names an entity (target slot) or a body part of the subject (part slot, e.g. a hand).
struct GazeTerm {
  std::string role;
  std::vector<FactPattern> patterns;
  std::string text;
};

enum class TimeoutAction { kNext, kFail, kStay };

struct AttentionPhase {
  std::string name;
  std::vector<GazeTerm> look_at;
  std::vector<FactPattern> until;  ///< empty: never ends by itself
  double min_s = 0.0;              ///< the `until` fact counts only after this long in the phase
  double max_s = 0.0;              ///< 0: no time limit
  TimeoutAction on_timeout = TimeoutAction::kNext;
};

/// Behaviours by name ("share", "fetch", "focus").
struct AttentionRules {
  std::map<std::string, std::vector<AttentionPhase>> behaviours;
};

/// Strict reader: unknown keys, unknown roles or predicates, malformed patterns → InputError with
/// file, line and key.
AttentionRules loadAttentionRules(const std::filesystem::path& file);
/// data/situation/attention.yaml.
const AttentionRules& defaultAttentionRules();

struct AttentionRequest {
  std::string behaviour;  ///< a key of AttentionRules::behaviours
  std::string robot;      ///< the agent whose gaze this drives
  std::string human;      ///< the agent attended to
  std::string target;     ///< fetch: the entity to draw attention to; empty otherwise
};

/// Where to look at time t and why.
struct GazeCommand {
  double t = 0.0;
  std::string phase;          ///< current phase ("" once finished)
  std::string entity;         ///< entity looked at; empty when no term resolved (hold the head still)
  std::string part;           ///< body part of `entity` for a hand ("right_hand"), else empty
  Vec3 point = Vec3::Zero();  ///< world point to aim the eye at (an agent's eye, a hand, a box centre)
  std::string term;           ///< the gaze term that resolved
  bool finished = false;
};

class AttentionBehaviour {
 public:
  /// @throws InputError when the behaviour, the agents or the target are not in the scene/rules.
  AttentionBehaviour(const world::Scene& scene, AttentionRequest request,
                     const AttentionRules& rules = defaultAttentionRules());

  /// Advances the phase machine on the robot's facts at time t (non-decreasing) and says where to look.
  GazeCommand step(const FactStore& facts, double t);

  /// kExact once every phase ended by its fact; kApproximate when a phase timed out into the next;
  /// kTimeout when a phase with on_timeout fail ran out; nullopt while running. Failures name the
  /// phase (stage) and its `until` (constraint).
  std::optional<Outcome> outcome() const { return outcome_; }
  const std::string& phase() const;
  /// Phase changes so far: (time, phase entered or "done"/"failed").
  const std::vector<std::pair<double, std::string>>& history() const { return history_; }

 private:
  bool holds(const std::vector<FactPattern>& conj, const FactStore& facts, const std::string& bound) const;
  bool resolve(const GazeTerm& term, const FactStore& facts, GazeCommand& cmd) const;
  std::string slot(const std::string& s) const;  ///< role → entity name
  std::string ownerOf(const FactPattern& p) const;
  Vec3 pointOf(const std::string& entity, const std::string& part) const;
  void enter(std::size_t phase, double t);
  void finish(double t, Outcome o);

  const world::Scene& scene_;
  AttentionRequest req_;
  std::vector<AttentionPhase> phases_;
  std::size_t phase_ = 0;
  double since_ = 0.0;
  bool started_ = false;
  std::vector<FailureRecord> relaxed_;
  std::optional<Outcome> outcome_;
  std::vector<std::pair<double, std::string>> history_;
};

/// Neck pan and tilt (joint name → radians, within the joint limits) that point the agent's eye
/// axis at p_W: Newton steps on the eye-frame azimuth and elevation with a numeric Jacobian, so it
/// works for any model with a neck (people and robots), by forward kinematics alone.
std::map<std::string, double> lookAtJoints(const world::Scene& scene, AgentId agent, const Vec3& p_W);

/// The eye frame of an agent (its +x axis is the gaze).
Pose eyePose(const world::Agent& a);

}  // namespace manava::situation
