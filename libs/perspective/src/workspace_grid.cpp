// Workspace grid construction: shape sampling into cells, owner priority, support and open-side
// extraction from up-facing convex-hull facets with an occupancy test (thesis §4.2, §5.2.2).
#include "manava/perspective/workspace_grid.h"

#include <cmath>
#include <variant>

namespace manava::perspective {

namespace {

std::uint8_t kindPriority(world::EntityKind k) {
  switch (k) {
    case world::EntityKind::Object: return 0;
    case world::EntityKind::Furniture: return 1;
    case world::EntityKind::Agent: return 2;
  }
  return 2;
}

/// Calls f(p_S) for lattice points covering [lo, hi] with spacing <= step (ends included).
template <class F>
void lattice(const Vec3& lo, const Vec3& hi, double step, F&& f) {
  int n[3];
  for (int a = 0; a < 3; ++a) n[a] = std::max(1, static_cast<int>(std::ceil((hi[a] - lo[a]) / step))) + 1;
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const Vec3 t(n[0] > 1 ? double(i) / (n[0] - 1) : 0.5, n[1] > 1 ? double(j) / (n[1] - 1) : 0.5,
                     n[2] > 1 ? double(k) / (n[2] - 1) : 0.5);
        f(Vec3(lo + t.cwiseProduct(hi - lo)));
      }
}

/// Samples a triangle's surface with spacing <= step.
template <class F>
void sampleTriangle(const Vec3& a, const Vec3& b, const Vec3& c, double step, F&& f) {
  const double len = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
  const int n = std::max(1, static_cast<int>(std::ceil(len / step)));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n - i; ++j) {
      const double u = double(i) / n, v = double(j) / n;
      f(Vec3(a + u * (b - a) + v * (c - a)));
    }
}

/// The workspace box seen from a shape's frame: the bounds of its corners mapped by X_SW, widened
/// by `margin`. Sampling is clipped to it, so an object far larger than the workspace (a floor, a
/// typo such as a 100 m box) costs about as much as the workspace and not its own volume.
Aabb workspaceInShapeFrame(const Pose& X_WS, const Aabb& ws, double margin) {
  const Pose X_SW = X_WS.inverse();
  Aabb out;
  for (int i = 0; i < 8; ++i)
    out.extend(X_SW * Vec3((i & 1) ? ws.max.x() : ws.min.x(), (i & 2) ? ws.max.y() : ws.min.y(),
                           (i & 4) ? ws.max.z() : ws.min.z()));
  out.min -= Vec3::Constant(margin);
  out.max += Vec3::Constant(margin);
  return out;
}

/// Clips [lo, hi] to `clip`; false when nothing is left.
bool clipBox(Vec3& lo, Vec3& hi, const Aabb& clip) {
  lo = lo.cwiseMax(clip.min);
  hi = hi.cwiseMin(clip.max);
  return (lo.array() <= hi.array()).all();
}

/// The angles [a0, a1] (rad) of the circle of radius r about z that can lie in the xy part of
/// `box`; false when none can. A box around the axis gives the whole turn.
bool arcInBox(double r, const Aabb& box, double& a0, double& a1) {
  const double nx = std::max({box.min.x(), 0.0, -box.max.x()}), ny = std::max({box.min.y(), 0.0, -box.max.y()});
  const double fx = std::max(std::abs(box.min.x()), std::abs(box.max.x()));
  const double fy = std::max(std::abs(box.min.y()), std::abs(box.max.y()));
  if (r < std::hypot(nx, ny) || r > std::hypot(fx, fy)) return false;
  if (nx == 0.0 && ny == 0.0) {
    a0 = 0.0;
    a1 = 2 * kPi;
    return true;
  }
  const double c = std::atan2(0.5 * (box.min.y() + box.max.y()), 0.5 * (box.min.x() + box.max.x()));
  double lo = kPi, hi = -kPi;
  for (int i = 0; i < 4; ++i) {
    const double a = std::atan2((i & 2) ? box.max.y() : box.min.y(), (i & 1) ? box.max.x() : box.min.x());
    const double d = std::remainder(a - c, 2 * kPi);
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  a0 = c + lo;
  a1 = c + hi;
  return true;
}

/// Sutherland-Hodgman: the part of polygon `poly` inside `box`.
std::vector<Vec3> clipPolygon(std::vector<Vec3> poly, const Aabb& box) {
  for (int axis = 0; axis < 3 && !poly.empty(); ++axis)
    for (int side = 0; side < 2 && !poly.empty(); ++side) {
      const double bound = side == 0 ? box.min[axis] : box.max[axis];
      const auto inside = [&](const Vec3& p) { return side == 0 ? p[axis] >= bound : p[axis] <= bound; };
      std::vector<Vec3> out;
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec3& a = poly[i];
        const Vec3& b = poly[(i + 1) % poly.size()];
        if (inside(a)) out.push_back(a);
        if (inside(a) != inside(b)) out.push_back(a + (b - a) * ((bound - a[axis]) / (b[axis] - a[axis])));
      }
      poly = std::move(out);
    }
  return poly;
}

}  // namespace

