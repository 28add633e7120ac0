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

namespace {
/// std::lround without the libm call: round half away from zero (x - trunc(x) is exact).
inline int roundHalfAway(double x) {
  const double t = std::trunc(x);
  return static_cast<int>(std::abs(x - t) >= 0.5 ? t + std::copysign(1.0, x) : t);
}
}  // namespace

ReachStencil buildStencil(double radius, double cell, double base_yaw, const ReachWindow& w, bool right,
                          const std::array<int, 3>& dims) {
  ReachStencil s;
  s.radius = radius;
  s.yaw = base_yaw;
  s.cell = cell;
  s.back = w.back_rad;
  s.front = w.front_rad;
  s.right = right;
  s.half = static_cast<int>(std::ceil(radius / cell));
  const int side = 2 * s.half + 1;
  struct Cand {
    int dx, dy, dz;
    double d;
  };
  std::vector<Cand> cands;
  const double r_lim = radius + 1e-9;
  for (int dz = -s.half; dz <= s.half; ++dz)
    for (int dy = -s.half; dy <= s.half; ++dy)
      for (int dx = -s.half; dx <= s.half; ++dx) {
        const Vec3 v = cell * Vec3(dx, dy, dz);
        const double d = v.norm();
        if (d > r_lim) continue;
        if (!inWindow(v, base_yaw, w, right)) continue;
        cands.push_back({dx, dy, dz, d});
      }
  std::stable_sort(cands.begin(), cands.end(), [](const Cand& a, const Cand& b) { return a.d < b.d; });
  s.lut.assign(static_cast<std::size_t>(side) * side * side, -1);
  const auto key = [&](int dx, int dy, int dz) {
    return static_cast<std::size_t>((dx + s.half) + side * ((dy + s.half) + side * (dz + s.half)));
  };
  for (std::size_t i = 0; i < cands.size(); ++i)
    s.lut[key(cands[i].dx, cands[i].dy, cands[i].dz)] = static_cast<int>(i);
  s.entries.resize(cands.size());
  s.lin.resize(cands.size());
  const std::ptrdiff_t nx = dims[0], nxy = static_cast<std::ptrdiff_t>(dims[0]) * dims[1];
  for (std::size_t i = 0; i < cands.size(); ++i) {
    const Cand& c = cands[i];
    StencilEntry& e = s.entries[i];
    e.dx = c.dx;
    e.dy = c.dy;
    e.dz = c.dz;
    e.dist = static_cast<float>(c.d);
    e.parent = -1;
    s.lin[i] = c.dx + nx * c.dy + nxy * c.dz;
    if (i == 0) continue;
    // Walk the centre-to-centre line in small steps; the parent is the last distinct earlier
    // cell on it that belongs to the stencil and is closer (so it is processed first).
    const int n = 4 * (std::abs(c.dx) + std::abs(c.dy) + std::abs(c.dz)) + 4;
    int best = 0;
    for (int k = n - 1; k >= 0; --k) {
      const double f = double(k) / n;
      const int px = roundHalfAway(c.dx * f), py = roundHalfAway(c.dy * f), pz = roundHalfAway(c.dz * f);
      if (px == c.dx && py == c.dy && pz == c.dz) continue;
      const int j = s.lookup(px, py, pz);
      if (j >= 0 && static_cast<std::size_t>(j) < i) {
        best = j;
        break;
      }
    }
    e.parent = best;
  }
  // Children lists (CSR): the subtree of an entry is every cell whose line passes through it.
  s.child_start.assign(cands.size() + 1, 0);
  for (std::size_t i = 1; i < cands.size(); ++i) ++s.child_start[static_cast<std::size_t>(s.entries[i].parent) + 1];
  for (std::size_t i = 0; i < cands.size(); ++i) s.child_start[i + 1] += s.child_start[i];
  s.children.resize(cands.size() > 0 ? cands.size() - 1 : 0);
  std::vector<int> fill(s.child_start.begin(), s.child_start.end() - 1);
  for (std::size_t i = 1; i < cands.size(); ++i)
    s.children[static_cast<std::size_t>(fill[static_cast<std::size_t>(s.entries[i].parent)]++)] = static_cast<int>(i);
  return s;
}

