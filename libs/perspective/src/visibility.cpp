// Places an agent sees (thesis §4.3.1, §4.3.2). Per eye point, visibility is propagated through
// the grid outward from the eye's cell: the light a cell receives is the upwind interpolation of
// what its neighbours towards the eye pass on (weights = the direction's components, the
// first-order discretisation of transport along the straight lines from the eye), and an occupied
// cell passes nothing on. A cell is visible when the light reaching it is at least
// PerspectiveParams::see_light_threshold,
// occluded otherwise, and each see-state keeps the cells whose centre lies in its field of view and
// view distance. The cost is one pass over the cells of the view region per eye point, whatever
// the angular resolution; object verdicts are not taken from here (object_rays.cpp, exact).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

#include "engine_internal.h"
#include "manava/world/shape.h"

namespace manava::perspective::detail {

namespace {

/// az, el of a direction expressed in a frame whose +x looks forward, z up.
inline void azEl(const Vec3& d, double& az, double& el) {
  az = std::atan2(d.y(), d.x());
  el = std::atan2(d.z(), std::hypot(d.x(), d.y()));
}

}  // namespace

std::vector<std::vector<int>> groupByEye(const std::vector<VirtualState>& states, const std::vector<int>& which,
                                         double share_distance) {
  std::vector<std::vector<int>> groups;
  std::vector<bool> done(which.size(), false);
  for (std::size_t gi = 0; gi < which.size(); ++gi) {
    if (done[gi]) continue;
    std::vector<int> members;
    const Vec3 eye = states[static_cast<std::size_t>(which[gi])].X_WE.translation();
    for (std::size_t k = gi; k < which.size() && members.size() < 64; ++k)
      if (!done[k] && (states[static_cast<std::size_t>(which[k])].X_WE.translation() - eye).norm() <= share_distance) {
        members.push_back(which[k]);
        done[k] = true;
      }
    groups.push_back(std::move(members));
  }
  return groups;
}

namespace {

/// Whether direction d (member frame, +x forward) lies in the field of view |az| <= half_h,
/// |el| <= half_v. Tangent comparisons decide away from the border; within a relative 1e-9 of it
/// the atan2 form decides, so the answer is exactly that of the angle test.
inline bool inFov(const Vec3& d, double half_h, double half_v, double tan_h, double tan_v) {
  if (d.x() <= 0) return false;
  const double ay = std::abs(d.y()), lim_h = d.x() * tan_h;
  if (ay > lim_h * (1 + 1e-9)) return false;
  if (ay >= lim_h * (1 - 1e-9) && std::abs(std::atan2(d.y(), d.x())) > half_h) return false;
  const double az = std::abs(d.z()), hxy = std::sqrt(d.x() * d.x() + d.y() * d.y()), lim_v = hxy * tan_v;
  if (az > lim_v * (1 + 1e-9)) return false;
  if (az >= lim_v * (1 - 1e-9) && std::abs(std::atan2(d.z(), std::hypot(d.x(), d.y()))) > half_v) return false;
  return true;
}

/// Index box [lo, hi] of the cells a fan can see: within the view distance of the eye and inside
/// some member's field of view, together with the eye (clamped to the grid), so that each cell's
/// neighbours towards the eye lie in the box or outside the grid.
void viewRegion(const WorkspaceGrid& grid, const SeeFan& fan, double half_h, double half_v, double max_d, int lo[3],
                int hi[3]) {
  Aabb b;
  b.extend(fan.eye);
  constexpr int kSamples = 16;  // per side: the sphere cap bulges < 0.5 % of max_d between them
  for (const Mat3& R_MW : fan.R_MW) {
    const Mat3 R_WM = R_MW.transpose();
    for (int a = 0; a <= kSamples; ++a)
      for (int e = 0; e <= kSamples; ++e) {
        const double az = -half_h + 2 * half_h * a / kSamples, el = -half_v + 2 * half_v * e / kSamples;
        const Vec3 d_M(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
        b.extend(fan.eye + max_d * (R_WM * d_M));
      }
  }
  const auto& ws = grid.workspace();
  const auto dims = grid.dims();
  const double margin = 0.01 * max_d + grid.cell();
  for (int a = 0; a < 3; ++a) {
    const double l = (b.min[a] - margin - ws.min[a]) / grid.cell(), u = (b.max[a] + margin - ws.min[a]) / grid.cell();
    lo[a] = std::clamp(static_cast<int>(std::floor(l)), 0, dims[static_cast<std::size_t>(a)] - 1);
    hi[a] = std::clamp(static_cast<int>(std::floor(u)), 0, dims[static_cast<std::size_t>(a)] - 1);
  }
}

/// Indices lo..hi ordered by distance to the eye's index e (nondecreasing |i - e|): every cell's
/// neighbour towards the eye on that axis comes before it.
void outwardOrder(int e, int lo, int hi, std::vector<int>& out) {
  out.clear();
  if (e < lo) {
    for (int i = lo; i <= hi; ++i) out.push_back(i);
  } else if (e > hi) {
    for (int i = hi; i >= lo; --i) out.push_back(i);
  } else {
    out.push_back(e);
    for (int r = 1; e + r <= hi || e - r >= lo; ++r) {
      if (e + r <= hi) out.push_back(e + r);
      if (e - r >= lo) out.push_back(e - r);
    }
  }
}

/// Row geometry of one member: along grid row (j, k) the member-frame vector from the eye to the
/// centre of cell i is a + i d (linear in i), the world-frame one aw + i c x.
struct RowLine {
  Vec3 a, d;
};

/// Conservative interval [t0, t1] of cell indices of a row whose centre lies within `dilate` (m)
/// of the member's field of view and view sphere (dilate = 0: a superset of the view cells,
/// widened by a cell for rounding). Returns false when empty.
struct Cone {
  double tan_h = 0, k_v = 0;
  bool wedge = false, vert = false;
  double max_d = 0, dilate = 0;
  double off_h = 0, off_v = 0;  ///< dilate scaled to the wedge and vertical planes' normals
  Cone(double tan_h_, double k_v_, bool wedge_, bool vert_, double max_d_, double dilate_)
      : tan_h(tan_h_),
        k_v(k_v_),
        wedge(wedge_),
        vert(vert_),
        max_d(max_d_),
        dilate(dilate_),
        off_h(dilate_ * std::sqrt(1 + tan_h_ * tan_h_)),
        off_v(dilate_ * std::sqrt(1 + k_v_ * k_v_)) {}
};

bool coneInterval(const RowLine& m, const Vec3& aw, double c, const Cone& k, double& t0, double& t1) {
  const auto halfPlane = [&](double a, double b, double off) {  // a + b t >= -off
    if (std::abs(b) < 1e-12) {
      if (a < -off - 1e-9) t1 = t0 - 1;
      return;
    }
    const double t = (-off - a) / b;
    if (b > 0)
      t0 = std::max(t0, std::floor(t) - 1);
    else
      t1 = std::min(t1, std::ceil(t) + 1);
  };
  halfPlane(m.a.x(), m.d.x(), k.dilate);
  if (k.wedge) {
    const double th = k.tan_h;
    halfPlane(th * m.a.x() - m.a.y(), th * m.d.x() - m.d.y(), k.off_h);
    halfPlane(th * m.a.x() + m.a.y(), th * m.d.x() + m.d.y(), k.off_h);
    // Inside that wedge hypot(x, y) <= x / cos(half_h): |z| <= k x is necessary.
    if (k.vert) {
      const double kv = k.k_v;
      halfPlane(kv * m.a.x() - m.a.z(), kv * m.d.x() - m.d.z(), k.off_v);
      halfPlane(kv * m.a.x() + m.a.z(), kv * m.d.x() + m.d.z(), k.off_v);
    }
  }
  if (t0 > t1) return false;
  // The view sphere: (x + t c)^2 <= R^2 - y^2 - z^2 along the row (world frame).
  const double R = k.max_d + k.dilate;
  const double r2 = R * R - aw.y() * aw.y() - aw.z() * aw.z();
  if (r2 < 0) return false;
  const double rr = std::sqrt(r2);
  t0 = std::max(t0, std::floor((-rr - aw.x()) / c) - 1);
  t1 = std::min(t1, std::ceil((rr - aw.x()) / c) + 1);
  return t0 <= t1;
}

/// The cells the light pass covers, per row of the fan's region in the pass's order (rows by z,
/// then y, outward from the eye): those within PerspectiveParams::see_cone_margin_cells of some
/// member's view cone. Light from farther out counts as unoccluded.
void buildSpans(const SeeContext& ctx, SeeFan& fan, SeeScratch& sc) {
  const WorkspaceGrid& grid = ctx.grid;
  const auto& ws = grid.workspace();
  const auto dims = grid.dims();
  const double c = grid.cell();
  const std::ptrdiff_t nx = dims[0], nxy = static_cast<std::ptrdiff_t>(dims[0]) * dims[1];
  for (int a = 0; a < 3; ++a) fan.e[a] = static_cast<int>(std::floor((fan.eye[a] - ws.min[a]) / c));
  for (int a = 1; a < 3; ++a) outwardOrder(fan.e[a], fan.lo[a], fan.hi[a], sc.order[a]);
  const auto& sem = ctx.scene.agent(ctx.agent).model->semantics;
  const double half_h = 0.5 * sem.fov_h, half_v = 0.5 * sem.fov_v;
  const bool wedge = half_h < 0.5 * kPi - 1e-6, vert = half_v < 0.5 * kPi - 1e-6;
  const double tan_h = wedge ? std::tan(half_h) : 0, k_v = wedge && vert ? std::tan(half_v) / std::cos(half_h) : 0;
  const Cone cone(tan_h, k_v, wedge, vert, ctx.params.max_view_distance, ctx.params.see_cone_margin_cells * c);
  std::array<RowLine, 64> line_of;  // groupByEye: at most 64 members
  const std::span<RowLine> lines(line_of.data(), std::min<std::size_t>(fan.R_MW.size(), line_of.size()));
  for (std::size_t m = 0; m < lines.size(); ++m) lines[m].d = fan.R_MW[m].col(0) * c;
  fan.spans.clear();
  for (int k : sc.order[2])
    for (int j : sc.order[1]) {
      const std::ptrdiff_t row = j * nx + k * nxy;
      const Vec3 aw = grid.center(static_cast<std::size_t>(row)) - fan.eye;
      double u0 = fan.hi[0] + 1, u1 = fan.lo[0] - 1;
      for (std::size_t m = 0; m < lines.size(); ++m) {
        lines[m].a = fan.R_MW[m] * aw;
        double t0 = fan.lo[0], t1 = fan.hi[0];
        if (coneInterval(lines[m], aw, c, cone, t0, t1)) {
          u0 = std::min(u0, t0);
          u1 = std::max(u1, t1);
        }
      }
      const int i0 = std::max(fan.lo[0], static_cast<int>(u0)), i1 = std::min(fan.hi[0], static_cast<int>(u1));
      if (i0 <= i1) fan.spans.push_back({row, j, k, i0, i1});
    }
}

/// Light transmitted by the span cells inside the index box [b0, b1] (sc.light, 0 for occupied
/// cells) and which of them receive at least `threshold` (fan.seen). The light upwind of each cell
/// is what its neighbours towards the eye pass on: computed just before in this pass or left in
/// sc.light (1 outside the spans), so a pass over a box holding every changed cell and everything
/// beyond it from the eye gives the same values as a pass over everything. Cells owned by the
/// agent itself are transparent.
template <class T>
void sweep(const WorkspaceGrid& grid, SeeFan& fan, const T* own, T self_c, T free_c, float threshold, SeeScratch& sc,
           const int b0[3], const int b1[3]) {
  const Vec3& eye = fan.eye;
  const auto& ws = grid.workspace();
  const auto dims = grid.dims();
  const double c = grid.cell();
  const std::ptrdiff_t nx = dims[0], nxy = static_cast<std::ptrdiff_t>(dims[0]) * dims[1];
  const int* e = fan.e;
  if (sc.light.size() != grid.cellCount()) sc.light.assign(grid.cellCount(), 1.0f);
  float* light = sc.light.data();
  Bitset::Word* sw = fan.seen.words().data();
  // Per axis and index: the step away from the eye (-1, 0, +1), the upwind weight |centre - eye|
  // (0 on the eye's own index) and whether the upwind neighbour lies in the grid.
  using Axis = SeeScratch::Axis;
  const auto axis = [&](int a, int i) {
    const int s = i > e[a] ? 1 : i < e[a] ? -1 : 0;
    const double d = std::abs(ws.min[a] + (i + 0.5) * c - eye[a]);
    return Axis{s, s ? static_cast<float>(d) : 0.0f, s != 0 && i - s >= 0 && i - s < dims[static_cast<std::size_t>(a)]};
  };
  // Per x index the upwind weight (0 on the eye's index); rows of ones stand for the light
  // entering from outside the grid.
  const int e0 = e[0];
  sc.wx.assign(static_cast<std::size_t>(dims[0]), 0.0f);
  sc.ones.assign(static_cast<std::size_t>(dims[0]), 1.0f);
  sc.ra.resize(static_cast<std::size_t>(dims[0]));
  sc.rb.resize(static_cast<std::size_t>(dims[0]));
  for (int i = fan.lo[0]; i <= fan.hi[0]; ++i) sc.wx[static_cast<std::size_t>(i)] = axis(0, i).w;
  const float* wx = sc.wx.data();
  float* ra = sc.ra.data();
  float* rb = sc.rb.data();
  for (const SeeFan::Span& sp : fan.spans) {
    if (sp.j < b0[1] || sp.j > b1[1] || sp.k < b0[2] || sp.k > b1[2]) continue;
    const int i0 = std::max(sp.i0, b0[0]), i1 = std::min(sp.i1, b1[0]);
    if (i0 > i1) continue;
    const Axis ay = axis(1, sp.j), az = axis(2, sp.k);
    const std::ptrdiff_t row = sp.row;
    const float* ly = ay.s && ay.in ? light + row - ay.s * nx : sc.ones.data();
    const float* lz = az.s && az.in ? light + row - az.s * nxy : sc.ones.data();
    const float wy = ay.w, wz = az.w, wyz = wy + wz;
    // Light received = ra * (what the x neighbour towards the eye passes on) + rb: the division
    // and the y, z terms off the dependency chain along the row (this loop vectorises).
    for (int i = i0; i <= i1; ++i) {
      const float wsum = wx[i] + wyz;
      const float inv = wsum > 0 ? 1.0f / wsum : 0.0f;
      ra[i] = wx[i] * inv;
      rb[i] = wsum > 0 ? (wy * ly[i] + wz * lz[i]) * inv : 1.0f;
    }
    const auto cell = [&](int i, float gx) {
      const float l = ra[i] * gx + rb[i];
      const auto idx = static_cast<std::size_t>(row + i);
      const Bitset::Word m = Bitset::Word{1} << (idx & 63);
      sw[idx >> 6] = (sw[idx >> 6] & ~m) | (l >= threshold ? m : 0);
      const T o = own[idx];
      const float g = (o == free_c || o == self_c) ? l : 0.0f;
      light[idx] = g;
      return g;
    };
    if (e0 >= i0 && e0 <= i1) cell(e0, 0.0f);
    const int a0 = std::max(i0, e0 + 1), d0 = std::min(i1, e0 - 1);
    float g = a0 - 1 >= 0 ? light[row + a0 - 1] : 1.0f;
    for (int i = a0; i <= i1; ++i) g = cell(i, g);
    g = d0 + 1 < dims[0] ? light[row + d0 + 1] : 1.0f;
    for (int i = d0; i >= i0; --i) g = cell(i, g);
  }
}

/// Keeps the fan's span light (for later passes over a part of it) and restores light 1 there.
void storeLight(SeeFan& fan, SeeScratch& sc) {
  fan.light.clear();
  for (const SeeFan::Span& sp : fan.spans) {
    const auto a = sc.light.begin() + sp.row + sp.i0, b = sc.light.begin() + sp.row + sp.i1 + 1;
    fan.light.insert(fan.light.end(), a, b);
    std::fill(a, b, 1.0f);
  }
}
/// Puts the fan's kept span light back into sc.light.
void loadLight(const SeeFan& fan, SeeScratch& sc, std::size_t cells) {
  if (sc.light.size() != cells) sc.light.assign(cells, 1.0f);
  std::size_t q = 0;
  for (const SeeFan::Span& sp : fan.spans) {
    const std::size_t n = static_cast<std::size_t>(sp.i1 - sp.i0 + 1);
    std::copy(fan.light.begin() + static_cast<std::ptrdiff_t>(q),
              fan.light.begin() + static_cast<std::ptrdiff_t>(q + n), sc.light.begin() + sp.row + sp.i0);
    q += n;
  }
}

/// Sets bits [a, b] of `out` where `src` is set (want = true) or clear (want = false), minus `skip`.
inline void fillSpan(Bitset::Word* out, const Bitset::Word* src, const Bitset::Word* skip, std::size_t a, std::size_t b,
                     bool want) {
  for (std::size_t w = a >> 6; w <= (b >> 6); ++w) {
    Bitset::Word m = ~Bitset::Word{0};
    if (w == (a >> 6)) m &= ~Bitset::Word{0} << (a & 63);
    if (w == (b >> 6)) m &= ~Bitset::Word{0} >> (63 - (b & 63));
    out[w] |= m & (want ? src[w] : ~src[w]) & ~skip[w];
  }
}

/// Per object: its visible cells and field-of-view fraction (Eq. 4.3) as the solid angle of
/// those cells over that of the field of view (each cell ~ cell² / distance²).
void countObjects(const SeeContext& ctx, const SeeFan& fan, SeeResult& r) {
  const WorkspaceGrid& grid = ctx.grid;
  const auto& sem = ctx.scene.agent(ctx.agent).model->semantics;
  const double half_h = 0.5 * sem.fov_h, half_v = 0.5 * sem.fov_v;
  const Bitset::Word* vw = r.visible.words().data();
  const std::size_t ne = ctx.scene.entities().size();
  const double fov_sr = 4.0 * half_h * std::sin(std::min(half_v, 0.5 * kPi));
  const double c2 = grid.cell() * grid.cell();
  r.objects.resize(ne);
  for (std::size_t e = 0; e < ne; ++e) {
    ObjectSee& o = r.objects[e];
    const SparseCells& sc = ctx.entity_cells[e];
    int count = 0;
    double sr = 0;
    for (std::size_t q = 0; q < sc.word.size(); ++q)
      for (Bitset::Word m = sc.mask[q] & vw[sc.word[q]]; m; m &= m - 1) {
        const std::size_t idx =
            static_cast<std::size_t>(sc.word[q]) * 64 + static_cast<std::size_t>(std::countr_zero(m));
        ++count;
        sr += c2 / std::max((grid.center(idx) - fan.eye).squaredNorm(), c2);
      }
    o.visible_cells = count;
    o.fov_fraction = fov_sr > 0 ? std::min(1.0, sr / fov_sr) : 0.0;
  }
}

/// One member's maps from the fan's `seen` cells: each cell of the region whose centre is in its
/// field of view and view distance is visible when seen, occluded otherwise (the agent's own cells
/// are neither); then the per-object cell counts and field-of-view fractions. Per row the view
/// cells form at most two intervals (the wedge and sphere are convex along a line, the vertical
/// limit is a quadratic in the cell index); their ends are settled by the exact angle test and
/// the intervals are filled a word at a time.
void classifyMember(const SeeContext& ctx, const SeeFan& fan, std::size_t k, const int lo[3], const int hi[3],
                    const Bitset& seen, const Bitset& self_cells, SeeResult& r) {
  const WorkspaceGrid& grid = ctx.grid;
  const auto& sem = ctx.scene.agent(ctx.agent).model->semantics;
  const double half_h = 0.5 * sem.fov_h, half_v = 0.5 * sem.fov_v;
  const bool wedge = half_h < 0.5 * kPi - 1e-6, vert = half_v < 0.5 * kPi - 1e-6;
  const double tan_h = half_h < 0.5 * kPi ? std::tan(half_h) : 1e300,
               tan_v = half_v < 0.5 * kPi ? std::tan(half_v) : 1e300;
  const double k_v = wedge && vert ? tan_v / std::cos(half_h) * (1 + 1e-9) : 0;
  const double max_d2 = ctx.params.max_view_distance * ctx.params.max_view_distance;
  const std::size_t n = grid.cellCount();
  if (r.visible.size() != n)
    r.visible = Bitset(n);
  else
    r.visible.clear();
  if (r.occluded.size() != n)
    r.occluded = Bitset(n);
  else
    r.occluded.clear();
  Bitset::Word* vw = r.visible.words().data();
  Bitset::Word* ow = r.occluded.words().data();
  const Bitset::Word* sw = seen.words().data();
  const Bitset::Word* skip = self_cells.words().data();
  const Mat3& R = fan.R_MW[k];
  const double c = grid.cell();
  RowLine line;
  line.d = R.col(0) * c;
  const double T2 = tan_v * tan_v;
  const Vec3& dd = line.d;
  // Quadratic coefficient of the vertical limit z^2 - tan_v^2 (x^2 + y^2) <= 0: one per member.
  const double qa = dd.z() * dd.z() - T2 * (dd.x() * dd.x() + dd.y() * dd.y());
  const Cone cone(tan_h, k_v, wedge, vert, ctx.params.max_view_distance, 0.0);
  for (int kz = lo[2]; kz <= hi[2]; ++kz)
    for (int j = lo[1]; j <= hi[1]; ++j) {
      const std::size_t row = grid.index(0, j, kz);
      const Vec3 aw = grid.center(row) - fan.eye;
      line.a = R * aw;
      double t0 = lo[0], t1 = hi[0];
      if (!coneInterval(line, aw, c, cone, t0, t1)) continue;
      // The exact test of one cell (the reference's: inside the view sphere and the angles).
      const auto in = [&](int i) {
        const Vec3 v_W = aw + Vec3(i * c, 0, 0);
        return v_W.squaredNorm() <= max_d2 && inFov(line.a + double(i) * dd, half_h, half_v, tan_h, tan_v);
      };
      // Candidate pieces [p0, p1] of the row.
      double pc[2][2];
      int np = 0;
      const auto add = [&](double a, double b) {
        a = std::max(a, t0);
        b = std::min(b, t1);
        if (a <= b) {
          pc[np][0] = a;
          pc[np][1] = b;
          ++np;
        }
      };
      bool test_all = !vert || !wedge;
      if (test_all) {
        add(t0, t1);
      } else {
        const Vec3& a = line.a;
        const double qb = 2 * (a.z() * dd.z() - T2 * (a.x() * dd.x() + a.y() * dd.y()));
        const double qc = a.z() * a.z() - T2 * (a.x() * a.x() + a.y() * a.y());
        if (std::abs(qa) < 1e-12) {
          if (std::abs(qb) < 1e-12) {
            if (qc <= 1e-12) add(t0, t1);
          } else {
            const double r0 = -qc / qb;
            if (qb > 0)
              add(t0, std::ceil(r0) + 1);
            else
              add(std::floor(r0) - 1, t1);
          }
        } else {
          const double disc = qb * qb - 4 * qa * qc;
          if (disc < 0) {
            if (qa < 0) add(t0, t1);
          } else {
            const double sq = std::sqrt(disc);
            double r1 = (-qb - sq) / (2 * qa), r2 = (-qb + sq) / (2 * qa);
            if (r1 > r2) std::swap(r1, r2);
            if (qa > 0) {
              add(std::floor(r1) - 1, std::ceil(r2) + 1);
            } else if (std::ceil(r2) - std::floor(r1) <= 4) {
              add(t0, t1);  // a gap of a few cells: every cell is tested
              test_all = true;
            } else {
              add(t0, std::ceil(r1) + 1);
              add(std::floor(r2) - 1, t1);
            }
          }
        }
      }
      int prev_end = lo[0] - 1;
      for (int q = 0; q < np; ++q) {
        int s = static_cast<int>(pc[q][0]), e = static_cast<int>(pc[q][1]);
        s = std::max(s, prev_end + 1);
        e = std::min(e, hi[0]);
        const int next_lo = q + 1 < np ? static_cast<int>(pc[q + 1][0]) : hi[0] + 1;
        if (test_all) {
          // No closed form (or a narrow gap may lie inside): every cell of the piece is tested.
          for (int i = s; i <= e; ++i)
            if (in(i)) {
              const std::size_t idx = row + static_cast<std::size_t>(i);
              if ((skip[idx >> 6] >> (idx & 63)) & 1u) continue;
              const Bitset::Word b = Bitset::Word{1} << (idx & 63);
              ((sw[idx >> 6] & b) ? vw : ow)[idx >> 6] |= b;
            }
          prev_end = e;
          continue;
        }
        while (s <= e && !in(s)) ++s;
        while (e >= s && !in(e)) --e;
        if (s > e) continue;
        while (s - 1 > prev_end && s - 1 >= lo[0] && in(s - 1)) --s;
        while (e + 1 < next_lo && e + 1 <= hi[0] && in(e + 1)) ++e;
        prev_end = e;
        fillSpan(vw, sw, skip, row + static_cast<std::size_t>(s), row + static_cast<std::size_t>(e), true);
        fillSpan(ow, sw, skip, row + static_cast<std::size_t>(s), row + static_cast<std::size_t>(e), false);
      }
    }
  countObjects(ctx, fan, r);
}

/// The agent's own cells (neither visible nor occluded) into sc.self_cells.
void selfCells(const SeeContext& ctx, SeeScratch& sc) {
  const WorkspaceGrid& grid = ctx.grid;
  const std::int32_t self = static_cast<std::int32_t>(ctx.scene.agent(ctx.agent).entity.value());
  if (sc.self_cells.size() != grid.cellCount()) sc.self_cells = Bitset(grid.cellCount());
  sc.self_cells.clear();
  const SparseCells& mine = ctx.entity_cells[static_cast<std::size_t>(self)];
  for (std::size_t q = 0; q < mine.word.size(); ++q)
    for (Bitset::Word m = mine.mask[q]; m; m &= m - 1) {
      const std::size_t idx =
          static_cast<std::size_t>(mine.word[q]) * 64 + static_cast<std::size_t>(std::countr_zero(m));
      if (grid.owners()[idx] == self) sc.self_cells.set(idx);
    }
}

/// The light pass over the box [b0, b1] with the grid's owner codes (bytes when the scene is
/// small, so the grid stays in cache; else ints).
void sweepOwners(const SeeContext& ctx, SeeFan& fan, SeeScratch& sc, const int b0[3], const int b1[3]) {
  const WorkspaceGrid& grid = ctx.grid;
  const std::int32_t self = static_cast<std::int32_t>(ctx.scene.agent(ctx.agent).entity.value());
  const float th = static_cast<float>(ctx.params.see_light_threshold);
  if (!grid.ownerCodes().empty())
    sweep(grid, fan, grid.ownerCodes().data(), static_cast<std::uint8_t>(self + 1), std::uint8_t{0}, th, sc, b0, b1);
  else
    sweep(grid, fan, grid.owners().data(), self, WorkspaceGrid::kFree, th, sc, b0, b1);
}

/// The maps of every member of one fan (results res[k] for member k).
void computeFan(const SeeContext& ctx, SeeFan& fan, SeeResult* const* res, SeeScratch& sc) {
  const WorkspaceGrid& grid = ctx.grid;
  const auto& sem = ctx.scene.agent(ctx.agent).model->semantics;
  viewRegion(grid, fan, 0.5 * sem.fov_h, 0.5 * sem.fov_v, ctx.params.max_view_distance, fan.lo, fan.hi);
  if (fan.seen.size() != grid.cellCount())
    fan.seen = Bitset(grid.cellCount());
  else
    fan.seen.clear();
  buildSpans(ctx, fan, sc);
  sweepOwners(ctx, fan, sc, fan.lo, fan.hi);
  for (std::size_t k = 0; k < fan.members.size(); ++k)
    classifyMember(ctx, fan, k, fan.lo, fan.hi, fan.seen, sc.self_cells, *res[k]);
  storeLight(fan, sc);
}

/// After the cells inside the index box [c0, c1] changed owner: the light pass over the cells
/// that depend on them (the box and everything beyond it from the eye, per axis), then the view
/// cells there of every member take the new seen bits. Returns whether any cell was recomputed.
bool updateFan(const SeeContext& ctx, SeeFan& fan, SeeResult* const* res, SeeScratch& sc, const int c0[3],
               const int c1[3]) {
  int b0[3], b1[3];
  for (int a = 0; a < 3; ++a) {
    b0[a] = c1[a] < fan.e[a] ? fan.lo[a] : c0[a] > fan.e[a] ? c0[a] : fan.lo[a];
    b1[a] = c1[a] < fan.e[a] ? c1[a] : c0[a] > fan.e[a] ? fan.hi[a] : fan.hi[a];
    b0[a] = std::max(b0[a], fan.lo[a]);
    b1[a] = std::min(b1[a], fan.hi[a]);
    if (b0[a] > b1[a]) return false;
  }
  loadLight(fan, sc, ctx.grid.cellCount());
  sweepOwners(ctx, fan, sc, b0, b1);
  storeLight(fan, sc);
  const Bitset::Word* sw = fan.seen.words().data();
  bool any = false;
  for (std::size_t k = 0; k < fan.members.size(); ++k) {
    Bitset::Word* vw = res[k]->visible.words().data();
    Bitset::Word* ow = res[k]->occluded.words().data();
    for (const SeeFan::Span& sp : fan.spans) {
      if (sp.j < b0[1] || sp.j > b1[1] || sp.k < b0[2] || sp.k > b1[2]) continue;
      const int i0 = std::max(sp.i0, b0[0]), i1 = std::min(sp.i1, b1[0]);
      if (i0 > i1) continue;
      any = true;
      const auto a = static_cast<std::size_t>(sp.row + i0), b = static_cast<std::size_t>(sp.row + i1);
      for (std::size_t w = a >> 6; w <= (b >> 6); ++w) {
        Bitset::Word m = ~Bitset::Word{0};
        if (w == (a >> 6)) m &= ~Bitset::Word{0} << (a & 63);
        if (w == (b >> 6)) m &= ~Bitset::Word{0} >> (63 - (b & 63));
        // The view cells are fixed (the field of view did not move): only their class changes.
        const Bitset::Word view = (vw[w] | ow[w]) & m;
        vw[w] = (vw[w] & ~m) | (view & sw[w]);
        ow[w] = (ow[w] & ~m) | (view & ~sw[w]);
      }
    }
    countObjects(ctx, fan, *res[k]);
  }
  return any;
}

}  // namespace

void computeSee(const SeeContext& ctx, const std::vector<VirtualState>& states, const std::vector<int>& which,
                std::vector<SeeResult>& out, SeeScratch& sc, SeeFans& fans_out) {
  const auto groups = groupByEye(states, which, ctx.params.eye_share_distance);
  fans_out.fans.resize(groups.size());
  fans_out.valid = true;
  selfCells(ctx, sc);
  std::vector<SeeResult*> res;
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    SeeFan& fan = fans_out.fans[gi];
    fan.members = groups[gi];
    fan.eye = states[static_cast<std::size_t>(fan.members[0])].X_WE.translation();
    fan.R_MW.clear();
    res.clear();
    for (int s : fan.members) {
      fan.R_MW.push_back(states[static_cast<std::size_t>(s)].X_WE.linear().transpose());
      res.push_back(&out[static_cast<std::size_t>(s)]);
    }
    computeFan(ctx, fan, res.data(), sc);
  }
}

bool updateSee(const SeeContext& ctx, const Aabb& box, SeeFans& fans, SeeScratch& sc,
               const std::vector<SeeResult*>& result_of, std::vector<int>& changed) {
  const auto& ws = ctx.grid.workspace();
  const auto dims = ctx.grid.dims();
  const double c = ctx.grid.cell();
  // The changed cells' index box.
  int c0[3], c1[3];
  for (int a = 0; a < 3; ++a) {
    c0[a] = std::max(0, static_cast<int>(std::floor((box.min[a] - ws.min[a]) / c)));
    c1[a] = std::min(dims[static_cast<std::size_t>(a)] - 1, static_cast<int>(std::floor((box.max[a] - ws.min[a]) / c)));
    if (c0[a] > c1[a]) return true;
  }
  std::vector<SeeResult*> res;
  for (SeeFan& fan : fans.fans) {
    res.clear();
    for (int s : fan.members) {
      SeeResult* r = result_of[static_cast<std::size_t>(s)];
      if (!r) return false;
      res.push_back(r);
    }
    if (updateFan(ctx, fan, res.data(), sc, c0, c1))
      changed.insert(changed.end(), fan.members.begin(), fan.members.end());
  }
  return true;
}

}  // namespace manava::perspective::detail
