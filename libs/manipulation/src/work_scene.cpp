#include "work_scene.h"

#include <algorithm>

#include "manava/core/random.h"

namespace manava::manipulation {

SurfaceSamples sampleSurface(const world::Shape& shape, int count) {
  const world::TriMesh m = world::tessellate(shape, 16);
  std::vector<double> cum;
  double total = 0;
  for (const Eigen::Vector3i& t : m.triangles) {
    const Vec3 a = m.vertices[t[0]].cast<double>(), b = m.vertices[t[1]].cast<double>(),
               c = m.vertices[t[2]].cast<double>();
    total += 0.5 * (b - a).cross(c - a).norm();
    cum.push_back(total);
  }
  SurfaceSamples s;
  if (total <= 0) return s;
  Rng rng(0x5eed);
  for (int i = 0; i < count; ++i) {
    const double r = rng.uniform(0.0, total);
    const std::size_t k = static_cast<std::size_t>(std::lower_bound(cum.begin(), cum.end(), r) - cum.begin());
    const Eigen::Vector3i& t = m.triangles[std::min(k, m.triangles.size() - 1)];
    const Vec3 a = m.vertices[t[0]].cast<double>(), b = m.vertices[t[1]].cast<double>(),
               c = m.vertices[t[2]].cast<double>();
    double u = rng.uniform(), v = rng.uniform();
    if (u + v > 1) {
      u = 1 - u;
      v = 1 - v;
    }
    Vec3 n = (b - a).cross(c - a).normalized();
    const Vec3 p = a + u * (b - a) + v * (c - a);
    if (n.dot(p) < 0) n = -n;  // primitives are convex and centred: outward points away from the origin
    s.p.push_back(p);
    s.n.push_back(n);
  }
  return s;
}

WorkScene::WorkScene(const world::Scene& scene, AgentId robot, EntityId object)
    : scene_(scene), cw_(scene_), rc_(scene_, world::RayCasterParams{16, 1}), robot_(robot), object_(object) {
  robot_entity_ = scene_.agent(robot).entity;
  for (std::size_t i = 0; i < scene_.entities().size(); ++i)
    aabbs_.push_back(scene_.entityAabb(EntityId(static_cast<EntityId::value_type>(i))));
}

void WorkScene::placeObject(const Pose& X_WO) {
  scene_.setEntityPose(object_, X_WO);
  cw_.updateEntity(scene_, object_);
  object_dirty_ = true;
}

void WorkScene::poseRobot(const Eigen::VectorXd& q) {
  if (q.size() == scene_.agent(robot_).q.size() && q == scene_.agent(robot_).q) return;  // already there
  scene_.setAgentJoints(robot_, q);
  robot_dirty_ = true;
}

void WorkScene::syncRays() {
  if (object_dirty_) rc_.updateEntity(scene_, object_);
  if (robot_dirty_) rc_.updateEntity(scene_, robot_entity_);
  object_dirty_ = robot_dirty_ = false;
}

std::string WorkScene::robotContact(const std::vector<Pose>& X_WL, const std::vector<int>& links,
                                    const std::vector<EntityId>& ignore, bool self_check) const {
  world::CollisionRequest req;
  req.ignore = ignore;
  const auto hits = cw_.agentContacts(scene_, robot_, X_WL, links, req);
  if (!hits.empty()) return scene_.entity(hits.front()).name;
  if (self_check && cw_.selfCollides(scene_, robot_, X_WL)) return "itself";
  return {};
}

std::string WorkScene::objectContact(const std::vector<EntityId>& ignore) const {
  Aabb ob = scene_.entityAabb(object_);
  ob.min -= Vec3::Constant(1e-3);
  ob.max += Vec3::Constant(1e-3);
  for (std::size_t i = 0; i < scene_.entities().size(); ++i) {
    const EntityId e(static_cast<EntityId::value_type>(i));
    if (e == object_ || e == robot_entity_ || std::find(ignore.begin(), ignore.end(), e) != ignore.end()) continue;
    if (!ob.overlaps(aabbs_[i])) continue;  // broad phase: bounds of the entities that do not move
    if (cw_.entitiesCollide(object_, e)) return scene_.entity(e).name;
  }
  return {};
}

double WorkScene::visibleFraction(const Vec3& eye, EntityId viewer, const SurfaceSamples& s) {
  syncRays();
  const Pose& X = scene_.entity(object_).X_WE;
  std::vector<world::Ray> rays;
  std::vector<double> dist;
  for (std::size_t i = 0; i < s.p.size(); ++i) {
    const Vec3 p = X * s.p[i];
    const Vec3 d = p - eye;
    const double len = d.norm();
    if (len < 1e-6 || (X.linear() * s.n[i]).dot(-d) <= 0) continue;  // back-facing: self-occluded
    world::Ray r;
    r.origin = eye.cast<float>();
    r.direction = (d / len).cast<float>();
    r.t_max = static_cast<float>(len + 0.01);
    rays.push_back(r);
    dist.push_back(len);
  }
  if (rays.empty()) return 0.0;
  std::vector<world::RayHit> hits(rays.size());
  rc_.castBatch(rays, hits, viewer);
  int seen = 0;
  for (std::size_t i = 0; i < hits.size(); ++i)
    if (hits[i].entity == object_ && hits[i].t >= dist[i] - 0.01) ++seen;
  return static_cast<double>(seen) / static_cast<double>(rays.size());
}

}  // namespace manava::manipulation