void SparseCells::build(const Bitset& b) {
  word.clear();
  mask.clear();
  const auto& w = b.words();
  for (std::size_t k = 0; k < w.size(); ++k)
    if (w[k]) {
      word.push_back(static_cast<std::uint32_t>(k));
      mask.push_back(w[k]);
    }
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

namespace {

constexpr bool kChainObstructors = false;

/// Per-object status and obstructors of one hand from its final bitsets; `obstructorsOf(e, slots)`
/// fills the nearest distance of every obstructor of object e.
template <class Obstructors>
void finishHand(const ReachContext& ctx, std::size_t h, ReachResult& out, const std::vector<EntityId>* only,
                Obstructors&& obstructorsOf) {
  const std::size_t ne = ctx.scene.entities().size();
  std::vector<float> slots(ne);
  for (std::size_t oi = 0, n_obj = only ? only->size() : ne; oi < n_obj; ++oi) {
    const std::size_t e = only ? (*only)[oi].value() : oi;
    ObjectReach& r = out.objects[h][e];
    r = ObjectReach{};
    const SparseCells& cells = ctx.entity_cells[e];
    r.reachable_cells = static_cast<int>(cells.countAnd(out.reachable[h]));
    const bool obstructed = r.reachable_cells == 0 && cells.intersects(out.obstructed[h]);
    r.status = r.reachable_cells > 0 ? ReachStatus::kReachable
               : obstructed          ? ReachStatus::kObstructed
                                     : ReachStatus::kUnreachable;
    // Obstructors come from the exact segments (exactReachObjects); the grid chains only serve
    // callers that ask for them.
    if (r.status != ReachStatus::kObstructed || !kChainObstructors) continue;
    std::fill(slots.begin(), slots.end(), std::numeric_limits<float>::infinity());
    obstructorsOf(e, slots);
    std::vector<std::pair<float, std::uint32_t>> list;
    for (std::size_t j = 0; j < ne; ++j)
      if (slots[j] < std::numeric_limits<float>::infinity()) list.emplace_back(slots[j], static_cast<std::uint32_t>(j));
    std::sort(list.begin(), list.end());
    for (const auto& [d, j] : list) r.obstructors.push_back(EntityId(j));
  }
}

/// Obstructors of the object cell c (owner `own`) on its stencil line from shoulder cell o:
/// every foreign owner on the chain, nearest distance kept.
inline void chainObstructors(const WorkspaceGrid& grid, const ReachStencil& st, const std::array<int, 3>& o, int entry,
                             std::int32_t own, std::int32_t self, std::vector<float>& slots) {
  const auto dims = grid.dims();
  const auto& owners = grid.owners();
  for (int q = st.entries[static_cast<std::size_t>(entry)].parent; q >= 0;
       q = st.entries[static_cast<std::size_t>(q)].parent) {
    const StencilEntry& qe = st.entries[static_cast<std::size_t>(q)];
    const int qx = o[0] + qe.dx, qy = o[1] + qe.dy, qz = o[2] + qe.dz;
    if (qx < 0 || qy < 0 || qz < 0 || qx >= dims[0] || qy >= dims[1] || qz >= dims[2]) continue;
    const std::int32_t qo = owners[grid.index(qx, qy, qz)];
    if (qo == WorkspaceGrid::kFree || qo == self || qo == own) continue;
    float& slot = slots[static_cast<std::size_t>(qo)];
    slot = std::min(slot, qe.dist);
  }
}

}  // namespace

void naiveReach(const WorkspaceGrid& grid, const world::Scene& scene, AgentId agent, const VirtualState& s,
                const std::vector<ReachStencil>& stencils, ReachResult& out) {
  const world::Agent& a = scene.agent(agent);
  const std::int32_t self = static_cast<std::int32_t>(a.entity.value());
  const std::size_t n = grid.cellCount(), ne = scene.entities().size();
  const std::size_t arms = a.model->semantics.arms.size();
  const auto& owners = grid.owners();
  out.reachable.assign(arms, Bitset(n));
  out.obstructed.assign(arms, Bitset(n));
  out.objects.assign(arms, std::vector<ObjectReach>(ne));
  for (std::size_t h = 0; h < arms; ++h) {
    const ReachStencil& st = stencils[h];
    auto& reach_w = out.reachable[h].words();
    auto& obst_w = out.obstructed[h].words();
    for (const std::vector<Vec3>& p_WS : s.p_WS_steps) {
      const Vec3& sh = p_WS[h];
      const double r2 = st.radius * st.radius;
      for (std::size_t c = 0; c < n; ++c) {
        const Vec3 v = grid.center(c) - sh;
        if (v.squaredNorm() > r2) continue;
        std::array<int, 3> ijk;
        if (!grid.cellOf(sh, ijk)) continue;
        const auto cc = grid.coords(c);
        if (st.lookup(cc[0] - ijk[0], cc[1] - ijk[1], cc[2] - ijk[2]) < 0) continue;
        const std::int32_t own = owners[c] == self ? WorkspaceGrid::kFree : owners[c];
        if (segmentFree(grid, sh, c, self, own))
          reach_w[c >> 6] |= Bitset::Word{1} << (c & 63);
        else
          obst_w[c >> 6] |= Bitset::Word{1} << (c & 63);
      }
    }
    out.obstructed[h].subtract(out.reachable[h]);
    for (std::size_t e = 0; e < ne; ++e) {
      ObjectReach& r = out.objects[h][e];
      const Bitset& cells = grid.cellsOf(EntityId(static_cast<std::uint32_t>(e)));
      r.reachable_cells = static_cast<int>(cells.countAnd(out.reachable[h]));
      const bool obstructed = cells.countAnd(out.obstructed[h]) > 0;
      r.status = r.reachable_cells > 0 ? ReachStatus::kReachable
                 : obstructed          ? ReachStatus::kObstructed
                                       : ReachStatus::kUnreachable;
    }
  }
}

void rewalk(const ReachContext& ctx, ReachWalk& w, ReachCache& cache) {
  const WorkspaceGrid& grid = ctx.grid;
  const std::int32_t self = static_cast<std::int32_t>(ctx.scene.agent(ctx.agent).entity.value());
  const ReachStencil& st = ctx.stencils[static_cast<std::size_t>(w.hand)];
  const auto dims = grid.dims();
  const auto& owners = grid.owners();
  const auto& o = w.o;
  const int h = st.half;
  const std::size_t first = grid.index(std::max(0, o[0] - h), std::max(0, o[1] - h), std::max(0, o[2] - h));
  const std::size_t last =
      grid.index(std::min(dims[0] - 1, o[0] + h), std::min(dims[1] - 1, o[1] + h), std::min(dims[2] - 1, o[2] + h));
  w.lo = first >> 6;
  const std::size_t words = (last >> 6) + 1 - w.lo;
  w.reach.assign(words, 0);
  w.obst.assign(words, 0);
  Bitset::Word* rw = w.reach.data();
  Bitset::Word* ow = w.obst.data();
  const std::size_t ne_entries = st.entries.size();
  cache.blk.resize(ne_entries);
  // Per entry, what its children inherit: its blocker, or itself when it has none and is occupied.
  std::int32_t* pass = cache.blk.data();
  const std::ptrdiff_t origin = static_cast<std::ptrdiff_t>(grid.index(o[0], o[1], o[2]));
  const std::ptrdiff_t base_bit = static_cast<std::ptrdiff_t>(w.lo * 64);
  const StencilEntry* E = st.entries.data();
  const std::ptrdiff_t* L = st.lin.data();
  constexpr std::int32_t kFree = WorkspaceGrid::kFree;
  // Whole cube inside the grid: no bounds tests.
  const bool inside =
      o[0] - h >= 0 && o[1] - h >= 0 && o[2] - h >= 0 && o[0] + h < dims[0] && o[1] + h < dims[1] && o[2] + h < dims[2];
  // Owners as bytes when the scene is small (the grid then stays in cache), else as ints. `decode`
  // maps an owner to its blocker value with `free_v` for free and own cells; a cell is reachable
  // when its inherited blocker is free or its own owner (a cell of the same object does not block
  // it): `b == free_v || b == own` (own == free_v implies the first). Bits are set without a branch.
  const auto walk = [&]<bool kInside>(const auto* own_codes, auto decode, std::int32_t free_v) {
    // Everything the loop reads in locals: the bit stores below may alias anything behind a reference.
    const int ox = o[0], oy = o[1], oz = o[2];
    const unsigned nx = static_cast<unsigned>(dims[0]), ny = static_cast<unsigned>(dims[1]),
                   nz = static_cast<unsigned>(dims[2]);
    const StencilEntry* const ent = E;
    const std::ptrdiff_t* const lin = L;
    std::int32_t* const ps = pass;
    Bitset::Word* const rwl = rw;
    Bitset::Word* const owl = ow;
    const std::ptrdiff_t org = origin - base_bit;
    const std::size_t count = ne_entries;
    for (std::size_t i = 0; i < count; ++i) {
      const StencilEntry& e = ent[i];
      const int par = e.parent;
      const std::int32_t b = par >= 0 ? ps[par] : free_v;
      if constexpr (!kInside) {
        if (!(static_cast<unsigned>(ox + e.dx) < nx && static_cast<unsigned>(oy + e.dy) < ny &&
              static_cast<unsigned>(oz + e.dz) < nz)) {
          ps[i] = b;
          continue;
        }
      }
      const std::size_t bit = static_cast<std::size_t>(org + lin[i]);
      const std::int32_t own = decode(own_codes[bit + static_cast<std::size_t>(base_bit)]);
      // Blocker: the first occupied foreign cell on the line from the shoulder (ambiguity §7.6;
      // the chain keeps the first blocker).
      ps[i] = b != free_v ? b : own;
      const Bitset::Word m = Bitset::Word{1} << (bit & 63);
      // Reached: nothing occupied before it on the line (the first occupied cell itself is
      // reached, what lies behind it is not, the same rule as seeing and the exact reference).
      if (b == free_v)
        rwl[bit >> 6] |= m;
      else
        owl[bit >> 6] |= m;
    }
  };
  const auto run = [&](const auto* own_codes, auto decode, std::int32_t free_v) {
    if (inside)
      walk.template operator()<true>(own_codes, decode, free_v);
    else
      walk.template operator()<false>(own_codes, decode, free_v);
  };
  if (!grid.ownerCodes().empty()) {
    // Blockers stay byte codes (0 = free or the agent's own cell) through a table.
    const std::uint8_t self_c = static_cast<std::uint8_t>(self + 1);
    std::array<std::uint8_t, 256> map;
    for (int k = 0; k < 256; ++k) map[static_cast<std::size_t>(k)] = k == self_c ? 0 : static_cast<std::uint8_t>(k);
    const std::uint8_t* mp = map.data();
    run(
        grid.ownerCodes().data(), [mp](std::uint8_t v) { return static_cast<std::int32_t>(mp[v]); }, 0);
  } else {
    run(
        owners.data(), [self](std::int32_t v) { return v == self ? kFree : v; }, kFree);
  }
}

void finishReachHand(const ReachContext& ctx, const ReachCache& cache, const std::vector<int>& walks, std::size_t h,
                     ReachResult& out, const std::vector<EntityId>* only) {
  const WorkspaceGrid& grid = ctx.grid;
  const std::int32_t self = static_cast<std::int32_t>(ctx.scene.agent(ctx.agent).entity.value());
  const ReachStencil& st = ctx.stencils[h];
  finishHand(ctx, h, out, only, [&](std::size_t e, std::vector<float>& slots) {
    const std::int32_t own = static_cast<std::int32_t>(e);
    if (own == self) return;
    // Object cells (owned by e) obstructed in a walk: every foreign owner on their line.
    ctx.grid.cellsOf(EntityId(static_cast<std::uint32_t>(e))).forEach([&](std::size_t c) {
      if (grid.owner(c) != own) return;
      const auto cc = grid.coords(c);
      for (int wi : walks) {
        const ReachWalk& w = cache.walks[static_cast<std::size_t>(wi)];
        if (!w.testObst(c)) continue;
        const int entry = st.lookup(cc[0] - w.o[0], cc[1] - w.o[1], cc[2] - w.o[2]);
        if (entry >= 0) chainObstructors(grid, st, w.o, entry, own, self, slots);
      }
    });
  });
}

void composeReach(const ReachContext& ctx, const ReachCache& cache, const std::vector<std::vector<int>>& walks,
                  ReachResult& out) {
  const std::size_t n = ctx.grid.cellCount(), ne = ctx.scene.entities().size();
  const std::size_t arms = walks.size();
  out.reachable.resize(arms);
  out.obstructed.resize(arms);
  out.objects.resize(arms);
  for (std::size_t h = 0; h < arms; ++h) {
    if (out.reachable[h].size() != n)
      out.reachable[h] = Bitset(n);
    else
      out.reachable[h].clear();
    if (out.obstructed[h].size() != n)
      out.obstructed[h] = Bitset(n);
    else
      out.obstructed[h].clear();
    out.objects[h].resize(ne);
    auto& rw = out.reachable[h].words();
    auto& ow = out.obstructed[h].words();
    for (int wi : walks[h]) {
      const ReachWalk& w = cache.walks[static_cast<std::size_t>(wi)];
      for (std::size_t k = 0; k < w.reach.size(); ++k) {
        rw[w.lo + k] |= w.reach[k];
        ow[w.lo + k] |= w.obst[k];
      }
    }
    out.obstructed[h].subtract(out.reachable[h]);
    finishReachHand(ctx, cache, walks[h], h, out);
  }
}

bool updateReach(const ReachContext& ctx, const std::vector<std::size_t>& touched, const std::vector<EntityId>& moved,
                 ReachCache& cache, std::vector<ReachResult>& results) {
  bool any = false;
  const WorkspaceGrid& grid = ctx.grid;
  const auto dims = grid.dims();
  const auto& owners = grid.owners();
  const std::int32_t self = static_cast<std::int32_t>(ctx.scene.agent(ctx.agent).entity.value());
  constexpr std::int32_t kFree = WorkspaceGrid::kFree;
  std::vector<std::array<int, 3>> tc;
  for (std::size_t c : touched) tc.push_back(grid.coords(c));
  // Per walk: the cells whose class changed.
  std::vector<std::vector<std::size_t>> changed(cache.used);
  std::vector<int> dirty, stack;
  std::vector<std::uint8_t> mark;
  for (std::size_t wi = 0; wi < cache.used; ++wi) {
    ReachWalk& w = cache.walks[wi];
    const ReachStencil& st = ctx.stencils[static_cast<std::size_t>(w.hand)];
    dirty.clear();
    for (const auto& c : tc) {
      const int e = st.lookup(c[0] - w.o[0], c[1] - w.o[1], c[2] - w.o[2]);
      if (e < 0) continue;
      if (mark.size() < st.entries.size()) mark.resize(st.entries.size(), 0);
      // The subtree of e: every cell whose line from the shoulder passes through the changed cell.
      stack.assign(1, e);
      while (!stack.empty()) {
        const int i = stack.back();
        stack.pop_back();
        if (mark[static_cast<std::size_t>(i)]) continue;
        mark[static_cast<std::size_t>(i)] = 1;
        dirty.push_back(i);
        for (int q = st.child_start[static_cast<std::size_t>(i)]; q < st.child_start[static_cast<std::size_t>(i) + 1];
             ++q)
          stack.push_back(st.children[static_cast<std::size_t>(q)]);
      }
    }
    if (dirty.empty()) continue;
    const auto ownAt = [&](int x, int y, int z) {
      if (x < 0 || y < 0 || z < 0 || x >= dims[0] || y >= dims[1] || z >= dims[2]) return kFree;
      const std::int32_t o = owners[grid.index(x, y, z)];
      return o == self ? kFree : o;
    };
    for (int i : dirty) {
      mark[static_cast<std::size_t>(i)] = 0;
      const StencilEntry& e = st.entries[static_cast<std::size_t>(i)];
      const int x = w.o[0] + e.dx, y = w.o[1] + e.dy, z = w.o[2] + e.dz;
      if (x < 0 || y < 0 || z < 0 || x >= dims[0] || y >= dims[1] || z >= dims[2]) continue;
      // Blocker: the occupied foreign cell nearest the shoulder on the line (see rewalk).
      std::int32_t b = kFree;
      for (int q = e.parent; q >= 0; q = st.entries[static_cast<std::size_t>(q)].parent) {
        const StencilEntry& qe = st.entries[static_cast<std::size_t>(q)];
        const std::int32_t qo = ownAt(w.o[0] + qe.dx, w.o[1] + qe.dy, w.o[2] + qe.dz);
        if (qo != kFree) b = qo;
      }
      const bool reach = b == kFree;
      const std::size_t c = grid.index(x, y, z);
      const std::size_t bit = c - w.lo * 64;
      const Bitset::Word m = Bitset::Word{1} << (bit & 63);
      Bitset::Word& rw = w.reach[bit >> 6];
      Bitset::Word& ow = w.obst[bit >> 6];
      const bool was_reach = rw & m;
      if (was_reach == reach && bool(ow & m) == !reach) continue;
      if (reach) {
        rw |= m;
        ow &= ~m;
      } else {
        rw &= ~m;
        ow |= m;
      }
      changed[wi].push_back(c);
    }
  }
  // Reach results: the changed cells of their walks, then every object (the moved entity's cells
  // changed even where no walk did).
  std::vector<std::size_t> cells;
  for (std::size_t k = 0; k < results.size() && k < cache.state_walks.size(); ++k) {
    ReachResult& out = results[k];
    for (std::size_t h = 0; h < cache.state_walks[k].size(); ++h) {
      const std::vector<int>& walks = cache.state_walks[k][h];
      cells.clear();
      for (int wi : walks)
        cells.insert(cells.end(), changed[static_cast<std::size_t>(wi)].begin(),
                     changed[static_cast<std::size_t>(wi)].end());
      for (std::size_t c : cells) {
        bool r = false, o = false;
        for (int wi : walks) {
          const ReachWalk& w = cache.walks[static_cast<std::size_t>(wi)];
          r = r || w.testReach(c);
          o = o || w.testObst(c);
        }
        out.reachable[h].assign(c, r);
        out.obstructed[h].assign(c, o && !r);
      }
      any = any || !cells.empty();
      // Unchanged bits: only the moved entities' own cells changed.
      finishReachHand(ctx, cache, walks, h, out, cells.empty() ? &moved : nullptr);
    }
  }
  return any;
}

void computeReach(const ReachContext& ctx, const VirtualState& s, std::size_t k, ReachCache& cache, ReachResult& out) {
  const std::size_t arms = ctx.stencils.size();
  if (cache.state_walks.size() <= k) cache.state_walks.resize(k + 1);
  auto& per_hand = cache.state_walks[k];
  per_hand.assign(arms, {});
  for (std::size_t h = 0; h < arms; ++h) {
    for (const std::vector<Vec3>& p_WS : s.p_WS_steps) {
      std::array<int, 3> o;
      if (!ctx.grid.cellOf(p_WS[h], o)) continue;
      const std::uint64_t key = (static_cast<std::uint64_t>(h) << 40) | ctx.grid.index(o[0], o[1], o[2]);
      auto [it, fresh] = cache.by_key.try_emplace(key, static_cast<int>(cache.used));
      if (fresh) {
        if (cache.walks.size() <= cache.used) cache.walks.emplace_back();
        ReachWalk& w = cache.walks[cache.used++];
        w.hand = static_cast<int>(h);
        w.o = o;
        rewalk(ctx, w, cache);
      }
      if (std::find(per_hand[h].begin(), per_hand[h].end(), it->second) == per_hand[h].end())
        per_hand[h].push_back(it->second);
    }
  }
  composeReach(ctx, cache, per_hand, out);
}

}  // namespace manava::perspective::detail
