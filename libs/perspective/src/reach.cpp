// Places and objects a hand reaches (thesis §4.3.3, §4.3.4): cells within arm length of the
// shoulder, inside the shoulder's yaw window, with a free straight line. The optimised path uses a
// precomputed stencil (a ray tree of cell offsets) shifted to the shoulder cell; the reference
// marches one segment per cell.
#include <algorithm>
#include <cmath>

#include "engine_internal.h"

namespace manava::perspective::detail {

double baseYaw(const Pose& X_WB) { return std::atan2(X_WB.linear()(1, 0), X_WB.linear()(0, 0)); }

ReachWindow windowFor(const PerspectiveParams& p, const world::Agent& a) {
  const std::string key = a.isHuman() ? "human" : a.model->name;
  const auto it = p.reach_windows.find(key);
  return it != p.reach_windows.end() ? it->second : p.default_window;
}

namespace {
bool inWindow(const Vec3& v, double base_yaw, const ReachWindow& w, bool right) {
  if (std::hypot(v.x(), v.y()) < 1e-9) return true;
  const double phi = wrapAngle(std::atan2(v.y(), v.x()) - base_yaw);
  return right ? (phi >= -w.back_rad - 1e-9 && phi <= w.front_rad + 1e-9)
               : (phi >= -w.front_rad - 1e-9 && phi <= w.back_rad + 1e-9);
}
}  // namespace

ReachStencil buildStencil(double radius, double cell, double base_yaw, const ReachWindow& w, bool right) {
  ReachStencil s;
  s.radius = radius;
  s.yaw = base_yaw;
  s.half = static_cast<int>(std::ceil(radius / cell));
  const int side = 2 * s.half + 1;
  struct Cand {
    int dx, dy, dz;
    double d;
  };
  std::vector<Cand> cands;
  for (int dz = -s.half; dz <= s.half; ++dz)
    for (int dy = -s.half; dy <= s.half; ++dy)
      for (int dx = -s.half; dx <= s.half; ++dx) {
        const Vec3 v = cell * Vec3(dx, dy, dz);
        const double d = v.norm();
        if (d > radius + 1e-9) continue;
        if (!inWindow(v, base_yaw, w, right)) continue;
        cands.push_back({dx, dy, dz, d});
      }
  std::stable_sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.d < b.d; });
  s.lut.assign(static_cast<std::size_t>(side) * side * side, -1);
  const auto key = [&](int dx, int dy, int dz) {
    return static_cast<std::size_t>((dx + s.half) + side * ((dy + s.half) + side * (dz + s.half)));
  };
  for (std::size_t i = 0; i < cands.size(); ++i) s.lut[key(cands[i].dx, cands[i].dy, cands[i].dz)] = static_cast<int>(i);
  s.entries.resize(cands.size());
  for (std::size_t i = 0; i < cands.size(); ++i) {
    const Cand& c = cands[i];
    StencilEntry& e = s.entries[i];
    e.dx = c.dx;
    e.dy = c.dy;
    e.dz = c.dz;
    e.dist = static_cast<float>(c.d);
    e.parent = -1;
    if (i == 0) continue;
    // Walk the centre-to-centre line in small steps; the parent is the last distinct earlier
    // cell on it that belongs to the stencil and is closer (so it is processed first).
    const Vec3 to(c.dx, c.dy, c.dz);
    const int n = 4 * (std::abs(c.dx) + std::abs(c.dy) + std::abs(c.dz)) + 4;
    int best = 0;
    for (int k = n - 1; k >= 0; --k) {
      const Vec3 p = to * (double(k) / n);
      const int px = static_cast<int>(std::lround(p.x())), py = static_cast<int>(std::lround(p.y())),
                pz = static_cast<int>(std::lround(p.z()));
      if (px == c.dx && py == c.dy && pz == c.dz) continue;
      const int j = s.lookup(px, py, pz);
      if (j >= 0 && static_cast<std::size_t>(j) < i) {
        best = j;
        break;
      }
    }
    e.parent = best;
  }
  return s;
}

bool segmentFree(const WorkspaceGrid& grid, const Vec3& p, std::size_t target, std::int32_t self,
                 std::int32_t target_owner) {
  const Vec3 v = grid.center(target) - p;
  const double d = v.norm();
  if (d < 1e-9) return true;
  bool free = true;
  const auto& owners = grid.owners();
  marchSegment(grid, p, v / d, d, [&](std::size_t idx, double) {
    if (idx == target) return false;
    const std::int32_t o = owners[idx];
    if (o != WorkspaceGrid::kFree && o != self && o != target_owner) {
      free = false;
      return false;
    }
    return true;
  });
  return free;
}

