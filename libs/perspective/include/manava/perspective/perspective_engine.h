// Mightability Analysis (thesis ch. 4): for every agent, the virtual states it might attain, per
// state what it sees and reaches (places and objects), the Mightability Maps per effort level,
// least feasible efforts with enabling actions, displacement on demand, the visuo-spatial ability
// graph and incremental updates.
#pragma once

#include <deque>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "manava/core/bitset.h"
#include "manava/core/ids.h"
#include "manava/perspective/effort.h"
#include "manava/perspective/perspective_params.h"
#include "manava/perspective/workspace_grid.h"
#include "manava/world/scene.h"

namespace manava::perspective {

enum class SeeStatus : std::uint8_t { kVisible, kOccluded, kInvisible };
enum class ReachStatus : std::uint8_t { kReachable, kObstructed, kUnreachable };
const char* seeStatusName(SeeStatus s);
const char* reachStatusName(ReachStatus s);

/// One virtual state of one agent, as attained (joint values after the collision-limited sweep).
struct VirtualState {
  const StateSpec* spec = nullptr;  ///< into the hierarchy the engine was built with
  Eigen::VectorXd q;                ///< final configuration (the deepest lean/turn step)
  Pose X_WB = Pose::Identity();
  Pose X_WE = Pose::Identity();  ///< eye (see states)
  double lean_rad = 0.0;         ///< lean reached (0 when none)
  double turn_rad = 0.0;         ///< torso yaw reached
  /// Reach states: shoulder point of every arm at every swept step (the map is their union).
  std::vector<std::vector<Vec3>> p_WS_steps;
};

/// What an agent sees of one object in one state (§4.3.1.2, §4.3.2).
struct ObjectSee {
  SeeStatus status = SeeStatus::kInvisible;
  int visible_cells = 0;
  double score = 0.0;               ///< visible object rays / unoccluded object rays (0..1)
  double fov_fraction = 0.0;        ///< visible object rays / all rays of the field of view (Eq. 4.3)
  std::vector<EntityId> occluders;  ///< nearest to the eye first
};

/// What one hand reaches of one object in one state (§4.3.3.2, §4.3.4).
struct ObjectReach {
  ReachStatus status = ReachStatus::kUnreachable;
  int reachable_cells = 0;
  std::vector<EntityId> obstructors;  ///< nearest to the shoulder first
  /// Reachable: distance from the shoulder to the nearest point of the object the hand reaches (m).
  double distance = std::numeric_limits<double>::infinity();
};

/// Place and object results of one see-state.
struct SeeResult {
  Bitset visible, occluded;        ///< invisible = the rest
  std::vector<ObjectSee> objects;  ///< by entity index
};
/// Place and object results of one reach-state, per hand (the agent's arms in model order).
struct ReachResult {
  std::vector<Bitset> reachable, obstructed;
  std::vector<std::vector<ObjectReach>> objects;  ///< [hand][entity]
};

/// Least feasible effort of one agent for one object and ability (§4.7).
struct LeastEffort {
  Effort effort = Effort::kNoPossibleKnown;
  std::vector<std::string> actions;    ///< enabling actions in order
  std::string state;                   ///< achieving virtual state code ("" when none)
  int hand = -1;                       ///< reach: arm index in the agent's model (the nearest of `hands`)
  std::vector<int> hands;              ///< reach: every arm that reaches at this effort, nearest first
  double score = 0.0;                  ///< see: visible fraction in the achieving state
  std::vector<EntityId> blockers;      ///< occluders / obstructors in the least-effort state where it is blocked
  std::optional<Pose> displaced_base;  ///< Displacement: the chosen base pose
};

/// A ranked displacement candidate (§4.5.1.1).
struct DisplacementCandidate {
  Pose X_WB = Pose::Identity();
  double path_length = 0.0;  ///< m on the floor grid
  double lean_rad = 0.0;     ///< lean needed there
  bool standing = true;
};

/// Edge of the visuo-spatial ability graph (Eq. 4.12).
struct AbilityEdge {
  AgentId agent;
  EntityId object;
  Effort see = Effort::kNoPossibleKnown;
  Effort reach = Effort::kNoPossibleKnown;
};

/// Everything computed for one agent.
struct AgentPerspective {
  AgentId agent;
  EffortCapLevels caps;
  std::vector<VirtualState> states;  ///< feasible states, in catalogue order
  std::vector<int> state_of_result;  ///< state index for each see/reach result below
  std::vector<SeeResult> see;        ///< parallel to see_states
  std::vector<int> see_states;
  std::vector<ReachResult> reach;
  std::vector<int> reach_states;
  /// Cumulative maps [level 0..3]: see = visible union; reach = reachable union per hand.
  std::array<Bitset, kMapLevels> see_maps;
  std::array<std::vector<Bitset>, kMapLevels> reach_maps;  ///< [level][hand]
  std::vector<std::array<LeastEffort, 2>> least;           ///< [entity][ability]
};

/// Timings of the last full computation (ms).
struct PerspectiveTiming {
  double grid_ms = 0, states_ms = 0, maps_ms = 0, total_ms = 0;
};

/// What changed since the last computation, for update().
struct SceneChange {
  std::vector<EntityId> moved_entities;  ///< objects / furniture whose pose changed
  std::vector<AgentId> moved_agents;     ///< base or any joint changed
  /// Only neck joints changed. Recomputed like a moved agent (every state of that agent: the head
  /// takes part in the upper-torso sweeps); the other agents see only its cells change.
  std::vector<AgentId> head_turned;
};

/// Request options.
struct ComputeRequest {
  /// The exact reference (benchmark, accuracy tests): per state one ray against the shapes to every
  /// cell centre in view / within reach, no grid, no reuse; object verdicts as always (exact).
  bool naive = false;
};

/// The engine. Holds a reference to the scene (which must outlive it) and its own grid, ray and
/// collision structures. Not thread-safe.
class PerspectiveEngine {
 public:
  /// Builds the grid. @throws InputError for an agent's bad max_effort names or bad params.
  PerspectiveEngine(const world::Scene& scene, const PerspectiveParams& params = {},
                    const EffortHierarchy& hierarchy = defaultEffortHierarchy());
  ~PerspectiveEngine();
  PerspectiveEngine(const PerspectiveEngine&) = delete;
  PerspectiveEngine& operator=(const PerspectiveEngine&) = delete;

