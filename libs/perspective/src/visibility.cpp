// Places and objects an agent sees (thesis §4.3.1, §4.3.2): fans of rays from the eye marched
// through the grid with a 3D DDA; cells up to and including the first occupied one are visible,
// later ones occluded. See-states sharing an eye point share one fan: a ray is marched once and
// written into every state whose field of view contains it.
#include <algorithm>
#include <cmath>
#include <limits>

#include "engine_internal.h"

namespace manava::perspective::detail {

namespace {

constexpr float kInfF = std::numeric_limits<float>::infinity();

inline void setBit(std::vector<Bitset::Word>& w, std::size_t i) { w[i >> 6] |= Bitset::Word{1} << (i & 63); }

/// az, el of a direction expressed in a frame whose +x looks forward, z up.
inline void azEl(const Vec3& d, double& az, double& el) {
  az = std::atan2(d.y(), d.x());
  el = std::atan2(d.z(), std::hypot(d.x(), d.y()));
}

struct RayOwners {
  std::int32_t owner[8];
  float t[8];
  int n = 0;
  void add(std::int32_t o, float tt) {
    for (int k = 0; k < n; ++k)
      if (owner[k] == o) return;
    if (n < 8) {
      owner[n] = o;
      t[n] = tt;
      ++n;
    }
  }
};

void finishObjects(const WorkspaceGrid& grid, std::size_t ne, const int* through, const int* hit, int nrays,
                   const float* occl, SeeResult& r) {
  r.objects.assign(ne, ObjectSee{});
  for (std::size_t e = 0; e < ne; ++e) {
    ObjectSee& o = r.objects[e];
    o.visible_cells = static_cast<int>(grid.cellsOf(EntityId(static_cast<std::uint32_t>(e))).countAnd(r.visible));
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
              const PerspectiveParams& params, SeeResult& r) {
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
  finishObjects(grid, ne, through.data(), hit.data(), 0, nullptr, r);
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

void computeSee(const WorkspaceGrid& grid, const world::Scene& scene, AgentId agent,
                const std::vector<VirtualState>& states, const std::vector<int>& which,
                const PerspectiveParams& params, bool naive, std::vector<SeeResult>& out, SeeScratch& sc) {
  const std::size_t n = grid.cellCount(), ne = scene.entities().size();
  if (naive) {
    for (int w : which) naiveSee(grid, scene, agent, states[static_cast<std::size_t>(w)], params, out[static_cast<std::size_t>(w)]);
    return;
  }
  const std::int32_t self = static_cast<std::int32_t>(scene.agent(agent).entity.value());
  const auto& sem = scene.agent(agent).model->semantics;
  const double half_h = 0.5 * sem.fov_h, half_v = 0.5 * sem.fov_v;
  const double step = params.ray_angle_step > 0 ? params.ray_angle_step : grid.cell() / params.ray_reference_distance;
  const auto& owners = grid.owners();

  for (const std::vector<int>& members : groupByEye(states, which, params.eye_share_distance)) {
    const Vec3 eye = states[static_cast<std::size_t>(members[0])].X_WE.translation();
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

    std::vector<std::vector<Bitset::Word>*> vis(m), occ(m);
    sc.through.assign(m * ne, 0);
    sc.hit.assign(m * ne, 0);
    sc.nrays.assign(m, 0);
    sc.occl.assign(m * ne * ne, kInfF);
    for (std::size_t k = 0; k < m; ++k) {
      SeeResult& r = out[static_cast<std::size_t>(members[k])];
      r.visible = Bitset(n);
      r.occluded = Bitset(n);
      vis[k] = &r.visible.words();
      occ[k] = &r.occluded.words();
    }
    const int n_el = static_cast<int>(std::floor((el_hi - el_lo) / step)) + 1;
    const int n_az = static_cast<int>(std::floor((az_hi - az_lo) / step)) + 1;
    for (int ie = 0; ie < n_el; ++ie) {
      const double el = el_lo + ie * step;
      const double ce = std::cos(el), se = std::sin(el);
      for (int ia = 0; ia < n_az; ++ia) {
        const double az = az_lo + ia * step;
        const Vec3 d_W = R_WG * Vec3(ce * std::cos(az), ce * std::sin(az), se);
        std::uint64_t mask = 0;
        for (std::size_t k = 0; k < m; ++k) {
          const Vec3 d = R_MW[k] * d_W;
          if (d.x() <= 0) continue;
          if (std::abs(std::atan2(d.y(), d.x())) <= half_h && std::abs(std::atan2(d.z(), std::hypot(d.x(), d.y()))) <= half_v)
            mask |= std::uint64_t{1} << k;
        }
        if (!mask) continue;
        RayOwners ro;
        bool hit_yet = false;
        marchSegment(grid, eye, d_W, params.max_view_distance, [&](std::size_t idx, double t) {
          const std::int32_t o = owners[idx];
          if (o == self) return true;
          auto& target = hit_yet ? occ : vis;
          for (std::uint64_t mm = mask; mm; mm &= mm - 1) setBit(*target[static_cast<std::size_t>(std::countr_zero(mm))], idx);
          if (o != WorkspaceGrid::kFree) {
            hit_yet = true;
            ro.add(o, static_cast<float>(t));
          }
          return true;
        });
        for (std::uint64_t mm = mask; mm; mm &= mm - 1) {
          const std::size_t k = static_cast<std::size_t>(std::countr_zero(mm));
          ++sc.nrays[k];
          int* through = &sc.through[k * ne];
          float* occl = &sc.occl[k * ne * ne];
          for (int a = 0; a < ro.n; ++a) {
            const auto e = static_cast<std::size_t>(ro.owner[a]);
            ++through[e];
            if (a == 0) ++sc.hit[k * ne + e];
            for (int b = 0; b < a; ++b) {
              float& slot = occl[e * ne + static_cast<std::size_t>(ro.owner[b])];
              slot = std::min(slot, ro.t[b]);
            }
          }
        }
      }
    }
    for (std::size_t k = 0; k < m; ++k) {
      SeeResult& r = out[static_cast<std::size_t>(members[k])];
      r.occluded.subtract(r.visible);  // visible wins when rays disagree (ambiguity §7.4)
      finishObjects(grid, ne, &sc.through[k * ne], &sc.hit[k * ne], sc.nrays[k], &sc.occl[k * ne * ne], r);
    }
  }
}

}  // namespace manava::perspective::detail
