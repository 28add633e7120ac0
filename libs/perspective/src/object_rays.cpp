// Object verdicts by exact rays (thesis §4.3.2, §4.3.4): an object is seen when a ray from the eye
// aimed at a point sampled on its surface meets it before anything else, and reached when a
// straight segment from a shoulder to such a point within arm length and the yaw window does.
// Rays run against the scene's shapes (Embree), not the grid, so small or far objects, objects
// standing on a support and objects inside or under others come out as the geometry says, and
// blockers come in the order the straight line meets them.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <unordered_set>
#include <variant>

#include "engine_internal.h"
#include "manava/world/shape.h"

namespace manava::perspective::detail {

namespace {

constexpr double kInset = 5e-4;  ///< samples lie this far inside the surface (m)
constexpr std::size_t kMaxSamples = 96;
constexpr int kMaxBlockers = 8;

std::uint64_t pointKey(const Vec3& p) {
  // 0.1 mm lattice: points of neighbouring triangles sharing an edge collapse.
  const auto q = [](double v) {
    return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::llround(v * 1e4)) & 0x1FFFFF);
  };
  return q(p.x()) | (q(p.y()) << 21) | (q(p.z()) << 42);
}

}  // namespace

void ObjectSamples::build(const world::Scene& scene, EntityId e) {
  if (pts.size() < scene.entities().size()) pts.resize(scene.entities().size());
  std::vector<Vec3>& out = pts[e.value()];
  out.clear();
  const auto [first, count] = scene.bodyRange(e);
  // Spacing from the total area: about 40 points per entity, never closer than 2 cm.
  std::vector<world::TriMesh> meshes;
  double area = 0;
  for (std::size_t b = first; b < first + count; ++b) {
    meshes.push_back(world::tessellate(*scene.bodies()[b].shape, 16));
    const world::TriMesh& m = meshes.back();
    for (const auto& t : m.triangles) {
      const Vec3 a = m.vertices[static_cast<std::size_t>(t[0])].cast<double>();
      area += 0.5 * (m.vertices[static_cast<std::size_t>(t[1])].cast<double>() - a)
                        .cross(m.vertices[static_cast<std::size_t>(t[2])].cast<double>() - a)
                        .norm();
    }
  }
  const double spacing = std::max(0.02, std::sqrt(area / 40.0));
  // Large meshes (robot links): every k-th triangle, its centroid only, so an entity never yields
  // more than a few times kMaxSamples candidates.
  std::size_t tris = 0;
  for (const world::TriMesh& m : meshes) tris += m.triangles.size();
  const std::size_t tri_stride = tris > 4 * kMaxSamples ? (tris + 2 * kMaxSamples - 1) / (2 * kMaxSamples) : 0;
  std::size_t tri_index = 0;
  std::unordered_set<std::uint64_t> seen;
  for (std::size_t b = first; b < first + count; ++b) {
    const world::Body& body = scene.bodies()[b];
    const world::TriMesh& m = meshes[b - first];
    const bool convex = !std::holds_alternative<world::MeshShape>(*body.shape);
    const Vec3 centre = m.bounds().center();
    for (const auto& t : m.triangles) {
      const Vec3 a = m.vertices[static_cast<std::size_t>(t[0])].cast<double>();
      const Vec3 bb = m.vertices[static_cast<std::size_t>(t[1])].cast<double>();
      const Vec3 c = m.vertices[static_cast<std::size_t>(t[2])].cast<double>();
      Vec3 nrm = (bb - a).cross(c - a);
      if (nrm.norm() < 1e-12) continue;
      nrm.normalize();
      if (nrm.dot((a + bb + c) / 3.0 - centre) < 0) nrm = -nrm;
      if (tri_stride > 0) {
        if (tri_index++ % tri_stride != 0) continue;
        out.push_back(body.X_WG * Vec3((a + bb + c) / 3.0 - kInset * nrm));
        continue;
      }
      const double len = std::max({(bb - a).norm(), (c - a).norm(), (c - bb).norm()});
      const int n = std::clamp(static_cast<int>(std::ceil(len / spacing)), 1, 8);
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j <= n - i; ++j) {
          const Vec3 p = a + (double(i) / n) * (bb - a) + (double(j) / n) * (c - a);
          if (!seen.insert(pointKey(p)).second) continue;
          // Inside the shape: towards the centre for convex primitives (strictly inside every face,
          // so a sample on a bottom edge does not graze the support), along the inner normal for meshes.
          const Vec3 to_c = centre - p;
          const Vec3 inner =
              convex && to_c.norm() > 1e-9 ? Vec3(p + kInset * to_c.normalized()) : Vec3(p - kInset * nrm);
          out.push_back(body.X_WG * inner);
        }
    }
  }
  if (out.size() > kMaxSamples) {
    // Every k-th point (the tessellation order spreads them over the faces).
    std::vector<Vec3> kept;
    const double stride = double(out.size()) / kMaxSamples;
    for (std::size_t k = 0; k < kMaxSamples; ++k) kept.push_back(out[static_cast<std::size_t>(k * stride)]);
    out.swap(kept);
  }
}

