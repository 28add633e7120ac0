// Hulls, vertical sweeps and hand contacts (see scene_geometry.h).
#include "manava/situation/scene_geometry.h"

#include <algorithm>
#include <cmath>

#include "manava/world/shape.h"

namespace manava::situation {
namespace {

constexpr double kRayLift = 0.002;  // rays start this far inside the object, so touching is a hit at ~0

double boxDistance(const Vec3& half, const Vec3& p) {
  const Vec3 q = p.cwiseAbs() - half;
  return q.cwiseMax(0.0).norm();  // 0 inside
}

double shapeDistance(const world::Shape& s, const Pose& X_WS, const Vec3& p_W, const WorldHull* hull) {
  const Vec3 p = X_WS.inverse() * p_W;
  if (const auto* b = std::get_if<world::Box>(&s)) return boxDistance(0.5 * b->size, p);
  if (const auto* c = std::get_if<world::Cylinder>(&s)) {
    const double dr = std::max(0.0, std::hypot(p.x(), p.y()) - c->radius);
    const double dz = std::max(0.0, std::abs(p.z()) - 0.5 * c->height);
    return std::hypot(dr, dz);
  }
  if (const auto* sp = std::get_if<world::Sphere>(&s)) return std::max(0.0, p.norm() - sp->radius);
  return hull ? hull->distance(p_W) : std::numeric_limits<double>::infinity();
}

}  // namespace

bool WorldHull::contains(const Vec3& p, double tol) const {
  if (planes.empty()) return false;
  for (const auto& pl : planes)
    if (pl.head<3>().dot(p) > pl[3] + tol) return false;
  return true;
}

bool WorldHull::verticalSpan(double x, double y, double& z_lo, double& z_hi) const {
  z_lo = -std::numeric_limits<double>::infinity();
  z_hi = std::numeric_limits<double>::infinity();
  for (const auto& pl : planes) {
    const double nz = pl[2], rest = pl[3] - pl[0] * x - pl[1] * y;  // nz * z <= rest
    if (std::abs(nz) < 1e-12) {
      if (rest < -1e-9) return false;
    } else if (nz > 0) {
      z_hi = std::min(z_hi, rest / nz);
    } else {
      z_lo = std::max(z_lo, rest / nz);
    }
  }
  return !planes.empty() && z_lo <= z_hi;
}

double WorldHull::distance(const Vec3& p) const {
  double d = 0.0;
  for (const auto& pl : planes) d = std::max(d, pl.head<3>().dot(p) - pl[3]);
  return d;
}

SceneGeometry::SceneGeometry(const world::Scene& scene, const SituationParams& params) : params_(params) {
  const std::size_t n = scene.entities().size();
  hulls_.resize(n);
  previous_.resize(n);
  is_agent_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const EntityId e(static_cast<EntityId::value_type>(i));
    is_agent_[i] = scene.entity(e).kind == world::EntityKind::Agent;
    rebuild(scene, e);
    previous_[i] = scene.entityAabb(e);
  }
  rays_ = std::make_unique<world::RayCaster>(scene);
  refreshContacts(scene);
}

void SceneGeometry::refreshContacts(const world::Scene& scene) {
  contacts_.resize(scene.agents().size());
  for (std::size_t a = 0; a < scene.agents().size(); ++a) {
    const std::size_t arms = scene.agents()[a].model->semantics.arms.size();
    contacts_[a].resize(arms);
    for (std::size_t h = 0; h < arms; ++h)
      contacts_[a][h] = handContacts(scene, AgentId(static_cast<AgentId::value_type>(a)), static_cast<int>(h));
  }
}

SceneGeometry::~SceneGeometry() = default;

void SceneGeometry::rebuild(const world::Scene& scene, EntityId e) {
  WorldHull& h = hulls_[e.value()];
  h = WorldHull{};
  h.box = scene.entityAabb(e);
  if (is_agent_[e.value()]) return;
  const world::Entity& ent = scene.entity(e);
  const world::TriMesh mesh = world::tessellate(ent.shape, 24);
  std::vector<Vec3f> pts;
  pts.reserve(mesh.vertices.size());
  for (const Vec3f& v : mesh.vertices) pts.push_back((ent.X_WE * v.cast<double>()).cast<float>());
  const world::TriMesh hull = world::convexHull(pts);
  for (const Vec3f& v : hull.vertices) h.vertices.push_back(v.cast<double>());
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& v : h.vertices) centroid += v;
  if (!h.vertices.empty()) centroid /= static_cast<double>(h.vertices.size());
  for (const auto& tri : hull.triangles) {
    const Vec3 a = h.vertices[tri[0]], b = h.vertices[tri[1]], c = h.vertices[tri[2]];
    Vec3 n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;
    n.normalize();
    double d = n.dot(a);
    if (n.dot(centroid) > d) {
      n = -n;
      d = -d;
    }
    const bool dup = std::any_of(h.planes.begin(), h.planes.end(), [&](const Eigen::Vector4d& p) {
      return p.head<3>().dot(n) > 1 - 1e-9 && std::abs(p[3] - d) < 1e-7;
    });
    if (!dup) h.planes.emplace_back(n.x(), n.y(), n.z(), d);
  }
}

