// Embree-backed ray casting: one triangle geometry per body, world-space vertices.
#include "manava/world/raycast.h"

#include <embree3/rtcore.h>

#include <stdexcept>
#include <string>

#include "manava/world/scene.h"

namespace manava::world {

namespace {
/// Intersect context extended with the entity to skip (Embree passes the context to filters).
struct IgnoreContext {
  RTCIntersectContext base;
  const std::uint32_t* geom_entity;
  std::uint32_t ignore;
};

void ignoreFilter(const RTCFilterFunctionNArguments* args) {
  const auto* ctx = reinterpret_cast<const IgnoreContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const unsigned geom = RTCHitN_geomID(args->hit, args->N, i);
    if (ctx->geom_entity[geom] == ctx->ignore) args->valid[i] = 0;
  }
}
}  // namespace

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  RayCasterParams params;
  std::vector<std::uint32_t> geom_entity;  ///< Embree geometry id -> entity id
  std::vector<std::uint32_t> geom_body;    ///< Embree geometry id -> body index
  std::vector<std::vector<unsigned>> entity_geoms;
  std::vector<TriMesh> local_meshes;  ///< per body, in the body frame
  std::size_t triangles = 0;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  void writeVertices(unsigned geom_id, const Pose& X_WG) {
    RTCGeometry g = rtcGetGeometry(scene, geom_id);
    auto* v = static_cast<float*>(rtcGetGeometryBufferData(g, RTC_BUFFER_TYPE_VERTEX, 0));
    const TriMesh& m = local_meshes[geom_body[geom_id]];
    const Eigen::Matrix3f R = X_WG.linear().cast<float>();
    const Vec3f t = X_WG.translation().cast<float>();
    for (std::size_t i = 0; i < m.vertices.size(); ++i) {
      const Vec3f p = R * m.vertices[i] + t;
      v[3 * i] = p.x();
      v[3 * i + 1] = p.y();
      v[3 * i + 2] = p.z();
    }
  }

  void addBody(std::uint32_t body_index, const Body& b) {
    TriMesh mesh = tessellate(*b.shape, params.curve_segments);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    // Buffers are allocated by Embree; the vertex buffer gets one float of padding for SSE loads.
    rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float),
                            mesh.vertices.size() + 1);
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), mesh.triangles.size()));
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) idx[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
    rtcSetGeometryIntersectFilterFunction(g, nullptr);
    rtcSetGeometryBuildQuality(g, RTC_BUILD_QUALITY_REFIT);
    triangles += mesh.triangles.size();
    local_meshes.push_back(std::move(mesh));
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    if (id != geom_entity.size()) throw std::logic_error("embree geometry ids are not dense");
    geom_entity.push_back(b.entity.value());
    geom_body.push_back(body_index);
    entity_geoms.resize(std::max<std::size_t>(entity_geoms.size(), b.entity.value() + 1));
    entity_geoms[b.entity.value()].push_back(id);
    writeVertices(id, b.X_WG);
    rtcCommitGeometry(g);
  }
};

RayCaster::RayCaster(const Scene& scene, const RayCasterParams& params) : impl_(std::make_unique<Impl>()) {
  impl_->params = params;
  const std::string config = "threads=" + std::to_string(std::max(1, params.threads));
  impl_->device = rtcNewDevice(config.c_str());
  if (!impl_->device) throw std::runtime_error("cannot create an Embree device");
  impl_->scene = rtcNewScene(impl_->device);
  rtcSetSceneFlags(impl_->scene, static_cast<RTCSceneFlags>(RTC_SCENE_FLAG_DYNAMIC | RTC_SCENE_FLAG_ROBUST |
                                                            RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION));
  rtcSetSceneBuildQuality(impl_->scene, RTC_BUILD_QUALITY_LOW);
  impl_->entity_geoms.resize(scene.entities().size());
  const auto& bodies = scene.bodies();
  for (std::size_t i = 0; i < bodies.size(); ++i) impl_->addBody(static_cast<std::uint32_t>(i), bodies[i]);
  rtcCommitScene(impl_->scene);
}

RayCaster::~RayCaster() = default;
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;

void RayCaster::updateEntity(const Scene& scene, EntityId id) {
  const auto& geoms = impl_->entity_geoms.at(id.value());
  const auto& bodies = scene.bodies();
  for (unsigned g : geoms) {
    impl_->writeVertices(g, bodies[impl_->geom_body[g]].X_WG);
    RTCGeometry geom = rtcGetGeometry(impl_->scene, g);
    rtcUpdateGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0);
    rtcCommitGeometry(geom);
  }
  rtcCommitScene(impl_->scene);
}

void RayCaster::castBatch(std::span<const Ray> rays, std::span<RayHit> hits, EntityId ignore) const {
  if (rays.size() != hits.size()) throw std::invalid_argument("castBatch: rays and hits differ in size");
  IgnoreContext ctx;
  rtcInitIntersectContext(&ctx.base);
  ctx.geom_entity = impl_->geom_entity.data();
  ctx.ignore = ignore.value();
  if (ignore.valid()) ctx.base.filter = ignoreFilter;
  ctx.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  constexpr std::size_t kChunk = 256;
  RTCRayHit buf[kChunk];
  for (std::size_t start = 0; start < rays.size(); start += kChunk) {
    const std::size_t n = std::min(kChunk, rays.size() - start);
    for (std::size_t i = 0; i < n; ++i) {
      const Ray& r = rays[start + i];
      RTCRayHit& rh = buf[i];
      rh.ray.org_x = r.origin.x();
      rh.ray.org_y = r.origin.y();
      rh.ray.org_z = r.origin.z();
      rh.ray.dir_x = r.direction.x();
      rh.ray.dir_y = r.direction.y();
      rh.ray.dir_z = r.direction.z();
      rh.ray.tnear = r.t_min;
      rh.ray.tfar = r.t_max;
      rh.ray.mask = ~0u;
      rh.ray.flags = 0;
      rh.ray.time = 0.0f;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect1M(impl_->scene, &ctx.base, buf, static_cast<unsigned>(n), sizeof(RTCRayHit));
    for (std::size_t i = 0; i < n; ++i) {
      RayHit& h = hits[start + i];
      if (buf[i].hit.geomID == RTC_INVALID_GEOMETRY_ID) {
        h = RayHit{};
      } else {
        h.t = buf[i].ray.tfar;
        h.entity = EntityId(impl_->geom_entity[buf[i].hit.geomID]);
        h.body = impl_->geom_body[buf[i].hit.geomID];
      }
    }
  }
}

RayHit RayCaster::cast(const Ray& ray, EntityId ignore) const {
  RayHit h;
  castBatch(std::span<const Ray>(&ray, 1), std::span<RayHit>(&h, 1), ignore);
  return h;
}

std::size_t RayCaster::triangleCount() const { return impl_->triangles; }

}  // namespace manava::world
