// Stable placements on a plane (thesis §7.4.3, Eq. 7.4): facets of the object's convex hull
// (Qhull triangles merged when coplanar within 3 mm), kept when the centre of mass projects
// strictly inside the facet, scored by the distance of that projection to the nearest edge.
#include <algorithm>
#include <cmath>

#include "manava/affordance/object_database.h"

namespace manava::affordance {

namespace {

struct Facet {
  Vec3 normal;
  double offset;  // normal · x = offset on the plane
  std::vector<Vec3> points;
  double area = 0.0;
};

double cross2(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// Andrew's monotone chain: counter-clockwise hull indices of 2D points.
std::vector<int> hull2d(const std::vector<Vec2>& p) {
  std::vector<int> idx(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) idx[i] = static_cast<int>(i);
  std::sort(idx.begin(), idx.end(),
            [&](int a, int b) { return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && p[a].y() < p[b].y()); });
  std::vector<int> h(2 * idx.size());
  int k = 0;
  for (int i : idx) {
    while (k >= 2 && cross2(p[h[k - 2]], p[h[k - 1]], p[i]) <= 0) --k;
    h[k++] = i;
  }
  for (int j = static_cast<int>(idx.size()) - 2, t = k + 1; j >= 0; --j) {
    const int i = idx[j];
    while (k >= t && cross2(p[h[k - 2]], p[h[k - 1]], p[i]) <= 0) --k;
    h[k++] = i;
  }
  h.resize(std::max(0, k - 1));
  return h;
}

std::vector<Facet> mergedFacets(const world::TriMesh& hull, double merge) {
  std::vector<Facet> facets;
  const double cos_tol = std::cos(deg2rad(2.0));
  for (const auto& t : hull.triangles) {
    const Vec3 a = hull.vertices[t[0]].cast<double>(), b = hull.vertices[t[1]].cast<double>(),
               c = hull.vertices[t[2]].cast<double>();
    const Vec3 e = (b - a).cross(c - a);
    if (e.norm() < 1e-12) continue;
    const Vec3 n = e.normalized();
    Facet* into = nullptr;
    for (auto& f : facets)
      if (f.normal.dot(n) > cos_tol && std::abs(f.normal.dot(a) - f.offset) < merge &&
          std::abs(f.normal.dot(b) - f.offset) < merge && std::abs(f.normal.dot(c) - f.offset) < merge) {
        into = &f;
        break;
      }
    if (!into) {
      facets.push_back(Facet{n, n.dot(a), {}, 0.0});
      into = &facets.back();
    }
    into->points.insert(into->points.end(), {a, b, c});
    into->area += 0.5 * e.norm();
  }
  return facets;
}

}  // namespace

Pose StablePlacement::at(double yaw) const {
  Pose R = Pose::Identity();
  R.linear() = Eigen::AngleAxisd(yaw, Vec3::UnitZ()).toRotationMatrix();
  return R * X_SO;
}

std::vector<StablePlacement> stablePlacements(const ObjectGeometry& obj, const GraspParams& params) {
  const auto& mesh = obj.mesh();
  const world::TriMesh hull = world::convexHull(mesh.vertices);
  const Vec3 com = obj.info().com;
  std::vector<StablePlacement> out;
  for (const Facet& f : mergedFacets(hull, params.facet_merge)) {
    // Orthonormal basis (e1, e2) of the facet plane with e1 × e2 = outward normal.
    const Vec3 a = std::abs(f.normal.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
    const Vec3 e1 = a.cross(f.normal).normalized(), e2 = f.normal.cross(e1);
    std::vector<Vec2> p2;
    for (const auto& p : f.points) p2.emplace_back(e1.dot(p), e2.dot(p));
    const std::vector<int> h = hull2d(p2);
    if (h.size() < 3) continue;
    const Vec2 c(e1.dot(com), e2.dot(com));
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < h.size(); ++i) {
      const Vec2 p = p2[h[i]], q = p2[h[(i + 1) % h.size()]];
      const double len = (q - p).norm();
      if (len < 1e-9) continue;
      nearest = std::min(nearest, cross2(p, q, c) / len);  // > 0 inside a CCW polygon
    }
    if (!(nearest > params.min_stability)) continue;
    StablePlacement sp;
    sp.normal_O = f.normal;
    sp.stability = nearest;
    sp.area = f.area;
    for (int i : h) sp.polygon_O.push_back(f.offset * f.normal + p2[i].x() * e1 + p2[i].y() * e2);
    const Mat3 R = Quat::FromTwoVectors(f.normal, -Vec3::UnitZ()).toRotationMatrix();
    const Vec3 rc = R * com;
    sp.X_SO.linear() = R;
    sp.X_SO.translation() = Vec3(-rc.x(), -rc.y(), f.offset);  // R·(offset·n) has z = −offset
    out.push_back(std::move(sp));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const StablePlacement& x, const StablePlacement& y) { return x.stability > y.stability; });
  if (static_cast<int>(out.size()) > params.max_placements) out.resize(params.max_placements);
  return out;
}

}  // namespace manava::affordance
