// Places and objects an agent sees (thesis §4.3.1, §4.3.2): fans of rays from the eye marched
// through the grid with a 3D DDA; cells up to and including the first occupied one are visible,
// later ones occluded. See-states sharing an eye point share one fan: a ray is marched once and
// written into every state whose field of view contains it.
#include <algorithm>
#include <cmath>
#include <limits>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "engine_internal.h"
#include "manava/world/shape.h"

namespace manava::perspective::detail {

namespace {

constexpr float kInfF = std::numeric_limits<float>::infinity();

/// az, el of a direction expressed in a frame whose +x looks forward, z up.
inline void azEl(const Vec3& d, double& az, double& el) {
  az = std::atan2(d.y(), d.x());
  el = std::atan2(d.z(), std::hypot(d.x(), d.y()));
}

void finishObjects(const std::vector<SparseCells>& cells, std::size_t ne, const int* through, const int* hit, int nrays,
                   const float* occl, SeeResult& r) {
  r.objects.assign(ne, ObjectSee{});
  for (std::size_t e = 0; e < ne; ++e) {
    ObjectSee& o = r.objects[e];
    o.visible_cells = static_cast<int>(cells[e].countAnd(r.visible));
    o.status = hit[e] > 0 ? SeeStatus::kVisible : through[e] > 0 ? SeeStatus::kOccluded : SeeStatus::kInvisible;
    o.score = through[e] > 0 ? double(hit[e]) / through[e] : 0.0;
    o.fov_fraction = nrays > 0 ? double(hit[e]) / nrays : 0.0;
    if (!occl) continue;
    std::vector<std::pair<float, std::uint32_t>> list;
    for (std::size_t j = 0; j < ne; ++j)
      if (occl[e * ne + j] < kInfF) list.emplace_back(occl[e * ne + j], static_cast<std::uint32_t>(j));
    std::sort(list.begin(), list.end());
    for (const auto& [t, j] : list) o.occluders.push_back(EntityId(j));
  }
}

/// Reference: one ray per cell per state, no reuse (the benchmark's baseline).
void naiveSee(const WorkspaceGrid& grid, const world::Scene& scene, AgentId agent, const VirtualState& s,
              const PerspectiveParams& params, const std::vector<SparseCells>& sparse, SeeResult& r) {
  const std::int32_t self = static_cast<std::int32_t>(scene.agent(agent).entity.value());
  const auto& sem = scene.agent(agent).model->semantics;
  const Vec3 eye = s.X_WE.translation();
  const Mat3 R_EW = s.X_WE.linear().transpose();
  const std::size_t n = grid.cellCount(), ne = scene.entities().size();
  r.visible = Bitset(n);
  r.occluded = Bitset(n);
  std::vector<int> through(ne, 0), hit(ne, 0);
  const auto& owners = grid.owners();
  for (std::size_t c = 0; c < n; ++c) {
    const Vec3 p = grid.center(c);
    const Vec3 v = p - eye;
    const double dist = v.norm();
    if (dist > params.max_view_distance || dist < 1e-9) continue;
    double az, el;
    azEl(R_EW * v, az, el);
    if (std::abs(az) > 0.5 * sem.fov_h || std::abs(el) > 0.5 * sem.fov_v) continue;
    const std::int32_t target_owner = owners[c];
    if (target_owner == self) continue;
    bool blocked = false;
    marchSegment(grid, eye, v / dist, dist, [&](std::size_t idx, double) {
      if (idx == c) return false;
      const std::int32_t o = owners[idx];
      if (o != WorkspaceGrid::kFree && o != self) {
        blocked = true;
        return false;
      }
      return true;
    });
    (blocked ? r.occluded : r.visible).set(c);
  }
  // Object classes from cells (no pixel statistics in the reference).
  for (std::size_t e = 0; e < ne; ++e) {
    const Bitset& cells = grid.cellsOf(EntityId(static_cast<std::uint32_t>(e)));
    hit[e] = static_cast<int>(cells.countAnd(r.visible));
    through[e] = hit[e] + static_cast<int>(cells.countAnd(r.occluded));
  }
  finishObjects(sparse, ne, through.data(), hit.data(), 0, nullptr, r);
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

/// Segment [p, p + d * t_max] against a box (slab test, inclusive).
inline bool segmentHitsBox(const Vec3& p, const Vec3& d, double t_max, const Aabb& b) {
  double t0 = 0, t1 = t_max;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(d[a]) < 1e-15) {
      if (p[a] < b.min[a] || p[a] > b.max[a]) return false;
      continue;
    }
    double ta = (b.min[a] - p[a]) / d[a], tb = (b.max[a] - p[a]) / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

/// The visible cells of a fan member are those its rays saw at least once: bits from the
/// per-cell ray counts, written word by word in cell order (the marching loops then only count).
/// Only the cells [lo, hi) can have counts; the words outside them are zeroed.
void visibleFromCounts(const std::uint8_t* cnt, std::size_t n, std::size_t lo, std::size_t hi, Bitset::Word* w) {
  const std::size_t nw = (n + 63) / 64, full = n / 64;
  const std::size_t wlo = lo < hi ? lo / 64 : 0, whi = lo < hi ? std::min(nw, (hi + 63) / 64) : 0;
  std::fill(w, w + wlo, Bitset::Word{0});
  std::fill(w + whi, w + nw, Bitset::Word{0});
  for (std::size_t i = wlo; i < std::min(whi, full); ++i) {
    const std::uint8_t* c = cnt + i * 64;
#if defined(__SSE2__)
    const __m128i z = _mm_setzero_si128();
    const auto zeros = [&](int o) {
      return static_cast<Bitset::Word>(static_cast<std::uint32_t>(
          _mm_movemask_epi8(_mm_cmpeq_epi8(_mm_loadu_si128(reinterpret_cast<const __m128i*>(c + o)), z))));
    };
    w[i] = ~(zeros(0) | zeros(16) << 16 | zeros(32) << 32 | zeros(48) << 48);
#else
    Bitset::Word b = 0;
    for (int k = 0; k < 64; ++k) b |= Bitset::Word{c[k] != 0} << k;
    w[i] = b;
#endif
  }
  if (n % 64 && whi > full) {
    Bitset::Word b = 0;
    for (std::size_t k = 0; k < n % 64; ++k) b |= Bitset::Word{cnt[full * 64 + k] != 0} << k;
    w[full] = b;
  }
}

}  // namespace

namespace {

/// Whether a cell's centre lies inside one member's field of view and view distance.
struct ViewTest {
  const WorkspaceGrid& grid;
  Vec3 eye;
  Mat3 R_MW;
  double half_h, half_v, tan_h, tan_v, max_d;
  bool operator()(std::size_t c) const {
    const Vec3 v = grid.center(c) - eye;
    if (v.squaredNorm() > max_d * max_d) return false;
    return inFov(R_MW * v, half_h, half_v, tan_h, tan_v);
  }
};

/// Clears the bits of `b` whose cell centre is out of view.
void keepInView(Bitset& b, const ViewTest& in_view) {
  auto& w = b.words();
  for (std::size_t k = 0; k < w.size(); ++k) {
    Bitset::Word keep = w[k];
    for (Bitset::Word m = w[k]; m; m &= m - 1) {
      const int bit = std::countr_zero(m);
      if (!in_view(k * 64 + static_cast<std::size_t>(bit))) keep &= ~(Bitset::Word{1} << bit);
    }
    w[k] = keep;
  }
}

}  // namespace

void finishSeeMember(const SeeContext& ctx, const SeeFan& fan, std::size_t k, SeeResult& r, SeeScratch& sc) {
  const std::size_t ne = ctx.scene.entities().size();
  sc.through.assign(ne, 0);
  sc.hit.assign(ne, 0);
  sc.occl.assign(ne * ne, kInfF);
  int nrays = 0;
  const std::uint64_t bit = std::uint64_t{1} << k;
  for (std::size_t ri = 0; ri < fan.mask.size(); ++ri) {
    if (!(fan.mask[ri] & bit)) continue;
    ++nrays;
    const RayRecord& ro = fan.rec[ri];
    for (int a = 0; a < ro.n; ++a) {
      const auto e = static_cast<std::size_t>(ro.owner[a]);
      ++sc.through[e];
      if (a == 0) ++sc.hit[e];
      for (int b = 0; b < a; ++b) {
        float& slot = sc.occl[e * ne + static_cast<std::size_t>(ro.owner[b])];
        slot = std::min(slot, ro.t[b]);
      }
    }
  }
  finishObjects(ctx.entity_cells, ne, sc.through.data(), sc.hit.data(), nrays, sc.occl.data(), r);
}

void naiveSeeAll(const SeeContext& ctx, const std::vector<VirtualState>& states, const std::vector<int>& which,
                 std::vector<SeeResult>& out) {
  for (int w : which)
    naiveSee(ctx.grid, ctx.scene, ctx.agent, states[static_cast<std::size_t>(w)], ctx.params, ctx.entity_cells,
             out[static_cast<std::size_t>(w)]);
}

void computeSee(const SeeContext& ctx, const std::vector<VirtualState>& states, const std::vector<int>& which,
                std::vector<SeeResult>& out, SeeScratch& sc, SeeFans& fans_out) {
  const WorkspaceGrid& grid = ctx.grid;
  const PerspectiveParams& params = ctx.params;
  const std::size_t n = grid.cellCount();
  const std::int32_t self = static_cast<std::int32_t>(ctx.scene.agent(ctx.agent).entity.value());
  const auto& sem = ctx.scene.agent(ctx.agent).model->semantics;
  const double half_h = 0.5 * sem.fov_h, half_v = 0.5 * sem.fov_v;
  const double tan_h = half_h < 0.5 * kPi ? std::tan(half_h) : 1e300,
               tan_v = half_v < 0.5 * kPi ? std::tan(half_v) : 1e300;
  const double step = params.ray_angle_step > 0 ? params.ray_angle_step : grid.cell() / params.ray_reference_distance;
  // Rays run one step beyond the field of view so that every cell whose centre lies inside it is
  // crossed; cells are then kept only when their centre is in view (inView), as in the reference.
  const double half_h_ray = std::min(0.5 * kPi, half_h + step), half_v_ray = std::min(0.5 * kPi, half_v + step);
  const double tan_h_ray = half_h_ray < 0.5 * kPi ? std::tan(half_h_ray) : 1e300,
               tan_v_ray = half_v_ray < 0.5 * kPi ? std::tan(half_v_ray) : 1e300;
  const std::int32_t* owners = grid.owners().data();
  const std::uint8_t* codes = grid.ownerCodes().empty() ? nullptr : grid.ownerCodes().data();

  const auto groups = groupByEye(states, which, params.eye_share_distance);
  fans_out.fans.resize(groups.size());
  fans_out.valid = true;
  for (std::size_t gi = 0; gi < groups.size(); ++gi) {
    const std::vector<int>& members = groups[gi];
    SeeFan& fan = fans_out.fans[gi];
    fan.members = members;
    const Vec3 eye = states[static_cast<std::size_t>(members[0])].X_WE.translation();
    fan.eye = eye;
    const std::size_t m = members.size();
    const Mat3 R_WG = states[static_cast<std::size_t>(members[0])].X_WE.linear();
    std::vector<Mat3> R_MW(m);
    double az_lo = 1e9, az_hi = -1e9, el_lo = 1e9, el_hi = -1e9;
    for (std::size_t k = 0; k < m; ++k) {
      const Mat3 R_WM = states[static_cast<std::size_t>(members[k])].X_WE.linear();
      R_MW[k] = R_WM.transpose();
      // Bounding az/el box of this member's field of view in the group frame.
      for (int a = 0; a <= 8; ++a)
        for (int b = 0; b <= 8; ++b) {
          if (a != 0 && a != 8 && b != 0 && b != 8) continue;
          const double az = -half_h + 2 * half_h * a / 8, el = -half_v + 2 * half_v * b / 8;
          const Vec3 d_M(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
          double gaz, gel;
          azEl(R_WG.transpose() * (R_WM * d_M), gaz, gel);
          az_lo = std::min(az_lo, gaz);
          az_hi = std::max(az_hi, gaz);
          el_lo = std::min(el_lo, gel);
          el_hi = std::max(el_hi, gel);
        }
    }
    az_lo = std::max(-kPi, az_lo - step);
    az_hi = std::min(kPi, az_hi + step);
    el_lo = std::max(-0.5 * kPi, el_lo - step);
    el_hi = std::min(0.5 * kPi, el_hi + step);

    Bitset::Word* occ[64];
    std::uint8_t* cnt[64];
    fan.count.resize(m);
    fan.dirty.resize(m);
    // Per member, the smallest and largest start / last-seen cell of its rays: a ray's z layer is
    // monotone along it, so every cell it counts lies in the z layers between these.
    std::size_t seen_lo[64], seen_hi[64];
    for (std::size_t k = 0; k < m; ++k) {
      SeeResult& r = out[static_cast<std::size_t>(members[k])];
      if (r.visible.size() != n) r.visible = Bitset(n);  // overwritten from the counts below
      if (r.occluded.size() != n)
        r.occluded = Bitset(n);
      else
        r.occluded.clear();
      occ[k] = r.occluded.words().data();
      std::vector<std::uint8_t>& ck = fan.count[k];
      if (ck.size() != n) {
        ck.assign(n, 0);
      } else {
        const auto [lo, hi] = fan.dirty[k];
        if (lo < std::min(hi, n))
          std::fill(ck.begin() + static_cast<std::ptrdiff_t>(lo),
                    ck.begin() + static_cast<std::ptrdiff_t>(std::min(hi, n)), std::uint8_t{0});
      }
      cnt[k] = ck.data();
      seen_lo[k] = n;
      seen_hi[k] = 0;
    }
    const int n_el = static_cast<int>(std::floor((el_hi - el_lo) / step)) + 1;
    const int n_az = static_cast<int>(std::floor((az_hi - az_lo) / step)) + 1;
    std::vector<double> caz(static_cast<std::size_t>(n_az)), saz(static_cast<std::size_t>(n_az));
    for (int ia = 0; ia < n_az; ++ia) {
      const double az = az_lo + ia * step;
      caz[static_cast<std::size_t>(ia)] = std::cos(az);
      saz[static_cast<std::size_t>(ia)] = std::sin(az);
    }
    fan.R_MW = R_MW;
    fan.dir.clear();
    fan.mask.clear();
    fan.vis_steps.clear();
    fan.rec.clear();
    // The eye's cell, when it lies in the grid: every ray then starts there at t = 0.
    int eye_ijk[3];
    const bool eye_in = DdaCursor::cellOf(grid, eye, eye_ijk);
    const std::size_t max_rays = static_cast<std::size_t>(n_el) * static_cast<std::size_t>(n_az);
    fan.dir.reserve(max_rays);
    fan.mask.reserve(max_rays);
    fan.vis_steps.reserve(max_rays);
    fan.rec.reserve(max_rays);
    for (int ie = 0; ie < n_el; ++ie) {
      const double el = el_lo + ie * step;
      const double ce = std::cos(el), se = std::sin(el);
      for (int ia = 0; ia < n_az; ++ia) {
        const Vec3 d_W =
            R_WG * Vec3(ce * caz[static_cast<std::size_t>(ia)], ce * saz[static_cast<std::size_t>(ia)], se);
        std::uint64_t mask = 0;
        for (std::size_t k = 0; k < m; ++k)
          if (inFov(R_MW[k] * d_W, half_h_ray, half_v_ray, tan_h_ray, tan_v_ray)) mask |= std::uint64_t{1} << k;
        if (!mask) continue;
        // Owners as bytes when the scene is small (the grid then stays in cache), else as ints.
        const auto march = [&]<class T>(const T* own, T self_c, T free_c, auto decode) {
          RayRecord ro;
          bool hit_yet = false;
          T last = free_c;
          std::uint32_t steps = 0, vis_steps = 0;
          DdaCursor cur;
          if (eye_in ? cur.startInside(grid, eye, d_W, params.max_view_distance, eye_ijk)
                     : cur.start(grid, eye, d_W, params.max_view_distance)) {
            bool more = true;
            const std::size_t first_idx = cur.idx();
            std::size_t seen_idx = first_idx;
            // Up to and including the first hit: seen.
            if (m == 1) {
              std::uint8_t* cn = cnt[0];
              do {
                ++steps;
                const std::size_t idx = cur.idx();
                const std::int32_t o = own[idx];
                if (o == self_c) continue;
                cn[idx] = static_cast<std::uint8_t>(cn[idx] + (cn[idx] != 255));
                if (o != free_c) {
                  vis_steps = steps;
                  seen_idx = idx;
                  hit_yet = true;
                  last = o;
                  ro.add(decode(o), static_cast<float>(cur.t()));
                  more = cur.next();
                  break;
                }
              } while ((more = cur.next()));
            } else {
              do {
                ++steps;
                const std::size_t idx = cur.idx();
                const std::int32_t o = own[idx];
                if (o == self_c) continue;
                for (std::uint64_t mm = mask; mm; mm &= mm - 1) {
                  const int k = std::countr_zero(mm);
                  std::uint8_t& c = cnt[k][idx];
                  c = static_cast<std::uint8_t>(c + (c != 255));
                }
                if (o != free_c) {
                  vis_steps = steps;
                  seen_idx = idx;
                  hit_yet = true;
                  last = o;
                  ro.add(decode(o), static_cast<float>(cur.t()));
                  more = cur.next();
                  break;
                }
              } while ((more = cur.next()));
            }
            if (!hit_yet) seen_idx = cur.idx();  // the last cell (next() left it in place)
            const std::size_t ray_lo = std::min(first_idx, seen_idx), ray_hi = std::max(first_idx, seen_idx);
            for (std::uint64_t mm = mask; mm; mm &= mm - 1) {
              const int k = std::countr_zero(mm);
              seen_lo[k] = std::min(seen_lo[k], ray_lo);
              seen_hi[k] = std::max(seen_hi[k], ray_hi);
            }
            // Behind it: occluded; the entities met are recorded.
            if (hit_yet && more) {
              if (m == 1) {
                Bitset::Word* oc = occ[0];
                do {
                  ++steps;
                  const std::size_t idx = cur.idx();
                  const std::int32_t o = own[idx];
                  if (o == self_c) continue;
                  oc[idx >> 6] |= Bitset::Word{1} << (idx & 63);
                  // Runs of one entity's cells: only its first cell can add it.
                  if (o != free_c && o != last) {
                    ro.add(decode(o), static_cast<float>(cur.t()));
                    last = o;
                  }
                } while (cur.next());
              } else {
                do {
                  ++steps;
                  const std::size_t idx = cur.idx();
                  const std::int32_t o = own[idx];
                  if (o == self_c) continue;
                  const Bitset::Word b = Bitset::Word{1} << (idx & 63);
                  for (std::uint64_t mm = mask; mm; mm &= mm - 1) occ[std::countr_zero(mm)][idx >> 6] |= b;
                  if (o != free_c && o != last) {
                    ro.add(decode(o), static_cast<float>(cur.t()));
                    last = o;
                  }
                } while (cur.next());
              }
            }
          }
          fan.vis_steps.push_back(hit_yet ? vis_steps : steps);
          fan.rec.push_back(ro);
        };
        if (codes)
          march(codes, static_cast<std::uint8_t>(self + 1), std::uint8_t{0},
                [](std::uint8_t o) { return static_cast<std::int32_t>(o) - 1; });
        else
          march(owners, self, WorkspaceGrid::kFree, [](std::int32_t o) { return o; });
        fan.dir.push_back(d_W);
        fan.mask.push_back(mask);
      }
    }
    for (std::size_t k = 0; k < m; ++k) {
      SeeResult& r = out[static_cast<std::size_t>(members[k])];
      // Whole z layers between the extreme cells (empty when no ray counted).
      const std::size_t layer = static_cast<std::size_t>(grid.dims()[0]) * static_cast<std::size_t>(grid.dims()[1]);
      const std::size_t lo = seen_lo[k] <= seen_hi[k] ? seen_lo[k] / layer * layer : 0,
                        hi = seen_lo[k] <= seen_hi[k] ? std::min(n, (seen_hi[k] / layer + 1) * layer) : 0;
      fan.dirty[k] = {lo, hi};
      visibleFromCounts(cnt[k], n, lo, hi, r.visible.words().data());
      r.occluded.subtract(r.visible);  // visible wins when rays disagree (ambiguity §7.4)
      const ViewTest in_view{grid, eye, R_MW[k], half_h, half_v, tan_h, tan_v, params.max_view_distance};
      keepInView(r.visible, in_view);
      keepInView(r.occluded, in_view);
      finishSeeMember(ctx, fan, k, r, sc);
    }
  }
}

bool updateSee(const SeeContext& ctx, const Aabb& box, SeeFans& fans, SeeScratch& sc,
               const std::vector<SeeResult*>& result_of, std::vector<int>& changed) {
  const WorkspaceGrid& grid = ctx.grid;
  const std::int32_t self = static_cast<std::int32_t>(ctx.scene.agent(ctx.agent).entity.value());
  const std::int32_t* owners = grid.owners().data();
  const double max_d = ctx.params.max_view_distance;
  const auto& sem = ctx.scene.agent(ctx.agent).model->semantics;
  const double half_h = 0.5 * sem.fov_h, half_v = 0.5 * sem.fov_v;
  const double tan_h = half_h < 0.5 * kPi ? std::tan(half_h) : 1e300,
               tan_v = half_v < 0.5 * kPi ? std::tan(half_v) : 1e300;
  for (SeeFan& fan : fans.fans) {
    std::uint64_t touched_members = 0;
    for (std::size_t ri = 0; ri < fan.dir.size(); ++ri) {
      if (!segmentHitsBox(fan.eye, fan.dir[ri], max_d, box)) continue;
      const std::uint64_t mask = fan.mask[ri];
      const std::uint32_t old_vis = fan.vis_steps[ri];
      // Re-march: a cell changes side where "seen before" (step < old_vis) and "seen now" (no hit
      // earlier on the ray) disagree; counts and bits follow.
      RayRecord ro;
      bool hit_yet = false, saturated = false;
      std::uint32_t steps = 0, vis_steps = 0;
      marchSegment(grid, fan.eye, fan.dir[ri], max_d, [&](std::size_t idx, double t) {
        const bool was_vis = steps < old_vis;
        ++steps;
        const std::int32_t o = owners[idx];
        if (o == self) return true;
        const bool is_vis = !hit_yet;
        if (was_vis != is_vis) {
          for (std::uint64_t mm = mask; mm; mm &= mm - 1) {
            const int k = std::countr_zero(mm);
            std::uint8_t& c = fan.count[static_cast<std::size_t>(k)][idx];
            SeeResult* r = result_of[static_cast<std::size_t>(fan.members[static_cast<std::size_t>(k)])];
            const bool shown = ViewTest{grid,  fan.eye, fan.R_MW[static_cast<std::size_t>(k)], half_h, half_v, tan_h,
                                        tan_v, max_d}(idx);
            if (is_vis) {
              if (c == 0 && shown) {
                r->visible.set(idx);
                r->occluded.reset(idx);
              }
              c = static_cast<std::uint8_t>(c + (c != 255));
              auto& d = fan.dirty[static_cast<std::size_t>(k)];
              if (d.first >= d.second) d = {idx, idx + 1};
              d.first = std::min(d.first, idx);
              d.second = std::max(d.second, idx + 1);
            } else {
              if (c == 255) {
                saturated = true;
                return false;
              }
              if (--c == 0 && shown) {
                r->visible.reset(idx);
                r->occluded.set(idx);
              }
            }
          }
        }
        if (o != WorkspaceGrid::kFree) {
          if (!hit_yet) vis_steps = steps;
          hit_yet = true;
          ro.add(o, static_cast<float>(t));
        }
        return true;
      });
      if (saturated) return false;
      const std::uint32_t new_vis = hit_yet ? vis_steps : steps;
      if (new_vis != old_vis || !(ro == fan.rec[ri])) touched_members |= mask;
      fan.vis_steps[ri] = new_vis;
      fan.rec[ri] = ro;
    }
    for (std::uint64_t mm = touched_members; mm; mm &= mm - 1) {
      const std::size_t k = static_cast<std::size_t>(std::countr_zero(mm));
      finishSeeMember(ctx, fan, k, *result_of[static_cast<std::size_t>(fan.members[k])], sc);
      changed.push_back(fan.members[k]);
    }
  }
  return true;
}

}  // namespace manava::perspective::detail
