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
#include <cmath>
#include <limits>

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

/// Light transmitted by every cell of the region (sc.light, 0 for occupied cells) and which cells
/// receive at least `threshold` (`seen`). Cells owned by the agent itself are transparent.
template <class T>
void propagate(const WorkspaceGrid& grid, const Vec3& eye, const int lo[3], const int hi[3], const T* own, T self_c,
               T free_c, float threshold, SeeScratch& sc, Bitset& seen) {
  const auto& ws = grid.workspace();
  const auto dims = grid.dims();
  const double c = grid.cell();
  const std::ptrdiff_t nx = dims[0], nxy = static_cast<std::ptrdiff_t>(dims[0]) * dims[1];
  int e[3];
  for (int a = 0; a < 3; ++a) e[a] = static_cast<int>(std::floor((eye[a] - ws.min[a]) / c));
  for (int a = 0; a < 3; ++a) outwardOrder(e[a], lo[a], hi[a], sc.order[a]);
  if (sc.light.size() != grid.cellCount()) sc.light.assign(grid.cellCount(), 0.0f);
  seen.clear();
  float* light = sc.light.data();
  Bitset::Word* sw = seen.words().data();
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
  const int lo0 = lo[0], hi0 = hi[0], e0 = e[0];
  sc.wx.assign(static_cast<std::size_t>(dims[0]), 0.0f);
  sc.ones.assign(static_cast<std::size_t>(dims[0]), 1.0f);
  for (int i = lo0; i <= hi0; ++i) sc.wx[static_cast<std::size_t>(i)] = axis(0, i).w;
  const float* wx = sc.wx.data();
  for (int k : sc.order[2]) {
    const Axis az = axis(2, k);
    for (int j : sc.order[1]) {
      const Axis ay = axis(1, j);
      const std::ptrdiff_t row = j * nx + k * nxy;
      const float* ly = ay.s && ay.in ? light + row - ay.s * nx : sc.ones.data();
      const float* lz = az.s && az.in ? light + row - az.s * nxy : sc.ones.data();
      const float wy = ay.w, wz = az.w;
      // One cell from the light `gx` its x neighbour towards the eye passes on; returns what it
      // passes on itself. Along a row this is the only dependency (the y and z neighbours' rows
      // come earlier), so the division stays off the chain.
      const auto cell = [&](int i, float gx) {
        const float wsum = wx[i] + wy + wz;
        const float l = wsum > 0 ? (wx[i] * gx + wy * ly[i] + wz * lz[i]) / wsum : 1.0f;
        const auto idx = static_cast<std::size_t>(row + i);
        sw[idx >> 6] |= Bitset::Word{l >= threshold} << (idx & 63);
        const T o = own[idx];
        const float g = (o == free_c || o == self_c) ? l : 0.0f;
        light[idx] = g;
        return g;
      };
      if (e0 >= lo0 && e0 <= hi0) cell(e0, 0.0f);
      const int a0 = std::max(lo0, e0 + 1), d0 = std::min(hi0, e0 - 1);
      float g = a0 - 1 >= 0 ? light[row + a0 - 1] : 1.0f;
      for (int i = a0; i <= hi0; ++i) g = cell(i, g);
      g = d0 + 1 < dims[0] ? light[row + d0 + 1] : 1.0f;
      for (int i = d0; i >= lo0; --i) g = cell(i, g);
    }
  }
}