  /// Full computation for every agent: states, per-state results, maps, least efforts, on the
  /// scene as it is now (entities moved since the last computation or update are taken in first).
  void computeAll(const ComputeRequest& req = {});
  /// Incremental: recomputes only what `change` touches. Equal to computeAll() afterwards.
  void update(const SceneChange& change);

  const WorkspaceGrid& grid() const { return *grid_; }
  const world::Scene& scene() const { return scene_; }
  const EffortHierarchy& hierarchy() const { return hierarchy_; }
  const PerspectiveParams& params() const { return params_; }
  const std::vector<AgentPerspective>& agents() const { return agents_; }
  const AgentPerspective& agent(AgentId id) const { return agents_.at(id.value()); }
  const PerspectiveTiming& timing() const { return timing_; }

  /// The Mightability Map of (agent, ability, effort, hand): cumulative over levels ≤ effort,
  /// clamped to Whole_Body. hand = -1: union of every hand (see ignores it).
  /// The reference is invalidated by the next compute or update. Repeated calls return the same
  /// bitset (an any-hand union is made once per agent and level): const calls do not grow memory.
  const Bitset& map(AgentId agent, Ability ability, Effort effort, int hand = -1) const;
  /// Cells visible/reachable (hand -1 = any) by the agent in the exact state `code`, or nullptr.
  const Bitset* stateMap(AgentId agent, Ability ability, const std::string& code, int hand = -1) const;

  const LeastEffort& leastEffort(AgentId agent, EntityId object, Ability ability) const;
  /// Any-hand unions made by map() / stateMap() since the last compute or update (bounded by
  /// agents x (levels + reach states)).
  std::size_t cachedUnionCount() const;
  /// Displacement effort (§4.5.1.1) computed on demand: ranked base poses from which the agent
  /// (standing, leaning if needed) reaches (or sees) the object, with a floor path from its base.
  std::vector<DisplacementCandidate> displacement(AgentId agent, EntityId object, Ability ability) const;
  /// Least effort including Displacement: the maintained least effort if found; else displacement.
  LeastEffort leastEffortWithDisplacement(AgentId agent, EntityId object, Ability ability) const;

  /// Visuo-spatial ability graph: one edge per (agent, object).
  std::vector<AbilityEdge> abilityGraph() const;

  /// Object entities (kind Object) in entity order.
  std::vector<EntityId> objects() const;

 private:
  struct Impl;
  void recomputeAgent(std::size_t i, std::vector<VirtualState> states, bool naive);
  void recomputeReach(std::size_t i, bool naive);
  void recomputeSee(std::size_t i, bool naive);
  void refreshSeeObjects(std::size_t i);
  void refreshReachObjects(std::size_t i);
  /// Brings grid, collision and ray structures up to date with entities moved in the scene.
  void syncScene();
  void syncEntity(EntityId e);
  const world::Scene& scene_;
  PerspectiveParams params_;
  EffortHierarchy hierarchy_;
  std::unique_ptr<WorkspaceGrid> grid_;
  std::unique_ptr<Impl> impl_;
  std::vector<AgentPerspective> agents_;
  PerspectiveTiming timing_;
  const Bitset& unionOf(std::size_t key, const std::vector<Bitset>& parts) const;
  /// Any-hand unions by (agent, level or state): node-based, so references stay valid.
  mutable std::unordered_map<std::size_t, Bitset> union_of_;
};

}  // namespace manava::perspective