WorkspaceGrid::WorkspaceGrid(const world::Scene& scene, const GridParams& params)
    : ws_(scene.workspace), params_(params) {
  const auto d = ws_.dims();
  nx_ = d[0];
  ny_ = d[1];
  nz_ = d[2];
  const std::size_t n = ws_.cellCount();
  owner_.assign(n, kFree);
  occupied_ = Bitset(n);
  support_ = Bitset(n);
  open_ = Bitset(n);
  support_owner_.assign(n, kFree);
  const std::size_t ne = scene.entities().size();
  cells_.assign(ne, Bitset(n));
  support_of_.assign(ne, Bitset(n));
  open_of_.assign(ne, Bitset(n));
  priority_.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) priority_[e] = kindPriority(scene.entities()[e].kind);
  names_.resize(ne);
  cell_count_.assign(ne, 0);
  for (std::size_t e = 0; e < ne; ++e) {
    names_[e] = scene.entities()[e].name;
    voxelise(scene, EntityId(static_cast<std::uint32_t>(e)), cells_[e]);
    cell_count_[e] = cells_[e].count();
  }
  for (std::size_t e = 0; e < ne; ++e) {
    const auto pe = static_cast<std::int32_t>(e);
    cells_[e].forEach([&](std::size_t c) {
      const std::int32_t o = owner_[c];
      if (o == kFree || before(e, static_cast<std::size_t>(o))) owner_[c] = pe;
    });
    occupied_ |= cells_[e];
  }
  for (std::size_t e = 0; e < ne; ++e) extractSupports(scene, EntityId(static_cast<std::uint32_t>(e)));
  if (ne < 255) {
    owner8_.resize(n);
    for (std::size_t c = 0; c < n; ++c) owner8_[c] = static_cast<std::uint8_t>(owner_[c] + 1);
  }
}

bool WorkspaceGrid::before(std::size_t a, std::size_t b) const {
  if (priority_[a] != priority_[b]) return priority_[a] < priority_[b];
  if (cell_count_[a] != cell_count_[b]) return cell_count_[a] < cell_count_[b];
  return names_[a] < names_[b];
}

bool WorkspaceGrid::cellOf(const Vec3& p, std::array<int, 3>& ijk) const {
  for (int a = 0; a < 3; ++a) {
    const double x = std::floor((p[a] - ws_.min[a]) / ws_.cell);
    if (x < 0 || x >= (a == 0 ? nx_ : a == 1 ? ny_ : nz_)) return false;
    ijk[static_cast<std::size_t>(a)] = static_cast<int>(x);
  }
  return true;
}

Vec3 WorkspaceGrid::center(std::size_t idx) const {
  const auto c = coords(idx);
  return ws_.min + ws_.cell * Vec3(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5);
}