/// One member's maps from the fan's `seen` cells: each cell of the region whose centre is in its
/// field of view and view distance is visible when seen, occluded otherwise (the agent's own cells
/// are neither); then the per-object cell counts and field-of-view fractions.
template <class T>
void classifyMember(const SeeContext& ctx, const SeeFan& fan, std::size_t k, const int lo[3], const int hi[3],
                    const T* own, T self_c, const Bitset& seen, SeeResult& r) {
  const WorkspaceGrid& grid = ctx.grid;
  const auto& sem = ctx.scene.agent(ctx.agent).model->semantics;
  const double half_h = 0.5 * sem.fov_h, half_v = 0.5 * sem.fov_v;
  const double tan_h = half_h < 0.5 * kPi ? std::tan(half_h) : 1e300,
               tan_v = half_v < 0.5 * kPi ? std::tan(half_v) : 1e300;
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
  const Mat3& R = fan.R_MW[k];
  const Vec3 step_M = R.col(0) * grid.cell();
  const Vec3 step_W = Vec3::UnitX() * grid.cell();
  const double k_v = tan_v / std::cos(half_h) * (1 + 1e-9);
  for (int kz = lo[2]; kz <= hi[2]; ++kz)
    for (int j = lo[1]; j <= hi[1]; ++j) {
      const std::size_t row = grid.index(lo[0], j, kz);
      Vec3 v_W = grid.center(row) - fan.eye;
      Vec3 v_M = R * v_W;
      // Along the row the member-frame vector is linear in i: "in front" and the horizontal
      // half angle are half-planes, so only an interval of the row (widened by a cell) is tested.
      double t0 = 0, t1 = hi[0] - lo[0];
      const auto halfPlane = [&](double a, double b) {  // a + b t >= 0
        if (std::abs(b) < 1e-12) {
          if (a < -1e-9) t1 = -1;
          return;
        }
        const double t = -a / b;
        if (b > 0)
          t0 = std::max(t0, std::floor(t) - 1);
        else
          t1 = std::min(t1, std::ceil(t) + 1);
      };
      halfPlane(v_M.x(), step_M.x());
      if (half_h < 0.5 * kPi - 1e-6) {
        halfPlane(tan_h * v_M.x() - v_M.y(), tan_h * step_M.x() - step_M.y());
        halfPlane(tan_h * v_M.x() + v_M.y(), tan_h * step_M.x() + step_M.y());
        // Inside that wedge hypot(x, y) <= x / cos(half_h): |z| <= k x is necessary.
        if (half_v < 0.5 * kPi - 1e-6) {
          halfPlane(k_v * v_M.x() - v_M.z(), k_v * step_M.x() - step_M.z());
          halfPlane(k_v * v_M.x() + v_M.z(), k_v * step_M.x() + step_M.z());
        }
      }
      // The view sphere: (x + t c)^2 <= max_d^2 - y^2 - z^2 along the row.
      const double r2 = max_d2 - v_W.y() * v_W.y() - v_W.z() * v_W.z();
      if (r2 < 0) continue;
      const double c = grid.cell(), rr = std::sqrt(r2);
      t0 = std::max(t0, std::floor((-rr - v_W.x()) / c) - 1);
      t1 = std::min(t1, std::ceil((rr - v_W.x()) / c) + 1);
      if (t0 > t1) continue;
      v_W += step_W * t0;
      v_M += step_M * t0;
      for (int i = lo[0] + static_cast<int>(t0); i <= lo[0] + static_cast<int>(t1); ++i, v_W += step_W, v_M += step_M) {
        if (v_W.squaredNorm() > max_d2 || !inFov(v_M, half_h, half_v, tan_h, tan_v)) continue;
        const std::size_t idx = row + static_cast<std::size_t>(i - lo[0]);
        if (own[idx] == self_c) continue;
        const Bitset::Word b = Bitset::Word{1} << (idx & 63);
        ((sw[idx >> 6] & b) ? vw : ow)[idx >> 6] |= b;
      }
    }
  // Field-of-view fraction (Eq. 4.3) as the solid angle of the object's visible cells over that of
  // the field of view (each cell ~ cell² / distance²).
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

/// The maps of every member of one fan (results res[k] for member k).
void computeFan(const SeeContext& ctx, SeeFan& fan, SeeResult* const* res, SeeScratch& sc) {
  const WorkspaceGrid& grid = ctx.grid;
  const auto& sem = ctx.scene.agent(ctx.agent).model->semantics;
  viewRegion(grid, fan, 0.5 * sem.fov_h, 0.5 * sem.fov_v, ctx.params.max_view_distance, fan.lo, fan.hi);
  const std::int32_t self = static_cast<std::int32_t>(ctx.scene.agent(ctx.agent).entity.value());
  if (sc.seen.size() != grid.cellCount()) sc.seen = Bitset(grid.cellCount());
  const float th = static_cast<float>(ctx.params.see_light_threshold);
  // Owners as bytes when the scene is small (the grid then stays in cache), else as ints.
  if (!grid.ownerCodes().empty()) {
    const std::uint8_t* own = grid.ownerCodes().data();
    const auto self_c = static_cast<std::uint8_t>(self + 1);
    propagate(grid, fan.eye, fan.lo, fan.hi, own, self_c, std::uint8_t{0}, th, sc, sc.seen);
    for (std::size_t k = 0; k < fan.members.size(); ++k)
      classifyMember(ctx, fan, k, fan.lo, fan.hi, own, self_c, sc.seen, *res[k]);
  } else {
    const std::int32_t* own = grid.owners().data();
    propagate(grid, fan.eye, fan.lo, fan.hi, own, self, WorkspaceGrid::kFree, th, sc, sc.seen);
    for (std::size_t k = 0; k < fan.members.size(); ++k)
      classifyMember(ctx, fan, k, fan.lo, fan.hi, own, self, sc.seen, *res[k]);
  }
}

}  // namespace

void computeSee(const SeeContext& ctx, const std::vector<VirtualState>& states, const std::vector<int>& which,
                std::vector<SeeResult>& out, SeeScratch& sc, SeeFans& fans_out) {
  const auto groups = groupByEye(states, which, ctx.params.eye_share_distance);
  fans_out.fans.resize(groups.size());
  fans_out.valid = true;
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
  const double c = ctx.grid.cell();
  std::vector<SeeResult*> res;
  for (SeeFan& fan : fans.fans) {
    // Light flows away from the eye inside the region only: changes outside it cannot matter.
    Aabb region;
    region.extend(Vec3(ws.min[0] + fan.lo[0] * c, ws.min[1] + fan.lo[1] * c, ws.min[2] + fan.lo[2] * c));
    region.extend(
        Vec3(ws.min[0] + (fan.hi[0] + 1) * c, ws.min[1] + (fan.hi[1] + 1) * c, ws.min[2] + (fan.hi[2] + 1) * c));
    if (!region.overlaps(box)) continue;
    res.clear();
    for (int s : fan.members) {
      SeeResult* r = result_of[static_cast<std::size_t>(s)];
      if (!r) return false;
      res.push_back(r);
    }
    computeFan(ctx, fan, res.data(), sc);
    changed.insert(changed.end(), fan.members.begin(), fan.members.end());
  }
  return true;
}

}  // namespace manava::perspective::detail
