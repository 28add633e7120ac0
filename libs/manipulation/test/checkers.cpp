#include "checkers.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "manava/world/collision.h"
#include "manava/world/raycast.h"

namespace manava::manipulation::check {
namespace {

/// Distance along a ray (object frame) to the exact shape, or nullopt.
std::optional<double> rayShape(const world::Shape& s, const Vec3& o, const Vec3& d) {
  if (const auto* b = std::get_if<world::Box>(&s)) {
    double t0 = -1e18, t1 = 1e18;
    for (int i = 0; i < 3; ++i) {
      const double h = 0.5 * b->size[i];
      if (std::abs(d[i]) < 1e-12) {
        if (std::abs(o[i]) > h) return std::nullopt;
        continue;
      }
      double a = (-h - o[i]) / d[i], c = (h - o[i]) / d[i];
      if (a > c) std::swap(a, c);
      t0 = std::max(t0, a);
      t1 = std::min(t1, c);
    }
    if (t0 > t1 || t1 < 0) return std::nullopt;
    return std::max(t0, 0.0);
  }
  if (const auto* c = std::get_if<world::Cylinder>(&s)) {
    std::optional<double> best;
    auto keep = [&](double t) {
      if (t >= 0 && (!best || t < *best)) best = t;
    };
    const double A = d.x() * d.x() + d.y() * d.y(), B = 2 * (o.x() * d.x() + o.y() * d.y()),
                 C = o.x() * o.x() + o.y() * o.y() - c->radius * c->radius;
    if (A > 1e-12 && B * B - 4 * A * C >= 0) {
      for (double sg : {-1.0, 1.0}) {
        const double t = (-B + sg * std::sqrt(B * B - 4 * A * C)) / (2 * A);
        if (std::abs(o.z() + t * d.z()) <= 0.5 * c->height) keep(t);
      }
    }
    if (std::abs(d.z()) > 1e-12)
      for (double zc : {-0.5 * c->height, 0.5 * c->height}) {
        const double t = (zc - o.z()) / d.z();
        const Vec3 p = o + t * d;
        if (p.x() * p.x() + p.y() * p.y() <= c->radius * c->radius) keep(t);
      }
    return best;
  }
  return std::nullopt;
}

std::vector<Pose> links(const world::Agent& a, const Eigen::VectorXd& q) {
  std::vector<Pose> X;
  world::forwardKinematics(a.model->kinematics, a.X_WB, q, X);
  return X;
}

}  // namespace

std::string trajectoryCollision(const world::Scene& scene0, const PlanRequest& req, const Plan& plan, double step) {
  world::Scene scene = scene0;
  world::CollisionWorld cw(scene);
  const world::Agent& robot = scene.agent(req.performer);
  const world::Arm& arm = robot.model->semantics.arms[static_cast<std::size_t>(plan.arm)];
  const std::vector<int> arm_links = robot.model->kinematics.subtree(arm.shoulder_link);
  // Object in the tool frame from the grasp configuration.
  const Pose X_TO =
      links(robot, plan.q_grasp)[static_cast<std::size_t>(arm.hand_link)].inverse() * scene0.entity(req.object).X_WE;
  const Pose X_WO0 = scene0.entity(req.object).X_WE;
  const EntityId robot_e = robot.entity;
  for (const TrajectorySegment& seg : plan.trajectories) {
    const bool placed = seg.name == "release" || seg.name == "retreat";
    for (std::size_t w = 0; w < seg.q.size(); ++w) {
      const Eigen::VectorXd& a = seg.q[w];
      const Eigen::VectorXd& b = w + 1 < seg.q.size() ? seg.q[w + 1] : seg.q[w];
      const int n = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / step)));
      for (int k = 0; k <= n; ++k) {
        Eigen::VectorXd q = plan.q_place;
        const Eigen::VectorXd qa = a + (b - a) * (static_cast<double>(k) / n);
        for (std::size_t i = 0; i < plan.joint_q_index.size(); ++i)
          q[plan.joint_q_index[i]] = qa[static_cast<Eigen::Index>(i)];
        const std::vector<Pose> X = links(robot, q);
        // Before the grasp the object stands where it was; after release it is at the place.
        scene.setEntityPose(
            req.object, seg.holding ? X[static_cast<std::size_t>(arm.hand_link)] * X_TO : (placed ? plan.X_WO : X_WO0));
        cw.updateEntity(scene, req.object);
        world::CollisionRequest creq;
        // The fingers close on the object in the grasp segment and hold it afterwards.
        if (seg.holding || seg.name == "grasp" || placed) creq.ignore.push_back(req.object);
        const auto hits = cw.agentContacts(scene, req.performer, X, arm_links, creq);
        if (!hits.empty()) return fmt::format("{}[{}]: arm touches {}", seg.name, w, scene.entity(hits.front()).name);
        if (cw.selfCollides(scene, req.performer, X)) return fmt::format("{}[{}]: self-collision", seg.name, w);
        if (!seg.holding) continue;
        for (std::size_t e = 0; e < scene.entities().size(); ++e) {
          const EntityId id(static_cast<EntityId::value_type>(e));
          if (id == req.object || id == robot_e) continue;
          if (seg.name == "lift" && w == 0 && k == 0) continue;  // still resting where it was
          if (cw.entitiesCollide(req.object, id)) {
            const bool lifting_off = seg.name == "lift" && scene0.entityAabb(id).max.z() <= X_WO0.translation().z();
            if (!lifting_off) return fmt::format("{}[{}]: held object touches {}", seg.name, w, scene.entity(id).name);
          }
        }
      }
    }
  }
  return {};
}