namespace {

/// Walks a segment from `o` along unit `d` up to `dist`: the entities met before `target`, with
/// the distance of their first hit; returns true when the segment reaches the target (meets it
/// first, or nothing at all).
bool traceTo(const world::RayCaster& rc, const Vec3& o, const Vec3& d, double dist, EntityId target, EntityId self,
             std::int32_t* blk, float* blk_t, int& nblk) {
  nblk = 0;
  world::Ray ray;
  ray.origin = o.cast<float>();
  ray.direction = d.cast<float>();
  ray.t_min = 0.0f;
  ray.t_max = static_cast<float>(dist);
  for (int it = 0; it < 2 * kMaxBlockers; ++it) {
    const world::RayHit hit = rc.cast(ray, self);
    if (!hit.hit() || hit.entity == target) return nblk == 0;
    const auto ent = static_cast<std::int32_t>(hit.entity.value());
    bool dup = false;
    for (int k = 0; k < nblk; ++k) dup = dup || blk[k] == ent;
    if (!dup) {
      if (nblk == kMaxBlockers) return false;
      blk[nblk] = ent;
      blk_t[nblk] = hit.t;
      ++nblk;
    }
    ray.t_min = hit.t + 1e-4f;
    if (ray.t_min >= ray.t_max) break;
  }
  return false;
}

void sortedBlockers(const std::vector<float>& slot, std::vector<EntityId>& out) {
  out.clear();
  std::vector<std::pair<float, std::uint32_t>> list;
  for (std::size_t j = 0; j < slot.size(); ++j)
    if (std::isfinite(slot[j])) list.emplace_back(slot[j], static_cast<std::uint32_t>(j));
  std::sort(list.begin(), list.end());
  for (const auto& [t, j] : list) out.push_back(EntityId(j));
}

}  // namespace

bool inFieldOfView(const Vec3& v_E, double half_h, double half_v) {
  if (v_E.x() <= 0) return false;
  return std::abs(std::atan2(v_E.y(), v_E.x())) <= half_h &&
         std::abs(std::atan2(v_E.z(), std::hypot(v_E.x(), v_E.y()))) <= half_v;
}

bool seesAnySample(const ExactContext& ctx, const Pose& X_WE, EntityId target) {
  const auto& sem = ctx.scene.agent(ctx.agent).model->semantics;
  const EntityId self = ctx.scene.agent(ctx.agent).entity;
  const Vec3 eye = X_WE.translation();
  const Mat3 R_EW = X_WE.linear().transpose();
  std::int32_t blk[kMaxBlockers];
  float blk_t[kMaxBlockers];
  for (const Vec3& p : ctx.samples.pts[target.value()]) {
    const Vec3 v = p - eye;
    const double dist = v.norm();
    if (dist > ctx.params.max_view_distance || dist < 1e-9) continue;
    if (!inFieldOfView(R_EW * v, 0.5 * sem.fov_h, 0.5 * sem.fov_v)) continue;
    int nb = 0;
    if (traceTo(ctx.caster, eye, v / dist, dist, target, self, blk, blk_t, nb)) return true;
  }
  return false;
}

