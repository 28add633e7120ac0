// Antipodal grasp sampling (thesis §5.2.1 / §7.4.1, after the positions × directions sampling of
// the original grasp planner): area-weighted surface points, the opposite surface along the inward
// normal, a friction-cone test on both normals, approach directions around the closing axis,
// contact depths (or palm contact for power grasps), an FCL test of the hand boxes (closed on the
// contacts and fully open) against the object, ranking and a diversity filter.
#include <algorithm>
#include <cmath>

#include "geometry_internal.h"
#include "manava/affordance/object_database.h"
#include "manava/core/random.h"

namespace manava::affordance {

namespace {

// Two unit vectors spanning the plane orthogonal to y.
void orthoBasis(const Vec3& y, Vec3& u, Vec3& v) {
  const Vec3 a = std::abs(y.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX();
  u = y.cross(a).normalized();
  v = y.cross(u).normalized();
}

// Power grasps: every finger line across the hand's width meets the object between the open
// pads, from both sides (the fingers wrap the object along their whole breadth).
bool fingersWrap(const ObjectGeometry& obj, const GraspMode& m, const Pose& X_OG) {
  const Vec3 y = X_OG.linear().col(1), z = X_OG.linear().col(2), c = X_OG.translation();
  const double reach = 0.5 * m.max_opening;
  for (int k = 0; k < m.breadth_lines; ++k) {
    const double off = m.breadth_lines == 1 ? 0.0 : m.finger_width * ((k + 0.5) / m.breadth_lines - 0.5);
    for (double side : {1.0, -1.0}) {
      const Vec3 o = c + off * z + side * reach * y;
      double t;
      Vec3 n;
      if (!obj.ray(o, -side * y, reach, t, n)) return false;
    }
  }
  return true;
}

double graspQuality(double antipodality, double com_distance, double longest_side) {
  const double half = std::max(1e-6, 0.5 * longest_side);
  return 0.5 * antipodality + 0.5 * (1.0 - std::min(1.0, com_distance / half));
}

// Keeps the best grasps that differ from every kept one in centre or approach (or mode).
std::vector<Grasp> diverse(std::vector<Grasp> all, const GraspParams& p) {
  std::stable_sort(all.begin(), all.end(), [](const Grasp& a, const Grasp& b) { return a.quality > b.quality; });
  const double cos_min = std::cos(deg2rad(p.min_angle_deg));
  std::vector<Grasp> kept;
  for (const auto& g : all) {
    if (static_cast<int>(kept.size()) >= p.max_grasps) break;
    bool distinct = true;
    for (const auto& k : kept) {
      if (k.mode != g.mode) continue;
      const bool near = (k.X_OG.translation() - g.X_OG.translation()).norm() < p.min_separation;
      const bool same_dir = k.X_OG.linear().col(0).dot(g.X_OG.linear().col(0)) > cos_min;
      if (near && same_dir) {
        distinct = false;
        break;
      }
    }
    if (distinct) kept.push_back(g);
  }
  return kept;
}

}  // namespace

std::vector<Grasp> sampleGrasps(const ObjectGeometry& obj, const HandModel& hand, const GraspParams& p) {
  const auto& mesh = obj.mesh();
  const ShapeInfo& info = obj.info();
  std::vector<double> cum(mesh.triangles.size());
  double total = 0.0;
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    const Vec3 a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
               c = mesh.vertices[t[2]].cast<double>();
    total += 0.5 * (b - a).cross(c - a).norm();
    cum[i] = total;
  }
  double widest = 0.0;
  for (const auto& m : hand.modes) widest = std::max(widest, m.max_opening);
  Rng rng(p.seed);
  std::vector<Grasp> all;
  for (int s = 0; s < p.positions; ++s) {
    const std::size_t tri = std::min<std::size_t>(
        std::lower_bound(cum.begin(), cum.end(), rng.uniform(0.0, total)) - cum.begin(), mesh.triangles.size() - 1);
    double r1 = rng.uniform(), r2 = rng.uniform();
    if (r1 + r2 > 1.0) r1 = 1.0 - r1, r2 = 1.0 - r2;
    const auto& t = mesh.triangles[tri];
    const Vec3 a = mesh.vertices[t[0]].cast<double>(), b = mesh.vertices[t[1]].cast<double>(),
               c = mesh.vertices[t[2]].cast<double>();
    const Vec3 pa = a + r1 * (b - a) + r2 * (c - a);
    const Vec3 n_a = obj.normals()[tri];
    double tq;
    Vec3 nq;
    const Vec3 origin = pa - 1e-4 * n_a;
    if (!obj.ray(origin, -n_a, widest + 0.01, tq, nq)) continue;
    const Vec3 pb = origin - tq * n_a;
    const double w = (pa - pb).norm();
    if (w < 1e-4) continue;
    const Vec3 y = (pa - pb) / w;
    const double anti = std::min(n_a.dot(y), nq.dot(-y));
    const Vec3 mid = 0.5 * (pa + pb);
    Vec3 u, v;
    orthoBasis(y, u, v);
    for (std::size_t mi = 0; mi < hand.modes.size(); ++mi) {
      const GraspMode& m = hand.modes[mi];
      if (w < m.min_opening || w > m.max_opening) continue;
      if (anti < std::cos(std::atan(m.friction))) continue;
      for (int d = 0; d < p.directions; ++d) {
        const double ang = 2.0 * kPi * d / p.directions;
        const Vec3 x = std::cos(ang) * u + std::sin(ang) * v;
        Pose X_OG = Pose::Identity();
        X_OG.linear().col(0) = x;
        X_OG.linear().col(1) = y;
        X_OG.linear().col(2) = x.cross(y);
        X_OG.translation() = mid;
        std::vector<double> depths = m.depths;
        if (m.palm_contact) {
          // Palm against the object: the object's extent behind the contacts sets the depth.
          double e;
          Vec3 ne;
          if (!obj.ray(mid, -x, m.finger_depth, e, ne)) continue;
          const double depth = m.finger_depth - e - 0.5 * m.palm_gap;
          if (depth < 0.01) continue;
          depths = {depth};
          if (!fingersWrap(obj, m, X_OG)) continue;
        }
        for (double depth : depths) {
          if (obj.collides(handBoxes(hand, m, w, depth), X_OG)) continue;
          if (obj.collides(handBoxes(hand, m, m.max_opening, depth), X_OG)) continue;
          Grasp g;
          g.X_OG = X_OG;
          g.type = m.type;
          g.mode = static_cast<int>(mi);
          g.opening = w;
          g.depth = depth;
          g.contact_a = pa;
          g.contact_b = pb;
          g.antipodality = anti;
          g.com_distance = (mid - info.com).norm();
          g.quality = graspQuality(anti, g.com_distance, info.longest_side);
          all.push_back(g);
        }
      }
    }
  }
  return diverse(std::move(all), p);
}

bool simultaneouslyCompatible(const HandModel& h1, const Grasp& g1, const HandModel& h2, const Grasp& g2) {
  const auto b1 = handBoxes(h1, h1.modes.at(g1.mode), g1.opening, g1.depth);
  auto b2 = handBoxes(h2, h2.modes.at(g2.mode), g2.opening, g2.depth);
  for (auto& b : b2) b.size += Vec3::Constant(2.0 * h2.hand_clearance);
  return !boxesOverlap(b1, g1.X_OG, b2, g2.X_OG);
}

std::vector<std::vector<int>> compatibleGrasps(const HandModel& h1, const std::vector<Grasp>& first,
                                               const HandModel& h2, const std::vector<Grasp>& second,
                                               double weight_kg) {
  std::vector<std::vector<int>> out(first.size());
  for (std::size_t i = 0; i < first.size(); ++i)
    for (std::size_t j = 0; j < second.size(); ++j) {
      if (h2.modes.at(second[j].mode).max_weight_kg < weight_kg) continue;
      if (simultaneouslyCompatible(h1, first[i], h2, second[j])) out[i].push_back(static_cast<int>(j));
    }
  return out;
}

Pose handLinkPose(const HandModel& hand, const Grasp& g) {
  const GraspMode& m = hand.modes.at(g.mode);
  Pose X_GH = Pose::Identity();
  X_GH.linear() = hand.R_GH;
  X_GH.translation() = Vec3(g.depth - m.finger_depth + hand.tool_offset, 0.0, 0.0);
  return g.X_OG * X_GH;
}

}  // namespace manava::affordance