void SceneGeometry::update(const world::Scene& scene, const std::vector<char>& changed) {
  for (std::size_t i = 0; i < changed.size(); ++i) {
    if (!changed[i]) continue;
    const EntityId e(static_cast<EntityId::value_type>(i));
    previous_[i] = hulls_[i].box;
    rebuild(scene, e);
    // Agents are transparent to sweeps, so their bodies in the BVH never need refreshing.
    if (!is_agent_[i]) rays_->updateEntity(scene, e);
  }
  refreshContacts(scene);
}

SweepHit SceneGeometry::sweep(EntityId e, double dir) const {
  const WorldHull& h = hulls_.at(e.value());
  SweepHit best;
  best.gap = std::numeric_limits<double>::infinity();
  if (h.planes.empty()) return best;
  const int n = params_.objects.sweep_samples;
  const Vec3 lo = h.box.min, size = h.box.size();
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double fx = n == 1 ? 0.5 : 0.02 + 0.96 * i / (n - 1), fy = n == 1 ? 0.5 : 0.02 + 0.96 * j / (n - 1);
      const double x = lo.x() + fx * size.x(), y = lo.y() + fy * size.y();
      double z_lo, z_hi;
      if (!h.verticalSpan(x, y, z_lo, z_hi)) continue;
      world::Ray r;
      r.origin = Vec3f(float(x), float(y), float(dir < 0 ? z_lo + kRayLift : z_hi - kRayLift));
      r.direction = Vec3f(0, 0, float(dir));
      double travelled = 0.0;
      for (int hop = 0; hop < 8; ++hop) {  // pass through agents' bodies
        const world::RayHit hit = rays_->cast(r, e);
        if (!hit.hit()) break;
        const double t = travelled + hit.t;
        if (!is_agent_[hit.entity.value()]) {
          const double gap = std::max(0.0, t - kRayLift);
          if (gap < best.gap) best = SweepHit{hit.entity, gap};
          break;
        }
        travelled = t + 1e-4;
        r.origin = r.origin + r.direction * (hit.t + 1e-4f);
      }
    }
  }
  return best;
}

SweepHit SceneGeometry::sweepDown(EntityId e) const { return sweep(e, -1.0); }
SweepHit SceneGeometry::sweepUp(EntityId e) const { return sweep(e, +1.0); }

std::vector<Vec3> SceneGeometry::handPoints(const world::Scene& scene, AgentId agent, int arm) const {
  const world::Agent& a = scene.agent(agent);
  const int link = a.model->semantics.arms.at(arm).hand_link;
  const Pose& X_WL = a.X_WL.at(link);
  std::vector<Vec3> pts;
  const auto& geoms = a.model->kinematics.links.at(link).geometry;
  if (geoms.empty()) return {X_WL.translation()};
  for (const auto& g : geoms) {
    const Pose X_WG = X_WL * g.X_LG;
    Vec3 half;
    if (const auto* b = std::get_if<world::Box>(&g.shape)) {
      half = 0.5 * b->size;
    } else {
      const Aabb box = world::shapeAabb(g.shape, Pose::Identity());
      half = 0.5 * box.size();
    }
    for (int i = -1; i <= 1; ++i)
      for (int j = -1; j <= 1; ++j)
        for (int k = -1; k <= 1; ++k) pts.push_back(X_WG * Vec3(i * half.x(), j * half.y(), k * half.z()));
  }
  return pts;
}

double SceneGeometry::distance(const world::Scene& scene, EntityId e, const Vec3& p) const {
  const world::Entity& ent = scene.entity(e);
  return shapeDistance(ent.shape, ent.X_WE, p, &hulls_.at(e.value()));
}

std::vector<EntityId> SceneGeometry::handContacts(const world::Scene& scene, AgentId agent, int arm) const {
  const std::vector<Vec3> pts = handPoints(scene, agent, arm);
  const double d = params_.agents.hand_contact_distance;
  Aabb reach;
  for (const Vec3& p : pts) reach.extend(p);
  reach.min.array() -= d;
  reach.max.array() += d;
  std::vector<EntityId> out;
  const world::Agent& me = scene.agent(agent);
  const std::vector<int> own_arm = me.model->kinematics.subtree(me.model->semantics.arms.at(arm).shoulder_link);
  for (std::size_t i = 0; i < scene.entities().size(); ++i) {
    const EntityId e(static_cast<EntityId::value_type>(i));
    if (!hulls_[i].box.overlaps(reach)) continue;
    const auto [first, count] = scene.bodyRange(e);
    bool touch = false;
    for (std::size_t b = first; b < first + count && !touch; ++b) {
      const world::Body& body = scene.bodies()[b];
      if (e == me.entity && std::find(own_arm.begin(), own_arm.end(), body.link) != own_arm.end()) continue;
      const WorldHull* hull = is_agent_[i] ? nullptr : &hulls_[i];
      for (const Vec3& p : pts)
        if (shapeDistance(*body.shape, body.X_WG, p, hull) <= d) {
          touch = true;
          break;
        }
    }
    if (touch) out.push_back(e);
  }
  return out;
}

}  // namespace manava::situation
