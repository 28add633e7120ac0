// Displacement effort on demand (thesis §4.5.1.1): positions sampled on concentric rings around
// the object out to arm + torso-to-shoulder length, collision-free placement of the standing
// agent facing the object, lean in steps if needed, a path on a floor grid; ranked by path length
// then lean.
#include <algorithm>
#include <cmath>
#include <queue>

#include "engine_internal.h"
#include "manava/world/kinematics.h"

namespace manava::perspective {

namespace {

/// Shortest 8-connected path length on a floor occupancy grid (m), or infinity.
double floorPath(const std::vector<std::uint8_t>& blocked, int nx, int ny, int sx, int sy, int gx, int gy,
                 double cell) {
  const auto inside = [&](int x, int y) { return x >= 0 && y >= 0 && x < nx && y < ny; };
  if (!inside(sx, sy) || !inside(gx, gy) || blocked[static_cast<std::size_t>(gy * nx + gx)])
    return std::numeric_limits<double>::infinity();
  std::vector<double> dist(static_cast<std::size_t>(nx * ny), std::numeric_limits<double>::infinity());
  using Node = std::pair<double, int>;
  std::priority_queue<Node, std::vector<Node>, std::greater<>> open;
  dist[static_cast<std::size_t>(sy * nx + sx)] = 0;
  open.push({0.0, sy * nx + sx});
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > dist[static_cast<std::size_t>(v)]) continue;
    const int x = v % nx, y = v / nx;
    if (x == gx && y == gy) return d * cell;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int X = x + dx, Y = y + dy;
        if (!inside(X, Y) || blocked[static_cast<std::size_t>(Y * nx + X)]) continue;
        const double nd = d + ((dx && dy) ? std::sqrt(2.0) : 1.0);
        if (nd < dist[static_cast<std::size_t>(Y * nx + X)]) {
          dist[static_cast<std::size_t>(Y * nx + X)] = nd;
          open.push({nd, Y * nx + X});
        }
      }
  }
  return std::numeric_limits<double>::infinity();
}

}  // namespace

