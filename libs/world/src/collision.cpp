// FCL-backed collision queries. One fcl::CollisionObject per body; a dynamic AABB tree for the
// broad phase. Agent queries move private copies of the agent's link objects to the given poses.
#include "manava/world/collision.h"

#include <fcl/fcl.h>

#include <algorithm>
#include <map>
#include <set>

#include "manava/world/scene.h"

namespace manava::world {

namespace {
using GeometryPtr = std::shared_ptr<fcl::CollisionGeometryd>;

/// Bodies closer than this touch. FCL's narrow phase treats exactly touching faces (an object
/// resting on a table) as separate; manava's contract is that touching is contact.
constexpr double kTouchTolerance = 1e-4;  // m

/// A collision object whose world AABB is inflated by the touch tolerance, so that the broad
/// phase also reports bodies that only touch (rounding leaves them a hair apart).
class CollisionObject : public fcl::CollisionObjectd {
 public:
  CollisionObject(const GeometryPtr& g, const fcl::Transform3d& tf) : fcl::CollisionObjectd(g, tf) { inflate(); }
  void refresh() {
    computeAABB();
    inflate();
  }

 private:
  void inflate() { aabb.expand(fcl::Vector3d::Constant(kTouchTolerance)); }
};

GeometryPtr makeGeometry(const Shape& s) {
  if (const auto* b = std::get_if<Box>(&s)) return std::make_shared<fcl::Boxd>(b->size);
  if (const auto* c = std::get_if<Cylinder>(&s)) return std::make_shared<fcl::Cylinderd>(c->radius, c->height);
  if (const auto* sp = std::get_if<Sphere>(&s)) return std::make_shared<fcl::Sphered>(sp->radius);
  const auto& m = std::get<MeshShape>(s);
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> verts;
  std::vector<fcl::Triangle> tris;
  for (const auto& v : m.mesh->vertices) verts.emplace_back(v.cast<double>());
  for (const auto& t : m.mesh->triangles) tris.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(verts, tris);
  model->endModel();
  return model;
}

fcl::Transform3d toFcl(const Pose& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = p.linear();
  t.translation() = p.translation();
  return t;
}

bool collide(const fcl::CollisionObjectd& a, const fcl::CollisionObjectd& b) {
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  if (fcl::collide(&a, &b, req, res) > 0) return true;
  if (!a.getAABB().overlap(b.getAABB())) return false;
  fcl::DistanceRequestd dreq;
  fcl::DistanceResultd dres;
  fcl::distance(&a, &b, dreq, dres);
  return dres.min_distance <= kTouchTolerance;
}

/// Per-model cache: geometries per link body, and the allowed-collision pairs (link indices).
struct ModelCache {
  std::vector<std::pair<int, GeometryPtr>> link_geoms;  // (link, geometry) in body order
  std::vector<Pose> X_LG;
  std::set<std::pair<int, int>> allowed;
};
}  // namespace

struct CollisionWorld::Impl {
  std::vector<std::unique_ptr<CollisionObject>> objects;  // per body
  std::vector<EntityId> body_entity;
  std::vector<std::pair<std::size_t, std::size_t>> entity_bodies;
  std::unique_ptr<fcl::DynamicAABBTreeCollisionManagerd> manager;
  mutable std::map<const AgentModel*, ModelCache> model_caches;

  const ModelCache& cacheFor(const AgentModel& model) const;
};

namespace {
/// Collision objects of every link geometry of a model placed at link poses X (world or model frame).
std::vector<CollisionObject> placeLinkObjects(const ModelCache& cache, const std::vector<Pose>& X) {
  std::vector<CollisionObject> objs;
  objs.reserve(cache.link_geoms.size());
  for (std::size_t i = 0; i < cache.link_geoms.size(); ++i)
    objs.emplace_back(cache.link_geoms[i].second, toFcl(X[cache.link_geoms[i].first] * cache.X_LG[i]));
  return objs;
}

/// Pairs of links whose bodies touch in a reference configuration are allowed to touch always:
/// they are adjacent segments modelled with overlapping primitives (MoveIt's SRDF does the same).
void markTouchingPairs(const AgentModel& model, const Eigen::VectorXd& q, ModelCache& cache) {
  std::vector<Pose> X;
  forwardKinematics(model.kinematics, Pose::Identity(), q, X);
  const std::size_t n = cache.link_geoms.size();
  const std::vector<CollisionObject> objs = placeLinkObjects(cache, X);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const int a = cache.link_geoms[i].first, b = cache.link_geoms[j].first;
      if (a == b) continue;
      if (collide(objs[i], objs[j])) cache.allowed.insert({std::min(a, b), std::max(a, b)});
    }
}
}  // namespace