bool reachesAnySample(const ExactContext& ctx, const Vec3& shoulder, double radius, EntityId target) {
  const EntityId self = ctx.scene.agent(ctx.agent).entity;
  std::int32_t blk[kMaxBlockers];
  float blk_t[kMaxBlockers];
  for (const Vec3& p : ctx.samples.pts[target.value()]) {
    const Vec3 v = p - shoulder;
    const double d = v.norm();
    if (d > radius) continue;
    int nb = 0;
    if (traceTo(ctx.caster, shoulder, d > 1e-9 ? Vec3(v / d) : Vec3::UnitX(), d, target, self, blk, blk_t, nb))
      return true;
  }
  return false;
}

void exactSeeObjects(const ExactContext& ctx, const VirtualState& s, SeeResult& r) {
  const std::size_t ne = ctx.scene.entities().size();
  const world::Agent& agent = ctx.scene.agent(ctx.agent);
  const auto& sem = agent.model->semantics;
  const Vec3 eye = s.X_WE.translation();
  const Mat3 R_EW = s.X_WE.linear().transpose();
  r.objects.resize(ne);
  std::vector<float> slot(ne);
  std::int32_t blk[kMaxBlockers];
  float blk_t[kMaxBlockers];
  for (std::size_t e = 0; e < ne; ++e) {
    ObjectSee& o = r.objects[e];
    o.status = SeeStatus::kInvisible;
    o.score = 0;
    o.occluders.clear();
    const EntityId eid(static_cast<std::uint32_t>(e));
    if (eid == agent.entity) continue;
    std::fill(slot.begin(), slot.end(), std::numeric_limits<float>::infinity());
    int n_in = 0, n_vis = 0;
    for (const Vec3& p : ctx.samples.pts[e]) {
      const Vec3 v = p - eye;
      const double dist = v.norm();
      if (dist > ctx.params.max_view_distance || dist < 1e-9) continue;
      if (!inFieldOfView(R_EW * v, 0.5 * sem.fov_h, 0.5 * sem.fov_v)) continue;
      ++n_in;
      int nb = 0;
      if (traceTo(ctx.caster, eye, v / dist, dist, eid, agent.entity, blk, blk_t, nb)) {
        ++n_vis;
        continue;
      }
      for (int k = 0; k < nb; ++k)
        slot[static_cast<std::size_t>(blk[k])] = std::min(slot[static_cast<std::size_t>(blk[k])], blk_t[k]);
    }
    o.status = n_vis > 0 ? SeeStatus::kVisible : n_in > 0 ? SeeStatus::kOccluded : SeeStatus::kInvisible;
    o.score = n_in > 0 ? double(n_vis) / n_in : 0.0;
    if (o.status == SeeStatus::kOccluded) sortedBlockers(slot, o.occluders);
  }
}

namespace {
bool inYawWindow(const Vec3& v, double base_yaw, const ReachWindow& w, bool right) {
  if (std::hypot(v.x(), v.y()) < 1e-9) return true;
  const double phi = wrapAngle(std::atan2(v.y(), v.x()) - base_yaw);
  return right ? (phi >= -w.back_rad - 1e-9 && phi <= w.front_rad + 1e-9)
               : (phi >= -w.front_rad - 1e-9 && phi <= w.back_rad + 1e-9);
}
}  // namespace

