// Object property database adapter (see object_db.h): analytic grasps on primitives, hull facets
// for stable placements, oriented boxes for the simultaneous-grasp test.
#include "manava/manipulation/object_db.h"

#include <algorithm>
#include <cmath>

namespace manava::manipulation {
namespace {

constexpr double kFingerThickness = 0.015;  // m, beside the object on each side

/// Grasp frame from its approach (z) and closing (y) axes at point p, in the object frame.
Pose graspFrame(const Vec3& approach, const Vec3& closing, const Vec3& p) {
  Pose X = Pose::Identity();
  const Vec3 z = approach.normalized();
  const Vec3 y = (closing - closing.dot(z) * z).normalized();
  X.linear().col(0) = y.cross(z);
  X.linear().col(1) = y;
  X.linear().col(2) = z;
  X.translation() = p;
  return X;
}

/// Offsets in [-reach, reach] along an axis (5 samples, or the centre only).
std::vector<double> offsets(double reach) {
  if (reach <= 1e-6) return {0.0};
  return {0.0, 0.5 * reach, -0.5 * reach, reach, -reach};
}

void cylinderGrasps(const world::Cylinder& c, const HandParams& hand, std::vector<Grasp>& out) {
  if (2.0 * c.radius > hand.opening) return;
  const double half_h = 0.5 * c.height;
  // Side grasps: the hand band (width) stays on the object.
  for (double z : offsets(std::max(0.0, half_h - 0.5 * hand.width))) {
    for (int j = 0; j < 8; ++j) {
      const double phi = j * kPi / 4.0;
      const Vec3 radial(std::cos(phi), std::sin(phi), 0.0);
      const Vec3 tangent(-std::sin(phi), std::cos(phi), 0.0);
      Grasp g;
      g.X_OG = graspFrame(-radial, tangent, Vec3(0, 0, z));
      g.width = 2.0 * c.radius;
      g.standoff = c.radius;
      // Closeness to the centre of mass first (the most stable grasp of Fig. 7.14d), higher second.
      g.quality = 1.0 - std::abs(z) / std::max(half_h, 1e-9) + 0.01 * z / std::max(half_h, 1e-9);
      out.push_back(g);
    }
  }
  // Top grasps: fingers around the upper part, palm above the top.
  if (!hand.top_grasps) return;
  const double d = std::min(0.5 * hand.depth, half_h);
  for (int j = 0; j < 4; ++j) {
    const double psi = j * kPi / 4.0;
    Grasp g;
    g.X_OG = graspFrame(-Vec3::UnitZ(), Vec3(std::cos(psi), std::sin(psi), 0), Vec3(0, 0, half_h - d));
    g.width = 2.0 * c.radius;
    g.standoff = d;
    g.quality = 0.5 * (1.0 - (half_h - d) / std::max(half_h, 1e-9));
    out.push_back(g);
  }
}

void boxGrasps(const Vec3& size, const Vec3& centre, const HandParams& hand, std::vector<Grasp>& out) {
  for (int a = 0; a < 3; ++a) {
    for (int sign : {1, -1}) {
      for (int c = 0; c < 3; ++c) {
        if (c == a || size[c] > hand.opening) continue;
        const int b = 3 - a - c;
        const double d = std::min(0.5 * hand.depth, 0.5 * size[a]);
        for (double off : offsets(std::max(0.0, 0.5 * size[b] - 0.5 * hand.width))) {
          Vec3 p = centre;
          p[a] += sign * (0.5 * size[a] - d);
          p[b] += off;
          Grasp g;
          g.X_OG = graspFrame(-sign * Vec3::Unit(a), Vec3::Unit(c), p);
          g.width = size[c];
          g.standoff = d;
          g.quality = 1.0 - std::abs(off) / std::max(0.5 * size[b], 1e-9) - 0.1 * (0.5 * size[a] - d) / size[a];
          out.push_back(g);
        }
      }
    }
  }
}

std::vector<Vec2> hull2d(std::vector<Vec2> p) {
  std::sort(p.begin(), p.end(),
            [](const Vec2& a, const Vec2& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  if (p.size() < 3) return p;
  auto cross = [](const Vec2& o, const Vec2& a, const Vec2& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
  };
  std::vector<Vec2> h(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], p[i]) <= 1e-12) --k;
    h[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross(h[k - 2], h[k - 1], p[i - 1]) <= 1e-12) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

/// Signed distance of q inside a counter-clockwise convex polygon to its nearest edge (< 0 outside).
double insideDistance(const std::vector<Vec2>& poly, const Vec2& q) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
    const Vec2 e = (b - a).normalized();
    const double d = e.x() * (q.y() - a.y()) - e.y() * (q.x() - a.x());  // left of edge: positive
    best = std::min(best, d);
  }
  return best;
}

}  // namespace

std::vector<Grasp> sampleGrasps(const world::Shape& shape, const HandParams& hand, int max_grasps) {
  std::vector<Grasp> out;
  if (const auto* c = std::get_if<world::Cylinder>(&shape)) {
    cylinderGrasps(*c, hand, out);
  } else if (const auto* b = std::get_if<world::Box>(&shape)) {
    boxGrasps(b->size, Vec3::Zero(), hand, out);
  } else if (const auto* s = std::get_if<world::Sphere>(&shape)) {
    boxGrasps(Vec3::Constant(2 * s->radius), Vec3::Zero(), hand, out);
  } else {
    const Aabb box = shapeAabb(shape, Pose::Identity());
    boxGrasps(box.size(), box.center(), hand, out);
  }
  std::stable_sort(out.begin(), out.end(), [](const Grasp& a, const Grasp& b) { return a.quality > b.quality; });
  if (static_cast<int>(out.size()) > max_grasps) out.resize(static_cast<std::size_t>(max_grasps));
  for (std::size_t i = 0; i < out.size(); ++i) out[i].id = static_cast<int>(i);
  return out;
}