const ModelCache& CollisionWorld::Impl::cacheFor(const AgentModel& model) const {
  auto it = model_caches.find(&model);
  if (it != model_caches.end()) return it->second;
  ModelCache cache;
  const auto& kin = model.kinematics;
  for (std::size_t l = 0; l < kin.links.size(); ++l)
    for (const auto& g : kin.links[l].geometry) {
      cache.link_geoms.emplace_back(static_cast<int>(l), makeGeometry(g.shape));
      cache.X_LG.push_back(g.X_LG);
    }
  // Links joined by a joint always touch at the joint. A link without geometry (a frame between two
  // joints, e.g. the KUKA LWR's roll joints) is merged into its parent for this rule, as MoveIt's
  // default collision matrix does: otherwise the two primitive segments around an elbow count as a
  // self-collision from about 85° of bend on, far inside the joint's limits.
  for (const auto& j : kin.joints) {
    int parent = j.parent_link;
    while (kin.links[static_cast<std::size_t>(parent)].geometry.empty() &&
           kin.links[static_cast<std::size_t>(parent)].parent_joint >= 0)
      parent =
          kin.joints[static_cast<std::size_t>(kin.links[static_cast<std::size_t>(parent)].parent_joint)].parent_link;
    cache.allowed.insert({std::min(j.parent_link, j.child_link), std::max(j.parent_link, j.child_link)});
    cache.allowed.insert({std::min(parent, j.child_link), std::max(parent, j.child_link)});
  }
  markTouchingPairs(model, kin.neutral(), cache);
  for (const auto& [name, preset] : model.semantics.postures) {
    Eigen::VectorXd q = kin.neutral();
    if (applyPosture(model, name, q)) markTouchingPairs(model, q, cache);
  }
  return model_caches.emplace(&model, std::move(cache)).first->second;
}

CollisionWorld::CollisionWorld(const Scene& scene) : impl_(std::make_unique<Impl>()) {
  const auto& bodies = scene.bodies();
  impl_->entity_bodies.resize(scene.entities().size());
  for (std::size_t e = 0; e < scene.entities().size(); ++e)
    impl_->entity_bodies[e] = scene.bodyRange(EntityId(static_cast<EntityId::value_type>(e)));
  impl_->manager = std::make_unique<fcl::DynamicAABBTreeCollisionManagerd>();
  for (std::size_t i = 0; i < bodies.size(); ++i) {
    auto obj = std::make_unique<CollisionObject>(makeGeometry(*bodies[i].shape), toFcl(bodies[i].X_WG));
    obj->setUserData(reinterpret_cast<void*>(i + 1));  // 0 marks query objects
    impl_->manager->registerObject(obj.get());
    impl_->objects.push_back(std::move(obj));
    impl_->body_entity.push_back(bodies[i].entity);
  }
  impl_->manager->setup();
}

CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

void CollisionWorld::updateEntity(const Scene& scene, EntityId id) {
  const auto [first, count] = impl_->entity_bodies.at(id.value());
  std::vector<fcl::CollisionObjectd*> moved;
  for (std::size_t i = first; i < first + count; ++i) {
    impl_->objects[i]->setTransform(toFcl(scene.bodies()[i].X_WG));
    impl_->objects[i]->refresh();
    moved.push_back(impl_->objects[i].get());
  }
  impl_->manager->update(moved);
}