const PointReach& ExactReachCache::get(const ExactContext& ctx, std::size_t hand, const Vec3& sh, std::size_t e) {
  std::uint64_t bits[3];
  std::memcpy(bits, sh.data(), sizeof bits);
  const std::uint64_t key = (bits[0] * 0x9E3779B97F4A7C15ull) ^ (bits[1] * 0xC2B2AE3D27D4EB4Full) ^
                            (bits[2] * 0x165667B19E3779F9ull) ^ (static_cast<std::uint64_t>(hand) << 60);
  auto [it, fresh] = index.try_emplace(key, points.size());
  if (fresh) points.emplace_back(ctx.scene.entities().size());
  PointReach& pr = points[it->second][e];
  if (pr.done) return pr;
  pr.done = true;
  const world::Agent& agent = ctx.scene.agent(ctx.agent);
  const world::Arm& arm = agent.model->semantics.arms[hand];
  const double radius = arm.reach_length * ctx.params.reach_scale;
  const ReachWindow w = windowFor(ctx.params, agent);
  const double yaw = baseYaw(agent.X_WB);
  const bool right = arm.side != "left";
  // Candidate samples within arm length and the window, nearest first: the first free segment is
  // the nearest point of the object the hand reaches.
  cand.clear();
  for (const Vec3& p : ctx.samples.pts[e]) {
    const Vec3 v = p - sh;
    const double d = v.norm();
    if (d > radius || !inYawWindow(v, yaw, w, right)) continue;
    cand.emplace_back(d, &p);
  }
  std::sort(cand.begin(), cand.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::int32_t blk[kMaxBlockers];
  float blk_t[kMaxBlockers];
  for (const auto& [d, p] : cand) {
    int nb = 0;
    const Vec3 dir = d > 1e-9 ? Vec3((*p - sh) / d) : Vec3::UnitX();
    if (traceTo(ctx.caster, sh, dir, d, EntityId(static_cast<std::uint32_t>(e)), agent.entity, blk, blk_t, nb)) {
      pr.free_dist = static_cast<float>(d);
      pr.blockers.clear();
      return pr;
    }
    pr.blocked = true;
    for (int k = 0; k < nb; ++k) {
      auto f = std::find_if(pr.blockers.begin(), pr.blockers.end(), [&](const auto& x) { return x.first == blk[k]; });
      if (f == pr.blockers.end())
        pr.blockers.emplace_back(blk[k], blk_t[k]);
      else
        f->second = std::min(f->second, blk_t[k]);
    }
  }
  return pr;
}

void exactReachObjects(const ExactContext& ctx, const VirtualState& s, ExactReachCache& cache, ReachResult& out) {
  const std::size_t ne = ctx.scene.entities().size();
  const world::Agent& agent = ctx.scene.agent(ctx.agent);
  const std::size_t arms = agent.model->semantics.arms.size();
  out.objects.resize(arms);
  std::vector<float> slot(ne);
  for (std::size_t h = 0; h < arms; ++h) {
    out.objects[h].resize(ne);
    for (std::size_t e = 0; e < ne; ++e) {
      ObjectReach& r = out.objects[h][e];
      r.status = ReachStatus::kUnreachable;
      r.obstructors.clear();
      r.distance = std::numeric_limits<double>::infinity();
      if (EntityId(static_cast<std::uint32_t>(e)) == agent.entity) continue;
      bool blocked = false;
      std::fill(slot.begin(), slot.end(), std::numeric_limits<float>::infinity());
      for (const std::vector<Vec3>& step : s.p_WS_steps) {
        const PointReach& pr = cache.get(ctx, h, step[h], e);
        if (std::isfinite(pr.free_dist)) {
          r.status = ReachStatus::kReachable;
          r.distance = std::min(r.distance, static_cast<double>(pr.free_dist));
        }
        if (pr.blocked) blocked = true;
        for (const auto& [b, t] : pr.blockers)
          slot[static_cast<std::size_t>(b)] = std::min(slot[static_cast<std::size_t>(b)], t);
      }
      if (r.status == ReachStatus::kReachable) continue;
      if (blocked) {
        r.status = ReachStatus::kObstructed;
        sortedBlockers(slot, r.obstructors);
      }
    }
  }
}

}  // namespace manava::perspective::detail
