// Virtual-state enumeration (thesis §4.5.1, Fig. 4.7): head turns to the neck limits, torso turns
// and leans in steps until the upper torso touches the environment or a joint limit, and the
// standing versions of each, skipping what the agent's kinematics cannot do.
#include <algorithm>
#include <cmath>
#include <map>

#include "engine_internal.h"
#include "manava/world/kinematics.h"
#include "manava/world/shape.h"

namespace manava::perspective::detail {

namespace {

struct Sweeper {
  const world::Scene& scene;
  AgentId id;
  const world::Agent& agent;
  const world::AgentModel& model;
  const world::CollisionWorld& collision;
  world::CollisionRequest req;
  std::vector<Pose> X_WL;
  Aabb* swept = nullptr;

  /// Grows the swept box by the upper-torso geometry at X_WL.
  void grow() {
    if (!swept) return;
    for (int l : model.semantics.upper_torso_links)
      for (const world::LinkGeometry& g : model.kinematics.links[static_cast<std::size_t>(l)].geometry)
        swept->extend(world::shapeAabb(g.shape, X_WL[static_cast<std::size_t>(l)] * g.X_LG));
  }
  bool collides(const Eigen::VectorXd& q) {
    world::forwardKinematics(model.kinematics, agent.X_WB, q, X_WL);
    grow();
    return collision.agentCollides(scene, id, X_WL, model.semantics.upper_torso_links, req);
  }
  int qi(int joint) const { return joint < 0 ? -1 : model.kinematics.joints[static_cast<std::size_t>(joint)].q_index; }
  double lower(int joint) const { return model.kinematics.joints[static_cast<std::size_t>(joint)].lower; }
  double upper(int joint) const { return model.kinematics.joints[static_cast<std::size_t>(joint)].upper; }
};

std::vector<Vec3> shoulders(const world::AgentModel& m, const std::vector<Pose>& X_WL) {
  std::vector<Vec3> p;
  for (const world::Arm& arm : m.semantics.arms)
    p.push_back(X_WL[static_cast<std::size_t>(arm.shoulder_link)].translation());
  return p;
}

}  // namespace

std::vector<VirtualState> enumerateStates(const world::Scene& scene, AgentId id, const world::CollisionWorld& collision,
                                          const PerspectiveParams& params, const EffortHierarchy& hierarchy,
                                          const EffortCapLevels& caps, Aabb* swept) {
  const world::Agent& agent = scene.agent(id);
  const world::AgentModel& model = *agent.model;
  const world::AgentSemantics& sem = model.semantics;
  Sweeper sw{scene, id, agent, model, collision, {}, {}, swept};
  if (swept) *swept = Aabb{};
  std::vector<VirtualState> out;

  // Posture bases: current and (if it can stand and is not standing) standing.
  Eigen::VectorXd q_cur = agent.q;
  std::optional<Eigen::VectorXd> q_stand;
  if (sem.can_stand && agent.posture != "standing") {
    Eigen::VectorXd q = agent.q;
    if (world::applyPosture(model, "standing", q)) q_stand = q;
  }
  // Contacts the upper torso already has (a backrest) do not stop a lean or turn; only new ones do.
  world::forwardKinematics(model.kinematics, agent.X_WB, q_cur, sw.X_WL);
  sw.grow();
  const std::vector<EntityId> current_contacts =
      collision.agentContacts(scene, id, sw.X_WL, sem.upper_torso_links, world::CollisionRequest{{}, true});
  sw.req.ignore = current_contacts;
  if (q_stand && sw.collides(*q_stand)) q_stand.reset();

  const int yaw_q = sw.qi(sem.torso_yaw), lean_q = sw.qi(sem.torso_lean);
  // A contact the lean or turn may ignore is one behind the torso (a backrest, the seat): leaning
  // back one step still touches it. A table touching the torso or arms in front is cleared by
  // leaning back, so it stops a forward lean or a turn like any new contact (Fig. 4.11: the closer
  // to the edge, the less the lean).
  if (lean_q >= 0 && !current_contacts.empty()) {
    Eigen::VectorXd q_back = q_cur;
    q_back[lean_q] -= params.lean_step_rad;
    std::vector<Pose> X_back;
    world::forwardKinematics(model.kinematics, agent.X_WB, q_back, X_back);
    const std::vector<EntityId> back =
        collision.agentContacts(scene, id, X_back, sem.upper_torso_links, world::CollisionRequest{{}, true});
    sw.req.ignore.clear();
    for (EntityId e : current_contacts)
      if (std::find(back.begin(), back.end(), e) != back.end()) sw.req.ignore.push_back(e);
  }
  const int pan_q = sw.qi(sem.neck_pan), tilt_q = sw.qi(sem.neck_tilt);

  /// Steps the torso yaw from its value in q towards `dir` until collision/limit; returns the steps.
  const auto turnSteps = [&](Eigen::VectorXd q, int dir) {
    std::vector<Eigen::VectorXd> steps;
    const double limit = dir > 0 ? sw.upper(sem.torso_yaw) : sw.lower(sem.torso_yaw);
    double y = q[yaw_q];
    while (dir * (limit - y) > 1e-9) {
      const double next =
          dir > 0 ? std::min(limit, y + params.turn_step_rad) : std::max(limit, y - params.turn_step_rad);
      q[yaw_q] = next;
      if (sw.collides(q)) break;
      y = next;
      steps.push_back(q);
    }
    return steps;
  };
  const auto leanSteps = [&](Eigen::VectorXd q) {
    std::vector<Eigen::VectorXd> steps;
    const double limit = sw.upper(sem.torso_lean);
    double l = q[lean_q];
    while (limit - l > 1e-9) {
      const double next = std::min(limit, l + params.lean_step_rad);
      q[lean_q] = next;
      if (sw.collides(q)) break;
      l = next;
      steps.push_back(q);
    }
    return steps;
  };

  // States share their sweeps (a turn serves every head action, both abilities and every level):
  // each sweep and its shoulder points are computed once, keyed by (standing, turn, lean).
  std::map<std::pair<int, int>, std::vector<Eigen::VectorXd>> turn_memo, lean_memo;
  std::map<std::array<int, 3>, std::vector<std::vector<Vec3>>> shoulder_memo;
  for (const StateSpec& spec : hierarchy.states) {
    if (spec.level > caps.of(spec.ability)) continue;
    if (spec.standing && !q_stand) continue;
    if (spec.torso != TorsoTurn::kCurrent && yaw_q < 0) continue;
    if (spec.lean && lean_q < 0) continue;
    if (spec.ability == Ability::kSee && spec.head != HeadAction::kCurrent && pan_q < 0 && tilt_q < 0) continue;
    if (spec.head == HeadAction::kUp && tilt_q < 0) continue;
    if (spec.ability == Ability::kReach && sem.arms.empty()) continue;
    VirtualState vs;
    vs.spec = &spec;
    vs.X_WB = agent.X_WB;
    Eigen::VectorXd q = spec.standing ? *q_stand : q_cur;
    // Sweeps: the list of configurations the state covers (reach takes their union).
    std::vector<Eigen::VectorXd> sweep{q};
    if (spec.torso != TorsoTurn::kCurrent) {
      const int dir = spec.torso == TorsoTurn::kLeft ? +1 : -1;
      const auto key = std::make_pair(int{spec.standing}, dir);
      auto it = turn_memo.find(key);
      if (it == turn_memo.end()) it = turn_memo.emplace(key, turnSteps(q, dir)).first;
      const std::vector<Eigen::VectorXd>& steps = it->second;
      if (steps.empty()) continue;  // cannot turn at all: the state adds nothing
      q = steps.back();
      sweep = steps;
    }
    const int turn_key = spec.torso == TorsoTurn::kCurrent ? 0 : spec.torso == TorsoTurn::kLeft ? 1 : -1;
    if (spec.lean) {
      const auto key = std::make_pair(int{spec.standing}, turn_key);
      auto it = lean_memo.find(key);
      if (it == lean_memo.end()) it = lean_memo.emplace(key, leanSteps(q)).first;
      const std::vector<Eigen::VectorXd>& steps = it->second;
      if (steps.empty()) continue;
      q = steps.back();
      sweep.insert(sweep.end(), steps.begin(), steps.end());
      if (spec.torso != TorsoTurn::kCurrent) sweep = steps;  // turn+lean: lean at the turn limit
    }
    if (spec.ability == Ability::kSee) {
      const double lean = lean_q >= 0 ? q[lean_q] : 0.0;
      const auto clampJ = [&](int joint, double v) { return std::clamp(v, sw.lower(joint), sw.upper(joint)); };
      if (spec.head != HeadAction::kCurrent) {
        // Tilt + is down: up is the lower limit of the neck tilt.
        if (tilt_q >= 0)
          q[tilt_q] = spec.head == HeadAction::kUp
                          ? sw.lower(sem.neck_tilt)
                          : clampJ(sem.neck_tilt, params.straight_head_tilt_rad - (spec.lean ? lean : 0.0));
        if (pan_q >= 0) {
          if (spec.head == HeadAction::kStraight || spec.head == HeadAction::kUp) q[pan_q] = clampJ(sem.neck_pan, 0.0);
          if (spec.head == HeadAction::kLeft) q[pan_q] = sw.upper(sem.neck_pan);
          if (spec.head == HeadAction::kRight) q[pan_q] = sw.lower(sem.neck_pan);
        }
      }
      world::forwardKinematics(model.kinematics, agent.X_WB, q, sw.X_WL);
      vs.X_WE = sw.X_WL[static_cast<std::size_t>(sem.eye_link)] * sem.X_LE;
    } else {
      const std::array<int, 3> key{int{spec.standing}, turn_key, int{spec.lean}};
      auto it = shoulder_memo.find(key);
      if (it == shoulder_memo.end()) {
        std::vector<std::vector<Vec3>> pts;
        for (const Eigen::VectorXd& s : sweep) {
          world::forwardKinematics(model.kinematics, agent.X_WB, s, sw.X_WL);
          pts.push_back(shoulders(model, sw.X_WL));
        }
        it = shoulder_memo.emplace(key, std::move(pts)).first;
      }
      vs.p_WS_steps = it->second;
    }
    vs.q = q;
    vs.lean_rad = lean_q >= 0 ? q[lean_q] - q_cur[lean_q] : 0.0;
    vs.turn_rad = yaw_q >= 0 ? q[yaw_q] - q_cur[yaw_q] : 0.0;
    out.push_back(std::move(vs));
  }
  return out;
}

}  // namespace manava::perspective::detail