std::vector<DisplacementCandidate> PerspectiveEngine::displacement(AgentId agent_id, EntityId object,
                                                                   Ability ability) const {
  const world::Agent& agent = scene_.agent(agent_id);
  const world::AgentModel& model = *agent.model;
  const world::AgentSemantics& sem = model.semantics;
  std::vector<DisplacementCandidate> out;
  if (!sem.mobile_base || sem.arms.empty()) return out;
  const Aabb box = scene_.entityAabb(object);
  const Vec3 target = box.center();
  Eigen::VectorXd q = agent.q;
  bool standing = false;
  if (sem.can_stand && world::applyPosture(model, "standing", q)) standing = true;
  // Max radius: arm + torso-to-shoulder length (§4.5.1.1).
  std::vector<Pose> X_WL;
  world::forwardKinematics(model.kinematics, agent.X_WB, q, X_WL);
  double arm = 0, torso = 0;
  for (const world::Arm& a : sem.arms) arm = std::max(arm, a.reach_length * params_.reach_scale);
  if (sem.torso_lean >= 0) {
    const int link = model.kinematics.joints[static_cast<std::size_t>(sem.torso_lean)].child_link;
    torso = (X_WL[static_cast<std::size_t>(sem.arms[0].shoulder_link)].translation() -
             X_WL[static_cast<std::size_t>(link)].translation())
                .norm();
  } else {
    // An agent that cannot lean (a mobile robot): its shoulders' horizontal offset from the base
    // is what the torso adds to the arm.
    for (const world::Arm& a : sem.arms) {
      const Vec3 v = X_WL[static_cast<std::size_t>(a.shoulder_link)].translation() - agent.X_WB.translation();
      torso = std::max(torso, std::hypot(v.x(), v.y()));
    }
  }
  // Base headings tried at each position: facing the object; an agent that cannot lean also turns
  // its base to bring one shoulder closer (its arm, not its torso, must close the distance).
  std::vector<double> yaw_offsets{0.0};
  if (sem.torso_lean < 0)
    for (double d : {30.0, 60.0, 90.0}) {
      yaw_offsets.push_back(deg2rad(d));
      yaw_offsets.push_back(-deg2rad(d));
    }
  const double r_max = arm + torso;
  // Floor grid over the workspace from the workspace grid's columns: a floor cell is blocked where
  // a cell 5 cm..1.8 m high is occupied by anything but the agent itself, grown by the agent's
  // radius (metric, a disc). The agent gets up from what it sits on (a sofa, a chair: an entity it
  // touches whose footprint holds its base point): within the stand-up clearance of its start that
  // seat does not block; everything else does (the table it faces stays an obstacle).
  const world::Workspace& ws = scene_.workspace;
  const double fc = params_.floor_cell;
  const int nx = std::max(1, static_cast<int>(std::ceil((ws.max.x() - ws.min.x()) / fc)));
  const int ny = std::max(1, static_cast<int>(std::ceil((ws.max.y() - ws.min.y()) / fc)));
  std::vector<std::uint8_t> raw(static_cast<std::size_t>(nx * ny), 0), blocked(raw.size(), 0);
  const Vec3 start = agent.X_WB.translation();
  const auto self_owner = static_cast<std::int32_t>(agent.entity.value());
  std::vector<bool> seat(scene_.entities().size(), false);
  for (EntityId c : impl_->collision.agentContacts(scene_, agent_id)) {
    const Aabb b = scene_.entityAabb(c);
    if (start.x() >= b.min.x() && start.x() <= b.max.x() && start.y() >= b.min.y() && start.y() <= b.max.y())
      seat[c.value()] = true;
  }
  const std::size_t ncell = grid_->cellCount();
  for (std::size_t c = 0; c < ncell; ++c) {
    const std::int32_t o = grid_->owner(c);
    if (o == WorkspaceGrid::kFree || o == self_owner) continue;
    const Vec3 p = grid_->center(c);
    if (p.z() < 0.05 || p.z() > 1.8) continue;
    if (seat[static_cast<std::size_t>(o)] &&
        std::hypot(p.x() - start.x(), p.y() - start.y()) <= params_.stand_up_clearance)
      continue;
    const int x = static_cast<int>(std::floor((p.x() - ws.min.x()) / fc)),
              y = static_cast<int>(std::floor((p.y() - ws.min.y()) / fc));
    if (x >= 0 && y >= 0 && x < nx && y < ny) raw[static_cast<std::size_t>(y * nx + x)] = 1;
  }
  const int infl = static_cast<int>(std::ceil(params_.agent_radius / fc));
  const double half_cell = 0.5 * std::max(fc, grid_->cell());
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      if (!raw[static_cast<std::size_t>(y * nx + x)]) continue;
      for (int dy = -infl; dy <= infl; ++dy)
        for (int dx = -infl; dx <= infl; ++dx) {
          // Centre-to-centre within the radius plus half a cell: the obstacle may reach the cell's edge.
          if (std::hypot(dx, dy) * fc > params_.agent_radius + half_cell) continue;
          const int X = x + dx, Y = y + dy;
          if (X >= 0 && Y >= 0 && X < nx && Y < ny) blocked[static_cast<std::size_t>(Y * nx + X)] = 1;
        }
    }
  const int sx = static_cast<int>(std::floor((start.x() - ws.min.x()) / fc)),
            sy = static_cast<int>(std::floor((start.y() - ws.min.y()) / fc));
  // Where it sits or stands now is free, whatever the growth says.
  if (sx >= 0 && sy >= 0 && sx < nx && sy < ny) blocked[static_cast<std::size_t>(sy * nx + sx)] = 0;
  const detail::ExactContext ectx{scene_, agent_id, params_, impl_->caster, impl_->samples};
  const double step = params_.displacement_step;
  for (double r = params_.displacement_min_radius; r <= r_max + 1e-9; r += step) {
    const int n_arc = std::max(8, static_cast<int>(std::ceil(2 * kPi * r / step)));
    for (int k = 0; k < n_arc; ++k) {
      const double a = 2 * kPi * k / n_arc;
      const Vec3 base(target.x() + r * std::cos(a), target.y() + r * std::sin(a), 0.0);
      for (double yaw_off : yaw_offsets) {
        const double yaw = std::atan2(target.y() - base.y(), target.x() - base.x()) + yaw_off;
        const Pose X_WB = makePose(base, Vec3(0, 0, yaw));
        world::forwardKinematics(model.kinematics, X_WB, q, X_WL);
        if (impl_->collision.agentCollides(scene_, agent_id, X_WL)) continue;
        // Lean in steps until the object is reached/seen, upper-torso collision or the limit.
        Eigen::VectorXd qq = q;
        double lean = 0;
        bool ok = false;
        while (true) {
          world::forwardKinematics(model.kinematics, X_WB, qq, X_WL);
          if (lean > 0 && impl_->collision.agentCollides(scene_, agent_id, X_WL, sem.upper_torso_links)) break;
          // Exact tests against the shapes (rays to the object's samples, full field of view).
          if (ability == Ability::kReach) {
            for (const world::Arm& arm_s : sem.arms) {
              const Vec3 sh = X_WL[static_cast<std::size_t>(arm_s.shoulder_link)].translation();
              if (detail::reachesAnySample(ectx, sh, arm_s.reach_length * params_.reach_scale, object)) ok = true;
              if (ok) break;
            }
          } else {
            ok = detail::seesAnySample(ectx, X_WL[static_cast<std::size_t>(sem.eye_link)] * sem.X_LE, object);
          }
          if (ok || sem.torso_lean < 0) break;
          const int qi = model.kinematics.joints[static_cast<std::size_t>(sem.torso_lean)].q_index;
          const double upper = model.kinematics.joints[static_cast<std::size_t>(sem.torso_lean)].upper;
          if (qq[qi] >= upper - 1e-9) break;
          qq[qi] = std::min(upper, qq[qi] + params_.lean_step_rad);
          lean += params_.lean_step_rad;
        }
        if (!ok) continue;
        const int gx = static_cast<int>(std::floor((base.x() - ws.min.x()) / fc)),
                  gy = static_cast<int>(std::floor((base.y() - ws.min.y()) / fc));
        // The full-body check at the goal passed: its floor cell is free whatever the growth says.
        if (gx < 0 || gy < 0 || gx >= nx || gy >= ny) continue;
        const std::size_t gi = static_cast<std::size_t>(gy * nx + gx);
        const std::uint8_t was = blocked[gi];
        blocked[gi] = 0;
        const double path = floorPath(blocked, nx, ny, sx, sy, gx, gy, fc);
        blocked[gi] = was;
        if (!std::isfinite(path)) continue;
        out.push_back({X_WB, path, lean, standing});
        break;  // the first heading that works at this position
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) {
    return a.path_length != b.path_length ? a.path_length < b.path_length : a.lean_rad < b.lean_rad;
  });
  if (out.size() > static_cast<std::size_t>(params_.displacement_max_candidates))
    out.resize(static_cast<std::size_t>(params_.displacement_max_candidates));
  return out;
}

LeastEffort PerspectiveEngine::leastEffortWithDisplacement(AgentId agent, EntityId object, Ability ability) const {
  LeastEffort le = leastEffort(agent, object, ability);
  if (le.effort != Effort::kNoPossibleKnown) return le;
  if (agents_.at(agent.value()).caps.of(ability) < Effort::kDisplacement) return le;
  const auto cands = displacement(agent, object, ability);
  if (cands.empty()) return le;
  le.effort = Effort::kDisplacement;
  le.actions = {"move_to"};
  if (cands.front().standing && scene_.agent(agent).posture != "standing")
    le.actions.insert(le.actions.begin(), "stand_up");
  if (cands.front().lean_rad > 0) le.actions.push_back("lean_forward");
  le.state = "D";
  le.displaced_base = cands.front().X_WB;
  return le;
}

}  // namespace manava::perspective