std::vector<EntityId> CollisionWorld::agentContacts(const Scene& scene, AgentId agent, const std::vector<Pose>& X_WL,
                                                    const std::vector<int>& links, const CollisionRequest& req) const {
  const Agent& a = scene.agent(agent);
  const ModelCache& cache = impl_->cacheFor(*a.model);
  struct Data {
    const Impl* impl;
    EntityId self;
    const CollisionRequest* req;
    std::vector<EntityId> hits;
  } data{impl_.get(), a.entity, &req, {}};
  auto callback = [](fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) -> bool {
    auto* d = static_cast<Data*>(cdata);
    // One of the two is the query object (no user data); the other is a registered body.
    fcl::CollisionObjectd* env = o1->getUserData() ? o1 : o2;
    fcl::CollisionObjectd* query = env == o1 ? o2 : o1;
    const EntityId e = d->impl->body_entity[reinterpret_cast<std::size_t>(env->getUserData()) - 1];
    if (e == d->self) return false;
    if (std::find(d->req->ignore.begin(), d->req->ignore.end(), e) != d->req->ignore.end()) return false;
    if (std::find(d->hits.begin(), d->hits.end(), e) != d->hits.end()) return false;
    if (collide(*query, *env)) d->hits.push_back(e);
    return !d->req->all_contacts && !d->hits.empty();
  };
  for (std::size_t i = 0; i < cache.link_geoms.size(); ++i) {
    const int link = cache.link_geoms[i].first;
    if (!links.empty() && std::find(links.begin(), links.end(), link) == links.end()) continue;
    CollisionObject q(cache.link_geoms[i].second, toFcl(X_WL[link] * cache.X_LG[i]));
    q.setUserData(nullptr);
    impl_->manager->collide(&q, &data, callback);
    if (!req.all_contacts && !data.hits.empty()) break;
  }
  std::sort(data.hits.begin(), data.hits.end());
  return data.hits;
}

std::vector<EntityId> CollisionWorld::agentContacts(const Scene& scene, AgentId agent,
                                                    const CollisionRequest& req) const {
  return agentContacts(scene, agent, scene.agent(agent).X_WL, {}, req);
}

bool CollisionWorld::selfCollides(const Scene& scene, AgentId agent, const std::vector<Pose>& X_WL) const {
  const Agent& a = scene.agent(agent);
  const ModelCache& cache = impl_->cacheFor(*a.model);
  const std::size_t n = cache.link_geoms.size();
  const std::vector<CollisionObject> objs = placeLinkObjects(cache, X_WL);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      const int la = cache.link_geoms[i].first, lb = cache.link_geoms[j].first;
      if (la == lb || cache.allowed.count({std::min(la, lb), std::max(la, lb)})) continue;
      if (collide(objs[i], objs[j])) return true;
    }
  return false;
}

bool CollisionWorld::entitiesCollide(EntityId a, EntityId b) const {
  const auto [fa, na] = impl_->entity_bodies.at(a.value());
  const auto [fb, nb] = impl_->entity_bodies.at(b.value());
  for (std::size_t i = fa; i < fa + na; ++i)
    for (std::size_t j = fb; j < fb + nb; ++j)
      if (collide(*impl_->objects[i], *impl_->objects[j])) return true;
  return false;
}

std::vector<std::pair<EntityId, EntityId>> CollisionWorld::allContacts() const {
  std::set<std::pair<EntityId, EntityId>> pairs;
  struct Data {
    const Impl* impl;
    std::set<std::pair<EntityId, EntityId>>* pairs;
  } data{impl_.get(), &pairs};
  impl_->manager->collide(&data, [](fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* cdata) -> bool {
    auto* d = static_cast<Data*>(cdata);
    const EntityId a = d->impl->body_entity[reinterpret_cast<std::size_t>(o1->getUserData()) - 1];
    const EntityId b = d->impl->body_entity[reinterpret_cast<std::size_t>(o2->getUserData()) - 1];
    if (a == b || d->pairs->count({std::min(a, b), std::max(a, b)})) return false;
    if (collide(*o1, *o2)) d->pairs->insert({std::min(a, b), std::max(a, b)});
    return false;
  });
  return {pairs.begin(), pairs.end()};
}

double CollisionWorld::distance(EntityId a, EntityId b) const {
  const auto [fa, na] = impl_->entity_bodies.at(a.value());
  const auto [fb, nb] = impl_->entity_bodies.at(b.value());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = fa; i < fa + na; ++i)
    for (std::size_t j = fb; j < fb + nb; ++j) {
      fcl::DistanceRequestd req;
      fcl::DistanceResultd res;
      fcl::distance(impl_->objects[i].get(), impl_->objects[j].get(), req, res);
      best = std::min(best, std::max(0.0, res.min_distance));
    }
  return best;
}

}  // namespace manava::world