void WorkspaceGrid::voxelise(const world::Scene& scene, EntityId e, Bitset& out) const {
  out.clear();
  const double step = params_.sample_fraction * ws_.cell;
  const double eps = 1e-6;  // shrink by a micrometre so faces on a cell boundary stay in their cell
  const auto mark = [&](const Pose& X_WS, const Vec3& p_S) {
    std::array<int, 3> ijk;
    if (cellOf(X_WS * p_S, ijk)) out.set(index(ijk[0], ijk[1], ijk[2]));
  };
  const auto [first, count] = scene.bodyRange(e);
  for (std::size_t b = first; b < first + count; ++b) {
    const world::Body& body = scene.bodies()[b];
    const Pose& X = body.X_WG;
    if (!shapeAabb(*body.shape, X).overlaps(Aabb{ws_.min, ws_.max})) continue;
    const Aabb clip = workspaceInShapeFrame(X, Aabb{ws_.min, ws_.max}, step);
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, world::Box>) {
            Vec3 lo = -(0.5 * s.size - Vec3::Constant(eps)), hi = 0.5 * s.size - Vec3::Constant(eps);
            if (clipBox(lo, hi, clip)) lattice(lo, hi, step, [&](const Vec3& p) { mark(X, p); });
          } else if constexpr (std::is_same_v<T, world::Cylinder>) {
            const double r = s.radius - eps, hz = 0.5 * s.height - eps;
            Vec3 lo(-r, -r, -hz), hi(r, r, hz);
            if (clipBox(lo, hi, clip)) {
              lattice(lo, hi, step, [&](const Vec3& p) {
                if (p.x() * p.x() + p.y() * p.y() <= r * r) mark(X, p);
              });
            }
            // The rim, for cylinders thinner than a cell; only its arc and height inside the workspace.
            double a0 = 0.0, a1 = 0.0;
            if (!arcInBox(r, clip, a0, a1)) return;
            const bool full = a1 - a0 >= 2 * kPi - 1e-12;
            const int nr = std::max(8, static_cast<int>(std::ceil((a1 - a0) * r / step)));
            const int nz = std::max(1, static_cast<int>(std::ceil(2 * hz / step)));
            const int k0 = std::max(0, static_cast<int>(std::floor((clip.min.z() + hz) / (2 * hz) * nz)));
            const int k1 = std::min(nz, static_cast<int>(std::ceil((clip.max.z() + hz) / (2 * hz) * nz)));
            for (int k = k0; k <= k1; ++k)
              for (int i = 0; i < nr + (full ? 0 : 1); ++i) {
                const double a = a0 + (a1 - a0) * i / nr;
                mark(X, Vec3(r * std::cos(a), r * std::sin(a), -hz + 2 * hz * k / nz));
              }
          } else if constexpr (std::is_same_v<T, world::Sphere>) {
            const double r = s.radius - eps;
            Vec3 lo = Vec3::Constant(-r), hi = Vec3::Constant(r);
            if (clipBox(lo, hi, clip)) {
              lattice(lo, hi, step, [&](const Vec3& p) {
                if (p.squaredNorm() <= r * r) mark(X, p);
              });
            }
            const world::TriMesh m = world::tessellate(s, 16);
            for (const Vec3f& v : m.vertices) mark(X, v.cast<double>() * (r / std::max(1e-9, s.radius)));
          } else {
            const world::TriMesh& m = *s.mesh;
            const auto in = [&](const Vec3& p) {
              return (p.array() >= clip.min.array()).all() && (p.array() <= clip.max.array()).all();
            };
            for (const auto& t : m.triangles) {
              const Vec3 a = m.vertices[static_cast<std::size_t>(t[0])].template cast<double>();
              const Vec3 b = m.vertices[static_cast<std::size_t>(t[1])].template cast<double>();
              const Vec3 c = m.vertices[static_cast<std::size_t>(t[2])].template cast<double>();
              if (in(a) && in(b) && in(c)) {
                sampleTriangle(a, b, c, step, [&](const Vec3& p) { mark(X, p); });
                continue;
              }
              // A triangle reaching out of the workspace: only its part inside is sampled.
              const std::vector<Vec3> poly = clipPolygon({a, b, c}, clip);
              for (std::size_t i = 1; i + 1 < poly.size(); ++i)
                sampleTriangle(poly[0], poly[i], poly[i + 1], step, [&](const Vec3& p) { mark(X, p); });
            }
          }
        },
        *body.shape);
  }
}

