// An object's shape ready for grasp synthesis: triangles with outward normals, the centre of
// mass, an Embree BVH for surface rays and an FCL BVH for hand-box collision tests.
#include <embree3/rtcore.h>
#include <fcl/fcl.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

#include "geometry_internal.h"
#include "manava/affordance/object_database.h"

namespace manava::affordance {

namespace {

void fnv(std::uint64_t& h, const void* data, std::size_t n) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
}

fcl::Transform3d toFcl(const Pose& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = p.linear();
  t.translation() = p.translation();
  return t;
}

}  // namespace

std::uint64_t shapeHash(const world::Shape& shape) {
  std::uint64_t h = 1469598103934665603ull;
  const std::string kind = world::shapeKind(shape);
  fnv(h, kind.data(), kind.size());
  if (const auto* b = std::get_if<world::Box>(&shape)) {
    fnv(h, b->size.data(), 3 * sizeof(double));
  } else if (const auto* c = std::get_if<world::Cylinder>(&shape)) {
    fnv(h, &c->radius, sizeof(double));
    fnv(h, &c->height, sizeof(double));
  } else if (const auto* s = std::get_if<world::Sphere>(&shape)) {
    fnv(h, &s->radius, sizeof(double));
  } else if (const auto& m = std::get<world::MeshShape>(shape); m.mesh) {
    for (const auto& v : m.mesh->vertices) fnv(h, v.data(), 3 * sizeof(float));
    for (const auto& t : m.mesh->triangles) fnv(h, t.data(), 3 * sizeof(int));
  }
  return h;
}

struct ObjectGeometry::Impl {
  world::TriMesh mesh;
  std::vector<Vec3> normals;  // outward, per triangle
  ShapeInfo info;
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> bvh;
  std::unique_ptr<fcl::CollisionObjectd> object;

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  // Signed-volume centre of mass; the hull's when the mesh is open or inside out.
  void massProperties() {
    double vol = 0.0;
    Vec3 c = Vec3::Zero();
    for (const auto& t : mesh.triangles) {
      const Vec3 a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                 d = mesh.vertices[t[2]].cast<double>();
      const double v = a.dot(b.cross(d)) / 6.0;
      vol += v;
      c += v * (a + b + d) / 4.0;
    }
    const bool inside_out = vol < 0.0;
    if (inside_out) {
      vol = -vol;
      c = -c;
    }
    info.bounds = mesh.bounds();
    info.com = vol > 1e-12 ? Vec3(c / vol) : info.bounds.center();
    if (!info.bounds.contains(info.com)) info.com = info.bounds.center();
    info.longest_side = info.bounds.size().maxCoeff();
    normals.resize(mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const auto& t = mesh.triangles[i];
      const Vec3 a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
                 d = mesh.vertices[t[2]].cast<double>();
      Vec3 n = (b - a).cross(d - a);
      const double len = n.norm();
      n = len > 0 ? Vec3(n / len) : Vec3::UnitZ();
      normals[i] = inside_out ? Vec3(-n) : n;
    }
  }

  void buildEmbree() {
    device = rtcNewDevice("threads=1");
    if (!device) throw std::runtime_error("cannot create an Embree device");
    scene = rtcNewScene(device);
    RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                          3 * sizeof(float), mesh.vertices.size() + 1));
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) std::memcpy(v + 3 * i, mesh.vertices[i].data(), 12);
    auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                               3 * sizeof(unsigned), mesh.triangles.size()));
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) idx[3 * i + k] = static_cast<unsigned>(mesh.triangles[i][k]);
    rtcCommitGeometry(g);
    rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
    rtcCommitScene(scene);
  }

  void buildFcl() {
    bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
    std::vector<fcl::Vector3d> verts;
    std::vector<fcl::Triangle> tris;
    verts.reserve(mesh.vertices.size());
    for (const auto& p : mesh.vertices) verts.emplace_back(p.cast<double>());
    for (const auto& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
    bvh->beginModel();
    bvh->addSubModel(verts, tris);
    bvh->endModel();
    object = std::make_unique<fcl::CollisionObjectd>(bvh, fcl::Transform3d::Identity());
    object->computeAABB();
  }
};

ObjectGeometry::ObjectGeometry(const world::Shape& shape, int curve_segments) : impl_(std::make_unique<Impl>()) {
  impl_->mesh = world::tessellate(shape, curve_segments);
  if (impl_->mesh.triangles.empty()) throw std::invalid_argument("object shape has no triangles");
  impl_->info.hash = shapeHash(shape);
  impl_->massProperties();
  impl_->buildEmbree();
  impl_->buildFcl();
}
ObjectGeometry::~ObjectGeometry() = default;
ObjectGeometry::ObjectGeometry(ObjectGeometry&&) noexcept = default;
ObjectGeometry& ObjectGeometry::operator=(ObjectGeometry&&) noexcept = default;

const world::TriMesh& ObjectGeometry::mesh() const { return impl_->mesh; }
const ShapeInfo& ObjectGeometry::info() const { return impl_->info; }
const std::vector<Vec3>& ObjectGeometry::normals() const { return impl_->normals; }

bool boxesOverlap(const std::vector<HandBox>& a, const Pose& X_OA, const std::vector<HandBox>& b, const Pose& X_OB) {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> bo;
  for (const auto& y : b) {
    bo.push_back(std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Boxd>(y.size), toFcl(X_OB * y.X_GB)));
    bo.back()->computeAABB();
  }
  for (const auto& x : a) {
    fcl::CollisionObjectd ao(std::make_shared<fcl::Boxd>(x.size), toFcl(X_OA * x.X_GB));
    ao.computeAABB();
    for (const auto& o : bo) {
      if (!ao.getAABB().overlap(o->getAABB())) continue;
      fcl::CollisionRequestd req;
      fcl::CollisionResultd res;
      if (fcl::collide(&ao, o.get(), req, res) > 0) return true;
    }
  }
  return false;
}

bool ObjectGeometry::collides(const std::vector<HandBox>& boxes, const Pose& X_OG) const {
  for (const auto& b : boxes) {
    auto box = std::make_shared<fcl::Boxd>(b.size);
    fcl::CollisionObjectd obj(box, toFcl(X_OG * b.X_GB));
    obj.computeAABB();
    if (!obj.getAABB().overlap(impl_->object->getAABB())) continue;
    fcl::CollisionRequestd req;
    fcl::CollisionResultd res;
    if (fcl::collide(impl_->object.get(), &obj, req, res) > 0) return true;
  }
  return false;
}

bool ObjectGeometry::ray(const Vec3& origin, const Vec3& dir, double t_max, double& t, Vec3& normal) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(origin.x());
  rh.ray.org_y = static_cast<float>(origin.y());
  rh.ray.org_z = static_cast<float>(origin.z());
  rh.ray.dir_x = static_cast<float>(dir.x());
  rh.ray.dir_y = static_cast<float>(dir.y());
  rh.ray.dir_z = static_cast<float>(dir.z());
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = static_cast<float>(t_max);
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  t = rh.ray.tfar;
  normal = impl_->normals[rh.hit.primID];
  return true;
}

}  // namespace manava::affordance
