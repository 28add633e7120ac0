// Affordances as situation facts (thesis §5.2–5.3 results in the §5.4 fact model): what each agent
// can do to objects, at places and for other agents, with the least effort, stated through the
// situation layer's Fact model (robot-owned facts, one group per (predicate, agent)) so that a
// FactStore holds them next to the geometric facts. docs/affordance.md "Facts" lists each rule.
//
//   canTake(agent, object)      = least reach effort; details see/reach efforts, grasp, from
//   canPoint(agent, object)     = least see effort (not hidden, shoulder line free)
//   canCarry(agent, object)     = true (a grasp, weight within the agent's limit); details kg
//   canPutOnto(agent, entity)   = least reach effort with a support place; details cells
//   canPutInto(agent, entity)   = least reach effort with an open-side place; details cells
//   canMoveTo(agent, entity)    = floor path length (m) to the spot beside the entity
//   canPointTo(agent, entity)   = true (the shoulder line to the place centre is free)
//   canGive / canShow / canHide / canMakeAccessible / canPutAway / canHideAway (performer, target)
//                               = the performer's least reach effort of the task (§5.3 loop);
//                                 details both agents' see/reach efforts, the candidate count and
//                                 the best candidate.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "manava/affordance/agent_affordances.h"
#include "manava/affordance/tasks.h"
#include "manava/situation/fact_store.h"

namespace manava::affordance {

/// The facts of one (predicate, subject agent) group: every fact that holds now (possibly none).
struct FactGroup {
  std::string predicate, subject;
  std::vector<situation::Assertion> facts;
};

struct AffordanceFactsRequest {
  /// Object of the agent–agent tasks (maps grown / shrunk by its size); none: a one-cell object.
  std::optional<EntityId> task_object;
  EffortCriterion criterion = EffortCriterion::kMinTarget;
  bool tasks = true;  ///< also the agent–agent task facts
};

/// The predicate of an agent–agent task: "give" -> "canGive", "make-accessible" -> "canMakeAccessible".
std::string taskPredicate(const std::string& task);
/// Every predicate this layer states (agent–object, object–agent, agent–location, then the tasks
/// of `library`).
std::vector<std::string> affordancePredicates(const TaskLibrary& library = defaultTaskLibrary());

/// Agent–object, object–agent and agent–location facts of one agent from its affordances.
std::vector<FactGroup> agentFacts(const AgentAffordances& a, const perspective::PerspectiveEngine& e);
/// Agent–agent task facts with `performer` as the subject: the least-effort loop of every task of
/// the evaluator's library towards every other agent, within both agents' caps.
std::vector<FactGroup> taskFacts(TaskEvaluator& ev, const perspective::PerspectiveEngine& e, AgentId performer,
                                 const AffordanceFactsRequest& req = {});

/// Every fact group of every agent (agentAffordances + taskFacts).
std::vector<FactGroup> affordanceFacts(const perspective::PerspectiveEngine& e, ObjectDatabase& db,
                                       const AffordanceParams& p, TaskEvaluator& ev,
                                       const AffordanceFactsRequest& req = {});

/// Replaces the robot-owned groups in the store at time t (facts that stopped holding close).
/// @returns the number of changes logged.
int writeFacts(situation::FactStore& store, const std::vector<FactGroup>& groups, double t);

}  // namespace manava::affordance