void WorkspaceGrid::extractSupports(const world::Scene& scene, EntityId e) {
  const std::size_t ei = e.value();
  support_of_[ei].forEach([&](std::size_t c) {
    support_.reset(c);
    support_owner_[c] = kFree;
  });
  open_of_[ei].forEach([&](std::size_t c) { open_.reset(c); });
  support_of_[ei].clear();
  open_of_[ei].clear();
  const world::Entity& ent = scene.entity(e);
  if (ent.kind == world::EntityKind::Agent) return;  // agents are never supports (§3.1 exclusions)
  if (ent.props.is_support && !*ent.props.is_support && !(ent.props.is_container && *ent.props.is_container)) return;
  // Convex hull of the entity's world vertices; up-facing facets within the tolerance.
  std::vector<Vec3f> pts;
  const auto [first, count] = scene.bodyRange(e);
  for (std::size_t b = first; b < first + count; ++b) {
    const world::Body& body = scene.bodies()[b];
    const world::TriMesh m = world::tessellate(*body.shape, 24);
    for (const Vec3f& v : m.vertices) pts.push_back((body.X_WG * v.cast<double>()).cast<float>());
  }
  const world::TriMesh hull = world::convexHull(pts);
  const double cos_tol = std::cos(params_.support_normal_tolerance_rad);
  const double step = params_.sample_fraction * ws_.cell;
  const bool force_container = ent.props.is_container && *ent.props.is_container;
  for (const auto& t : hull.triangles) {
    const Vec3 a = hull.vertices[static_cast<std::size_t>(t[0])].cast<double>();
    const Vec3 b = hull.vertices[static_cast<std::size_t>(t[1])].cast<double>();
    const Vec3 c = hull.vertices[static_cast<std::size_t>(t[2])].cast<double>();
    Vec3 nrm = (b - a).cross(c - a);
    if (nrm.norm() < 1e-12) continue;
    nrm.normalize();
    if (nrm.z() < cos_tol) continue;
    const Vec3 centroid = (a + b + c) / 3.0;
    const auto visit = [&](const Vec3& p_raw) {
      // Pull samples 0.1 mm towards the centroid so facet edges on a cell boundary stay inside.
      const Vec3 to_c = centroid - p_raw;
      const double dn = to_c.norm();
      const Vec3 p = dn > 1e-4 ? Vec3(p_raw + to_c * (1e-4 / dn)) : p_raw;
      // The §5.2.2 cube test on the grid: the cell just below the facet belongs to the entity →
      // support (mark the free layer above); otherwise the facet spans an opening.
      std::array<int, 3> below, above;
      const bool has_below = cellOf(p - Vec3(0, 0, 0.5 * ws_.cell), below);
      const bool solid = has_below && cells_[ei].test(index(below[0], below[1], below[2]));
      if (solid && !force_container) {
        if (cellOf(p + Vec3(0, 0, 0.5 * ws_.cell), above)) {
          const std::size_t idx = index(above[0], above[1], above[2]);
          if (cells_[ei].test(idx)) return;
          support_.set(idx);
          support_of_[ei].set(idx);
          support_owner_[idx] = static_cast<std::int32_t>(ei);
        }
      } else if (has_below) {
        const std::size_t idx = index(below[0], below[1], below[2]);
        if (cells_[ei].test(idx)) return;
        open_.set(idx);
        open_of_[ei].set(idx);
      }
    };
    // Facets of an object far larger than the workspace are sampled only where they meet it.
    const Aabb ws_box{ws_.min - Vec3::Constant(ws_.cell), ws_.max + Vec3::Constant(ws_.cell)};
    const auto in = [&](const Vec3& p) {
      return (p.array() >= ws_box.min.array()).all() && (p.array() <= ws_box.max.array()).all();
    };
    if (in(a) && in(b) && in(c)) {
      sampleTriangle(a, b, c, step, visit);
    } else {
      const std::vector<Vec3> poly = clipPolygon({a, b, c}, ws_box);
      for (std::size_t i = 1; i + 1 < poly.size(); ++i) sampleTriangle(poly[0], poly[i], poly[i + 1], step, visit);
    }
  }
}

void WorkspaceGrid::resolveOwner(std::size_t c) {
  std::int32_t best = kFree;
  for (std::size_t e = 0; e < cells_.size(); ++e)
    if (cells_[e].test(c) && (best == kFree || before(e, static_cast<std::size_t>(best))))
      best = static_cast<std::int32_t>(e);
  owner_[c] = best;
  if (!owner8_.empty()) owner8_[c] = static_cast<std::uint8_t>(best + 1);
  occupied_.assign(c, best != kFree);
}

Bitset WorkspaceGrid::updateEntity(const world::Scene& scene, EntityId e) {
  const std::size_t ei = e.value();
  Bitset touched = cells_[ei];
  voxelise(scene, e, cells_[ei]);
  cell_count_[ei] = cells_[ei].count();
  touched |= cells_[ei];
  touched.forEach([&](std::size_t c) { resolveOwner(c); });
  extractSupports(scene, e);
  // Supports of other entities are unaffected by this one moving (they are facet geometry), but
  // a support cell of e may now overlap another's cells: extractSupports already skips own cells.
  return touched;
}

}  // namespace manava::perspective
