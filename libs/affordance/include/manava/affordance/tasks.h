// Agent–agent affordances (thesis §5.2.4, Eq. 5.1–5.5, §5.3): which agent can perform which basic
// HRI task (give, show, hide, make-accessible, put-away, hide-away) for which other agent, where,
// with which efforts. Tasks are constraint sets ⟨agent, effort, see|reach, true|false⟩ (Eq. 5.4)
// read from data/affordance/tasks.yaml; candidate places are the conjunction of the constrained
// Mightability Maps (Eq. 5.5), a pure bitset computation, then weighted by pluggable criteria and
// sorted. leastEffortTask iterates the agents' efforts upward until the set is non-empty (§5.3).
#pragma once

#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "manava/core/bitset.h"
#include "manava/core/ids.h"
#include "manava/core/params.h"
#include "manava/core/status.h"
#include "manava/perspective/perspective_engine.h"

namespace manava::affordance {

enum class Role : std::uint8_t { kPerformer, kTarget };
const char* roleName(Role r);

/// How a constraint holds its map (YAML `value`): in it (true), not in it (false), hidden (see
/// only: not seen and occluded, i.e. in the field of view of one of the agent's see states up to
/// the level with its line of sight blocked — not merely outside every field of view), or harder
/// (not in the map at the level the agent needs for the query's object now: "harder to see /
/// reach than now", ch. 10 put-away / hide-away; needs the query's object).
enum class Relation : std::uint8_t { kIn, kNotIn, kHidden, kHarderThanNow };

/// One constraint of a task (Eq. 5.4). `effort` unset: the level the effort loop gives the role.
struct TaskConstraint {
  Role role = Role::kTarget;
  perspective::Ability ability = perspective::Ability::kSee;
  bool value = true;  ///< relation == kIn (every other relation takes cells out)
  Relation relation = Relation::kIn;
  std::optional<perspective::Effort> effort;
};

/// Where the candidate places are: free cells (the object is held in space: give, show) or
/// support-plane cells (the object is put down: make-accessible, hide, put-away, hide-away).
enum class TaskDomain : std::uint8_t { kFree, kSupport };

/// A basic task T = ⟨name, parameters, constraints⟩ (Eq. 5.1) with its weighting.
struct TaskSpec {
  std::string name;  ///< "give", "show", "hide", "make-accessible", "put-away", "hide-away"
  TaskDomain domain = TaskDomain::kFree;
  bool cooperative = true;  ///< cooperative: target maps grow by 2·l; competitive: see TaskParams::shrink_factor
  std::vector<TaskConstraint> constraints;
  std::map<std::string, double> weights;  ///< criterion name -> weight (step f)
};

/// The task library. @throws InputError (file, line, key) for bad content: unknown keys, roles,
/// abilities, effort names not in the hierarchy, criteria that are not registered.
struct TaskLibrary {
  std::vector<TaskSpec> tasks;
  const TaskSpec* find(const std::string& name) const;
  std::vector<std::string> names() const;
};
TaskLibrary loadTaskLibrary(const std::filesystem::path& file, const perspective::EffortHierarchy& h);
/// data/affordance/tasks.yaml, loaded once.
const TaskLibrary& defaultTaskLibrary();

/// The effort levels used for one agent.
struct AgentEfforts {
  perspective::Effort see = perspective::Effort::kNone;
  perspective::Effort reach = perspective::Effort::kLimb;
  perspective::Effort of(perspective::Ability a) const { return a == perspective::Ability::kSee ? see : reach; }
};

/// A task request (Eq. 5.3 parameters).
struct TaskQuery {
  std::string task;
  AgentId performer, target;
  std::optional<EntityId> object;  ///< absent: an object of one cell (§5.2.4)
};

/// One weighted candidate place.
struct Candidate {
  std::size_t cell = 0;
  Vec3 xyz = Vec3::Zero();  ///< cell centre, world frame
  double weight = 0.0;
  std::optional<EntityId> support;  ///< supporting entity for support-plane cells
};

/// Cells left after each constraint (the search-space reduction of Fig. 5.9).
struct ReductionStep {
  std::string constraint;  ///< "domain", "target.see(Head_Torso)=true", …
  std::size_t cells = 0;
};

struct TaskResult {
  std::string task;
  AgentId performer, target;
  std::optional<EntityId> object;
  AgentEfforts performer_efforts, target_efforts;
  Outcome outcome;                    ///< kExact with candidates, kInfeasible when none (with the stage)
  Bitset cells;                       ///< the raw candidate set (Eq. 5.5)
  std::vector<Candidate> candidates;  ///< sorted by weight, best first
  std::vector<ReductionStep> reduction;
};

/// Everything a weighting criterion may look at for one query.
struct WeightContext {
  const perspective::PerspectiveEngine& engine;
  const TaskQuery& query;
  AgentEfforts performer, target;
  Vec3 target_eye, target_chest, performer_shoulder;
  std::optional<Vec3> object_position;
  /// The target's cumulative maps per level 0..3 (the evaluator's copies).
  std::array<const Bitset*, perspective::kMapLevels> target_see{}, target_reach{};
};
/// A criterion maps a candidate cell centre to a score in [0, 1] (higher = preferred).
using Criterion = std::function<double(const WeightContext&, std::size_t cell, const Vec3& p_W)>;
/// Registers a criterion under `name` (built in: "comfort", "object", "performer").
void registerCriterion(const std::string& name, Criterion c);
bool hasCriterion(const std::string& name);

/// Criteria of the least-effort loop between the two agents (ch07 ambiguity 5, §8.4).
enum class EffortCriterion : std::uint8_t { kBalance, kMinTarget, kMinPerformer };
/// "balance", "min-target", "min-performer"; nullopt otherwise.
std::optional<EffortCriterion> effortCriterionFrom(const std::string& s);

/// Parameters of the evaluation.
struct TaskParams {
  double grow_factor = 2.0;  ///< cooperative growth radius = grow_factor · l (§5.2.4.1)
  /// competitive: the complement of the target's map grown downwards by shrink_factor · l (the
  /// object's column above a support cell must be unseen / unreached; ambiguity 18)
  double shrink_factor = 1.0;
  std::size_t max_candidates = 0;  ///< keep at most this many sorted candidates (0: all)
  /// Cooperative tasks also grow the performer's `true` maps by grow_factor · l (§5.2.4.1 says "the
  /// corresponding Mightability Maps"; default: the target's only) [INTERP].
  bool grow_performer = false;