void computeReach(const WorkspaceGrid& grid, const world::Scene& scene, AgentId agent, const VirtualState& s,
                  const std::vector<ReachStencil>& stencils, bool naive, ReachResult& out,
                  std::vector<std::int32_t>& blocker) {
  const world::Agent& a = scene.agent(agent);
  const std::int32_t self = static_cast<std::int32_t>(a.entity.value());
  const std::size_t n = grid.cellCount(), ne = scene.entities().size();
  const std::size_t arms = a.model->semantics.arms.size();
  const auto& owners = grid.owners();
  const auto dims = grid.dims();
  out.reachable.assign(arms, Bitset(n));
  out.obstructed.assign(arms, Bitset(n));
  out.objects.assign(arms, std::vector<ObjectReach>(ne));
  const auto occOwner = [&](std::size_t idx) {
    const std::int32_t o = owners[idx];
    return o == self ? WorkspaceGrid::kFree : o;
  };
  // Per object: nearest distance of each obstructor (filled for cells that end up obstructed).
  std::vector<float> obst(ne * ne);
  for (std::size_t h = 0; h < arms; ++h) {
    const ReachStencil& st = stencils[h];
    auto& reach_w = out.reachable[h].words();
    auto& obst_w = out.obstructed[h].words();
    std::fill(obst.begin(), obst.end(), std::numeric_limits<float>::infinity());
    for (const std::vector<Vec3>& p_WS : s.p_WS_steps) {
      const Vec3& sh = p_WS[h];
      if (naive) {
        const double r2 = st.radius * st.radius;
        const bool right = a.model->semantics.arms[h].side == "right";
        (void)right;
        for (std::size_t c = 0; c < n; ++c) {
          const Vec3 v = grid.center(c) - sh;
          if (v.squaredNorm() > r2) continue;
          // Window test through the stencil's own rule (same base yaw and side).
          std::array<int, 3> ijk;
          if (!grid.cellOf(sh, ijk)) continue;
          const auto cc = grid.coords(c);
          if (st.lookup(cc[0] - ijk[0], cc[1] - ijk[1], cc[2] - ijk[2]) < 0) continue;
          const std::int32_t own = occOwner(c);
          if (segmentFree(grid, sh, c, self, own))
            reach_w[c >> 6] |= Bitset::Word{1} << (c & 63);
          else
            obst_w[c >> 6] |= Bitset::Word{1} << (c & 63);
        }
        continue;
      }
      std::array<int, 3> o;
      if (!grid.cellOf(sh, o)) continue;
      blocker.resize(st.entries.size());
      for (std::size_t i = 0; i < st.entries.size(); ++i) {
        const StencilEntry& e = st.entries[i];
        const int x = o[0] + e.dx, y = o[1] + e.dy, z = o[2] + e.dz;
        const bool in = x >= 0 && y >= 0 && z >= 0 && x < dims[0] && y < dims[1] && z < dims[2];
        std::int32_t b = WorkspaceGrid::kFree;
        if (e.parent >= 0) {
          const std::size_t p = static_cast<std::size_t>(e.parent);
          b = blocker[p];
          if (b == WorkspaceGrid::kFree) {
            const StencilEntry& pe = st.entries[p];
            const int px = o[0] + pe.dx, py = o[1] + pe.dy, pz = o[2] + pe.dz;
            if (px >= 0 && py >= 0 && pz >= 0 && px < dims[0] && py < dims[1] && pz < dims[2]) {
              const std::int32_t po = occOwner(grid.index(px, py, pz));
              // A cell of the same object as this one does not block it (ambiguity §7.6); the
              // chain keeps the first foreign blocker.
              b = po;
            }
          }
        }
        blocker[i] = b;
        if (!in) continue;
        const std::size_t c = grid.index(x, y, z);
        const std::int32_t own = occOwner(c);
        if (b == WorkspaceGrid::kFree || (own != WorkspaceGrid::kFree && b == own)) {
          reach_w[c >> 6] |= Bitset::Word{1} << (c & 63);
        } else {
          obst_w[c >> 6] |= Bitset::Word{1} << (c & 63);
          if (own != WorkspaceGrid::kFree) {
            // Obstructors of this object cell: every foreign owner on its chain, nearest first.
            for (int q = e.parent; q >= 0; q = st.entries[static_cast<std::size_t>(q)].parent) {
              const StencilEntry& qe = st.entries[static_cast<std::size_t>(q)];
              const int qx = o[0] + qe.dx, qy = o[1] + qe.dy, qz = o[2] + qe.dz;
              if (qx < 0 || qy < 0 || qz < 0 || qx >= dims[0] || qy >= dims[1] || qz >= dims[2]) continue;
              const std::int32_t qo = occOwner(grid.index(qx, qy, qz));
              if (qo == WorkspaceGrid::kFree || qo == own) continue;
              float& slot = obst[static_cast<std::size_t>(own) * ne + static_cast<std::size_t>(qo)];
              slot = std::min(slot, qe.dist);
            }
          }
        }
      }
    }
    out.obstructed[h].subtract(out.reachable[h]);
    for (std::size_t e = 0; e < ne; ++e) {
      ObjectReach& r = out.objects[h][e];
      const Bitset& cells = grid.cellsOf(EntityId(static_cast<std::uint32_t>(e)));
      r.reachable_cells = static_cast<int>(cells.countAnd(out.reachable[h]));
      const bool obstructed = cells.countAnd(out.obstructed[h]) > 0;
      r.status = r.reachable_cells > 0 ? ReachStatus::kReachable : obstructed ? ReachStatus::kObstructed : ReachStatus::kUnreachable;
      if (r.status != ReachStatus::kObstructed) continue;
      std::vector<std::pair<float, std::uint32_t>> list;
      for (std::size_t j = 0; j < ne; ++j)
        if (obst[e * ne + j] < std::numeric_limits<float>::infinity()) list.emplace_back(obst[e * ne + j], static_cast<std::uint32_t>(j));
      std::sort(list.begin(), list.end());
      for (const auto& [d, j] : list) r.obstructors.push_back(EntityId(j));
    }
  }
}

}  // namespace manava::perspective::detail