double visibleFraction(const world::Scene& scene0, const PlanRequest& req, const Plan& plan, bool robot_posed) {
  world::Scene scene = scene0;
  scene.setEntityPose(req.object, plan.X_WO);
  if (robot_posed) scene.setAgentJoints(req.performer, plan.q_place);
  world::RayCaster rc(scene, world::RayCasterParams{48, 1});
  const world::Agent& h = scene.agent(req.target);
  const Vec3 eye =
      (h.X_WL[static_cast<std::size_t>(h.model->semantics.eye_link)] * h.model->semantics.X_LE).translation();
  const world::Shape& shape = scene.entity(req.object).shape;
  const Vec3 c = plan.X_WO.translation();
  const double radius = 0.5 * shapeAabb(shape, Pose::Identity()).size().norm();
  const Vec3 f = (c - eye).normalized();
  const Vec3 u = f.unitOrthogonal(), v = f.cross(u);
  const double dist = (c - eye).norm();
  int ideal = 0, seen = 0;
  const int n = 64;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const Vec3 target = c + radius * ((2.0 * (i + 0.5) / n - 1) * u + (2.0 * (j + 0.5) / n - 1) * v);
      const Vec3 d = (target - eye).normalized();
      const Pose inv = plan.X_WO.inverse();
      const auto t = rayShape(shape, inv * eye, inv.linear() * d);
      if (!t) continue;
      ++ideal;
      world::Ray r;
      r.origin = eye.cast<float>();
      r.direction = d.cast<float>();
      r.t_max = static_cast<float>(dist + 2 * radius);
      const world::RayHit hit = rc.cast(r, h.entity);
      if (hit.entity == req.object) ++seen;
    }
  return ideal ? static_cast<double>(seen) / ideal : 0.0;
}

std::string stabilityProblem(const world::Scene& scene, const Plan& plan, EntityId object) {
  if (!plan.support.valid()) return "no support";
  const world::TriMesh m = world::tessellate(scene.entity(object).shape, 48);
  std::vector<Vec3> pts;
  double zmin = 1e9;
  for (const Vec3f& v : m.vertices) {
    pts.push_back(plan.X_WO * v.cast<double>());
    zmin = std::min(zmin, pts.back().z());
  }
  const Aabb sup = scene.entityAabb(plan.support);
  const double gap = zmin - sup.max.z();
  if (gap < -1e-6 || gap > 0.02) return fmt::format("bottom {:.3f} m from the support top", gap);
  std::vector<Vec2> foot;
  for (const Vec3& p : pts)
    if (p.z() <= zmin + 0.003) foot.emplace_back(p.x(), p.y());
  for (const Vec2& p : foot)
    if (p.x() < sup.min.x() - 1e-6 || p.x() > sup.max.x() + 1e-6 || p.y() < sup.min.y() - 1e-6 ||
        p.y() > sup.max.y() + 1e-6)
      return "footprint leaves the support";
  // COM (the shape's centre for primitives) strictly inside the footprint: it must not be separable
  // from the footprint points by a line through it, i.e. the points surround it in every direction.
  const Vec2 com(plan.X_WO.translation().x(), plan.X_WO.translation().y());
  for (int k = 0; k < 72; ++k) {
    const double a = k * kPi / 36;
    const Vec2 dir(std::cos(a), std::sin(a));
    double best = -1e9;
    for (const Vec2& p : foot) best = std::max(best, (p - com).dot(dir));
    if (best < 1e-3) return "centre of mass not over the footprint";
  }
  return {};
}

}  // namespace manava::manipulation::check