std::vector<StablePlacement> stablePlacements(const world::Shape& shape, int max_facets) {
  const world::TriMesh t = world::tessellate(shape, 16);
  const world::TriMesh hull = world::convexHull(t.vertices);
  std::vector<StablePlacement> out;
  if (hull.triangles.empty()) return out;
  Vec3 centre = Vec3::Zero();
  for (const Vec3f& v : hull.vertices) centre += v.cast<double>();
  centre /= static_cast<double>(hull.vertices.size());
  // Primitives are centred on their frame; a mesh's centre of mass is approximated by the hull's.
  const Vec3 com = std::holds_alternative<world::MeshShape>(shape) ? centre : Vec3::Zero();
  struct Group {
    Vec3 n;
    double d;
    std::vector<Vec3> pts;
  };
  std::vector<Group> groups;
  for (const Eigen::Vector3i& tri : hull.triangles) {
    const Vec3 a = hull.vertices[tri[0]].cast<double>(), b = hull.vertices[tri[1]].cast<double>(),
               c = hull.vertices[tri[2]].cast<double>();
    Vec3 n = (b - a).cross(c - a);
    if (n.norm() < 1e-12) continue;
    n.normalize();
    if (n.dot((a + b + c) / 3.0 - centre) < 0) n = -n;
    const double d = n.dot(a);
    auto it = std::find_if(groups.begin(), groups.end(),
                           [&](const Group& g) { return g.n.dot(n) > 1.0 - 1e-4 && std::abs(g.d - d) < 0.003; });
    if (it == groups.end()) {
      groups.push_back({n, d, {}});
      it = groups.end() - 1;
    }
    it->pts.insert(it->pts.end(), {a, b, c});
  }
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const Group& g = groups[gi];
    StablePlacement p;
    p.normal_O = g.n;
    p.R_WO = Quat::FromTwoVectors(g.n, -Vec3::UnitZ()).toRotationMatrix();
    p.drop = g.d;
    std::vector<Vec2> pts;
    for (const Vec3& v : g.pts) {
      const Vec3 w = p.R_WO * (v - com);
      pts.emplace_back(w.x(), w.y());
    }
    p.footprint = hull2d(pts);
    if (p.footprint.size() < 3) continue;
    p.stability = insideDistance(p.footprint, Vec2::Zero());
    if (p.stability <= 1e-4) continue;  // COM projection not strictly inside the facet
    // Footprint relative to the object origin's projection (the COM may sit off the origin).
    const Vec3 off = p.R_WO * com;
    for (Vec2& v : p.footprint) v += Vec2(off.x(), off.y());
    out.push_back(std::move(p));
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const StablePlacement& a, const StablePlacement& b) { return a.stability > b.stability + 1e-9; });
  if (static_cast<int>(out.size()) > max_facets) out.resize(static_cast<std::size_t>(max_facets));
  for (std::size_t i = 0; i < out.size(); ++i) out[i].facet = static_cast<int>(i);
  return out;
}

Obb handVolume(const Grasp& g, const HandParams& hand) {
  Obb o;
  o.half = Vec3(0.5 * hand.width, 0.5 * g.width + kFingerThickness, g.standoff + 0.5 * hand.palm);
  o.X = g.X_OG * Eigen::Translation3d(0, 0, -0.5 * hand.palm);
  return o;
}

bool obbOverlap(const Obb& a, const Obb& b) {
  const Mat3 A = a.X.linear(), B = b.X.linear();
  const Vec3 t = b.X.translation() - a.X.translation();
  std::vector<Vec3> axes;
  for (int i = 0; i < 3; ++i) axes.push_back(A.col(i));
  for (int i = 0; i < 3; ++i) axes.push_back(B.col(i));
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const Vec3 c = A.col(i).cross(B.col(j));
      if (c.norm() > 1e-9) axes.push_back(c.normalized());
    }
  for (const Vec3& l : axes) {
    double ra = 0, rb = 0;
    for (int i = 0; i < 3; ++i) {
      ra += a.half[i] * std::abs(A.col(i).dot(l));
      rb += b.half[i] * std::abs(B.col(i).dot(l));
    }
    if (std::abs(t.dot(l)) > ra + rb) return false;
  }
  return true;
}

std::vector<int> compatibleHumanGrasps(const Grasp& g, const HandParams& robot_hand, const std::vector<Grasp>& human,
                                       const HandParams& human_hand) {
  std::vector<int> ok;
  const Obb r = handVolume(g, robot_hand);
  for (const Grasp& h : human)
    if (!obbOverlap(r, handVolume(h, human_hand))) ok.push_back(h.id);
  return ok;
}

int restingFacet(const std::vector<StablePlacement>& placements, const Mat3& R_WO) {
  const Vec3 down_O = R_WO.transpose() * (-Vec3::UnitZ());
  int best = -1;
  double best_dot = -2;
  for (std::size_t i = 0; i < placements.size(); ++i) {
    const double d = placements[i].normal_O.dot(down_O);
    if (d > best_dot) {
      best_dot = d;
      best = static_cast<int>(i);
    }
  }
  return best;
}

ObjectProps buildObjectProps(const world::Shape& shape, const HandParams& robot_hand, const PlannerParams& params) {
  ObjectProps p;
  p.robot_grasps = sampleGrasps(shape, robot_hand, params.max_grasps);
  p.human_grasps = sampleGrasps(shape, params.human_hand, params.max_grasps);
  p.placements = stablePlacements(shape, params.max_facets);
  p.longest_side = shapeAabb(shape, Pose::Identity()).size().maxCoeff();
  return p;
}

}  // namespace manava::manipulation