  template <class Self, class Visit>
  static void fields(Self& p, Visit&& v) {
    v("grow_factor", p.grow_factor, params::nonNegative());
    v("shrink_factor", p.shrink_factor, params::nonNegative());
    v("max_candidates", p.max_candidates, params::nonNegative());
    v("grow_performer", p.grow_performer);
  }
};

/// Reads the optional `params:` map of a task file (TaskParams::fields, core params facility).
TaskParams loadTaskParams(const std::filesystem::path& file);

/// Evaluates tasks on the Mightability Maps of one engine. Grown maps are memoised per (agent,
/// ability, effort, radius), so repeated queries are bit operations only. The engine must have
/// computed its maps and outlive the evaluator.
class TaskEvaluator {
 public:
  TaskEvaluator(const perspective::PerspectiveEngine& engine, const TaskLibrary& library = defaultTaskLibrary(),
                TaskParams params = {});

  /// Candidate places of one task at the given efforts (Eq. 5.5, steps a–g of Fig. 5.6).
  TaskResult evaluate(const TaskQuery& q, const AgentEfforts& performer, const AgentEfforts& target, bool weigh = true);
  /// Least feasible effort (§5.3): steps k = 0, 1, … give (see, reach) = (k, min(k + 1, 3)) per
  /// agent, bounded by the caps; the order of (performer, target) steps follows `criterion`.
  /// The first non-empty set is returned with the efforts used; kInfeasible when none.
  TaskResult leastEffort(const TaskQuery& q, const perspective::EffortCapLevels& performer_cap,
                         const perspective::EffortCapLevels& target_cap,
                         EffortCriterion criterion = EffortCriterion::kMinTarget);
  /// The candidate count by a per-cell scalar loop (reference for tests and the benchmark).
  std::size_t scalarCount(const TaskQuery& q, const AgentEfforts& performer, const AgentEfforts& target);
  /// Computes every grown map the library may need for these agents (so later queries are pure
  /// bit operations).
  void prepare(const std::vector<AgentId>& agents, std::optional<EntityId> object);

  /// The level a constraint uses: its own, the loop's, or (harder) the one needed for the object
  /// now; nullopt when the object is absent or beyond the maintained levels (nothing is harder).
  std::optional<perspective::Effort> constraintLevel(const TaskConstraint& c, const TaskQuery& q,
                                                     const AgentEfforts& pe, const AgentEfforts& te) const;

  const TaskLibrary& library() const { return library_; }
  const TaskParams& params() const { return params_; }

 private:
  /// Steps f–g of Fig. 5.6: weights from the task's criteria, candidates sorted best first.
  void weighCandidates(TaskResult& r, const TaskSpec& spec, const TaskQuery& q);
  /// The engine's cumulative map (reach: union of the hands), kept once per (agent, ability, level).
  const Bitset& baseMap(AgentId agent, perspective::Ability a, perspective::Effort e);
  const Bitset& constraintMap(const TaskSpec& t, const TaskConstraint& c, AgentId agent, perspective::Effort e,
                              std::optional<EntityId> object);
  /// Cells visible or not occluded in every see state up to level e (the complement of hidden).
  const Bitset& notHiddenMap(AgentId agent, perspective::Effort e);
  const perspective::PerspectiveEngine& engine_;
  const TaskLibrary& library_;
  TaskParams params_;
  Bitset free_, support_;
  std::map<std::tuple<int, int, int, int, int>, Bitset> grown_;  ///< (agent, ability, effort, ±radius mm, hidden)
  std::map<std::tuple<int, int, int>, Bitset> base_;             ///< (agent, ability, level)
  std::map<std::pair<int, int>, Bitset> not_hidden_;             ///< (agent, level)
};

/// The step index's efforts: see = k, reach = min(k + 1, Whole_Body).
AgentEfforts effortsAtStep(int k);
/// Highest step allowed by a cap (−1 when even step 0 exceeds it).
int maxStep(const perspective::EffortCapLevels& cap);

}  // namespace manava::affordance
