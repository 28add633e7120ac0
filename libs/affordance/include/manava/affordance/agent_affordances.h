// Agent–object (take, point, carry), object–agent (put-onto, put-into) and agent–location
// (move-to, point-to) affordances (thesis §5.2.1–5.2.3, spec A15–A17), with least efforts from
// the Mightability Analysis. affordance_facts.h turns them into situation facts.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "manava/affordance/object_database.h"
#include "manava/perspective/perspective_engine.h"

namespace manava::affordance {

/// Parameters (data/affordance/affordances.yaml, read through the core params facility).
struct AffordanceParams {
  /// Heaviest object (kg) an agent carries, by model name ("human", "pr2", …) [INTERP].
  std::map<std::string, double> carry_limit_kg = {{"human", 10.0}, {"pr2", 1.8}, {"jido", 1.0}, {"hrp2", 2.0}};
  double footprint_human = 0.25;  ///< m, radius of the vertical cylinder standing for the agent (move-to)
  double footprint_robot = 0.35;
  double body_height = 1.8;  ///< m, the cylinder's height above the floor
  /// m: a grasp of the holder's hand matches its hold when the grasp's hand link lies this close
  /// to the holder's actual hand link (take from another agent's hand) [INTERP].
  double hold_match = 0.05;
  double hold_match_angle = deg2rad(45);  ///< rad: see matchingHoldGrasp [INTERP]

  template <class Self, class Visit>
  static void fields(Self& p, Visit&& v) {
    v("carry_limit_kg", p.carry_limit_kg, params::nonNegative());
    v("footprint_human", p.footprint_human, params::positive());
    v("footprint_robot", p.footprint_robot, params::positive());
    v("body_height", p.body_height, params::positive());
    v("hold_match", p.hold_match, params::positive());
    v("hold_match_angle_deg", p.hold_match_angle, params::degrees(params::between(0, 180)));
  }
};
/// @throws InputError (file, line, key) for bad content.
AffordanceParams loadAffordanceParams(const std::filesystem::path& file);

/// The hand model name of an agent: "human", "pr2", "jido", or "" when none is known.
std::string handNameOf(const world::Agent& agent);

/// Agent–object affordances of one object (A15).
struct ObjectAffordance {
  EntityId object;
  bool take = false;  ///< a grasp collision-free at the current pose ∧ reachable ∧ visible (within caps)
  perspective::Effort see = perspective::Effort::kNoPossibleKnown;    ///< least see effort
  perspective::Effort reach = perspective::Effort::kNoPossibleKnown;  ///< least reach effort
  int grasp = -1;      ///< index into the hand's grasp list of the best collision-free grasp in place
  int grasps = 0;      ///< grasps of the hand on the object (free-floating)
  bool point = false;  ///< not hidden ∧ not blocked (shoulder line without arm-length limit)
  bool carry = false;  ///< a grasp exists ∧ weight within the agent's limit
  double weight_kg = 0.0, limit_kg = 0.0;
  std::vector<std::string> why_not;  ///< one short reason per false affordance
  /// Take from another agent's hand: the agent whose hand holds the object (situation's isInHandOf
  /// rule: touching the hand, resting on nothing), its arm, and the holder's grasp that matches the
  /// hold (index into the holder hand's grasp list, -1 when none matches). `grasp` is then a grasp
  /// simultaneously compatible with it (Eq. 7.5).
  std::optional<AgentId> holder;
  int holder_arm = -1;
  int holder_grasp = -1;
};

/// Object–agent: places an entity offers to the agent (A16).
struct PlaceAffordance {
  EntityId entity;
  bool into = false;  ///< true: put-into (container open side), false: put-onto (support top)
  perspective::Effort effort = perspective::Effort::kNoPossibleKnown;  ///< least reach effort with a place
  std::size_t cells = 0;                                               ///< places at that effort
  Bitset places;                                                       ///< the cells
};

/// Agent–location (A17).
struct LocationAffordance {
  EntityId entity;              ///< the place entity the location belongs to
  Vec3 p_W = Vec3::Zero();      ///< point-to target
  Vec3 floor_W = Vec3::Zero();  ///< move-to target
  bool move_to = false;         ///< the agent's footprint is free there and a floor path exists
  double path_m = 0.0;          ///< floor path length (m) when move_to
  bool point_to = false;        ///< the shoulder line to the location is not blocked
};

struct AgentAffordances {
  AgentId agent;
  std::vector<ObjectAffordance> objects;
  std::vector<PlaceAffordance> places;
  /// One location per place entity: point-to its place centre; move-to the floor point beside the
  /// entity on the agent's side (footprint radius + one cell out of its bounds).
  std::vector<LocationAffordance> locations;
};

/// Put-onto / put-into places of `entity` for `agent` at `effort` (cumulative reach map): support
/// cells reached; open-side cells reached or whose cell above (the opening's release point) is.
Bitset placesFor(const perspective::PerspectiveEngine& e, AgentId agent, EntityId entity, bool into,
                 perspective::Effort effort);
/// Whether the straight line from any shoulder of the agent (current state) to p crosses no cell
/// occupied by another entity (`ignore` excepted).
bool lineFree(const perspective::PerspectiveEngine& e, AgentId agent, const Vec3& p,
              std::optional<EntityId> ignore = {});
/// Move-to on the floor: the agent as a vertical cylinder; 8-connected search over the grid's
/// floor columns. @returns the path length, or nullopt when no collision-free path exists.
std::optional<double> floorPath(const perspective::PerspectiveEngine& e, AgentId agent, const Vec3& goal_W,
                                const AffordanceParams& p = {});

/// An object in an agent's hand: who holds it, with which arm.
struct Hold {
  AgentId agent;
  int arm = -1;
};
/// For each entity (index = EntityId value), the agent hand holding it, by the situation layer's
/// isInHandOf rule (in contact with the hand, not on a support or the floor; defaults of
/// data/situation/situation.yaml).
std::vector<std::optional<Hold>> heldObjects(const world::Scene& scene);
/// Index of the holder hand's grasp whose hand link lies nearest the holder's actual hand link in
/// the object frame, within `tolerance` (m), among the grasps whose approach points from that hand
/// link to the grasp centre within `max_angle` (rad); -1 when none.
int matchingHoldGrasp(const world::Scene& scene, const Hold& hold, EntityId object, const HandModel& hand,
                      const ObjectProperties& props, double tolerance, double max_angle);

/// Everything above for one agent. `db` supplies the grasps (computed or cached).
AgentAffordances agentAffordances(const perspective::PerspectiveEngine& e, ObjectDatabase& db, AgentId agent,
                                  const AffordanceParams& p = {});
/// {agent, objects[]{id, take, point, carry, efforts{see, reach}, grasp, grasps, weight_kg,
/// limit_kg, why_not[]}, places[]{id, kind, effort, cells}, locations[]{xyz, move_to, path_m,
/// point_to, floor_xyz}}.
nlohmann::json agentAffordancesJson(const AgentAffordances& a, const perspective::PerspectiveEngine& e);

}  // namespace manava::affordance
