#include "manava/navigation/structure.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <unordered_map>

namespace manava::navigation {

const char* toString(IblKind k) {
  switch (k) {
    case IblKind::kWide: return "wide";
    case IblKind::kNarrow: return "narrow";
    case IblKind::kDoor: return "door";
    case IblKind::kCorridor: return "corridor";
  }
  return "?";
}

double Structure::clearance(const OccupancyGrid& grid, const Vec2& p_M) const {
  const Cell c = grid.cellAt(p_M);
  if (!grid.inside(c)) return 0.0;
  return field.dist_m[static_cast<std::size_t>(grid.index(c))];
}

namespace {

constexpr int kDx8[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy8[8] = {0, 0, 1, -1, 1, -1, 1, -1};

std::int64_t sqDist(int a, int b, int w) {
  const std::int64_t dx = a % w - b % w;
  const std::int64_t dy = a / w - b / w;
  return dx * dx + dy * dy;
}

constexpr std::int32_t kNoRow = -1;

/// Column pass of the exact EDT for columns [x0, x1]: per cell, the row of the nearest blocked
/// cell in its own column (the lower one on a tie), kNoRow when the column has none. A downward
/// and an upward sweep, both in row-major order (cache friendly), O(height x columns).
void columnPass(const OccupancyGrid& g, int x0, int x1, std::vector<std::int32_t>& col_row) {
  const int w = g.width(), h = g.height();
  for (int y = 0; y < h; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      col_row[i] = g.at(static_cast<int>(i)) != CellState::kFree
                       ? y
                       : (y > 0 ? col_row[i - static_cast<std::size_t>(w)] : kNoRow);
    }
  }
  std::vector<std::int32_t> next(static_cast<std::size_t>(x1 - x0 + 1), kNoRow);
  for (int y = h - 1; y >= 0; --y) {
    for (int x = x0; x <= x1; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x);
      std::int32_t& nb = next[static_cast<std::size_t>(x - x0)];
      if (g.at(static_cast<int>(i)) != CellState::kFree) nb = y;
      std::int32_t& r = col_row[i];
      if (nb != kNoRow && (r == kNoRow || nb - y < y - r)) r = nb;
    }
  }
}

/// Scratch of the row pass (the lower envelope of one row's parabolas).
struct RowScratch {
  std::vector<std::int64_t> f;  ///< vertical squared distance per column (cells²)
  std::vector<int> v;           ///< columns of the envelope's parabolas
  std::vector<double> z;        ///< boundaries between them
};

/// Row pass of the exact EDT (Felzenszwalb & Huttenlocher 2012): the lower envelope of the
/// parabolas (x - q)² + f(q) over the columns q that have a blocked cell, then each cell's
/// minimum with its argmin (the site). O(width). Returns the number of cells whose site changed.
int rowPass(int y, DistanceField& fd, RowScratch& sc, CellWindow* changed) {
  const int w = fd.width;
  const auto row = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
  sc.f.resize(static_cast<std::size_t>(w));
  sc.v.resize(static_cast<std::size_t>(w));
  sc.z.resize(static_cast<std::size_t>(w) + 1);
  int k = -1;
  for (int q = 0; q < w; ++q) {
    const std::int32_t r = fd.column_row[row + static_cast<std::size_t>(q)];
    if (r == kNoRow) continue;
    const std::int64_t fq = static_cast<std::int64_t>(r - y) * (r - y);
    sc.f[static_cast<std::size_t>(q)] = fq;
    double s = 0.0;
    while (k >= 0) {
      const int p = sc.v[static_cast<std::size_t>(k)];
      const std::int64_t num = (fq + static_cast<std::int64_t>(q) * q) -
                               (sc.f[static_cast<std::size_t>(p)] + static_cast<std::int64_t>(p) * p);
      s = static_cast<double>(num) / (2.0 * (q - p));
      if (s > sc.z[static_cast<std::size_t>(k)]) break;
      --k;
    }
    ++k;
    sc.v[static_cast<std::size_t>(k)] = q;
    sc.z[static_cast<std::size_t>(k)] = k == 0 ? -1e300 : s;
    sc.z[static_cast<std::size_t>(k) + 1] = 1e300;
  }
  int n_changed = 0;
  auto store = [&](int x, std::int32_t site, float d) {
    const std::size_t i = row + static_cast<std::size_t>(x);
    if (fd.site[i] == site && fd.dist_m[i] == d) return;
    fd.site[i] = site;
    fd.dist_m[i] = d;
    ++n_changed;
    if (changed) {
      changed->lo = {std::min(changed->lo.x, x), std::min(changed->lo.y, y)};
      changed->hi = {std::max(changed->hi.x, x), std::max(changed->hi.y, y)};
    }
  };
  if (k < 0) {  // no blocked cell in any column
    for (int x = 0; x < w; ++x) store(x, -1, std::numeric_limits<float>::infinity());
    return n_changed;
  }
  int j = 0;
  for (int x = 0; x < w; ++x) {
    while (sc.z[static_cast<std::size_t>(j) + 1] < x) ++j;
    const int q = sc.v[static_cast<std::size_t>(j)];
    const std::int64_t d2 = static_cast<std::int64_t>(x - q) * (x - q) + sc.f[static_cast<std::size_t>(q)];
    const std::int32_t r = fd.column_row[row + static_cast<std::size_t>(q)];
    store(x, r * w + q, static_cast<float>(std::sqrt(static_cast<double>(d2)) * fd.resolution));
  }
  return n_changed;
}

Vec2 cellCentre(const OccupancyGrid& g, int idx) { return g.centre(g.cellOf(idx)); }

double angleBetween(const Vec2& a, const Vec2& b) {
  const double na = a.norm();
  const double nb = b.norm();
  if (na < 1e-12 || nb < 1e-12) return 0.0;
  return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0, 1.0));
}

/// Voronoi test (spec §2.2 step 2) and IC test (step 3) for one free cell. Returns the partner
/// site of the best opposite pair in `partner` (for ICs).
struct CellTest {
  bool voronoi = false;
  bool interesting = false;
  int partner = -1;
};

CellTest testCell(const OccupancyGrid& g, const DistanceField& f, int idx, const StructureParams& p) {
  CellTest out;
  const int site = f.site[static_cast<std::size_t>(idx)];
  if (site < 0 || g.at(idx) != CellState::kFree) return out;
  const Cell c = g.cellOf(idx);
  const Vec2 pc = g.centre(c);
  const Vec2 a = cellCentre(g, site) - pc;
  const double min_sep = deg2rad(p.voronoi_min_angle_deg);
  const double ic_tol = deg2rad(p.ic_angle_tolerance_deg);
  double best = 0.0;
  for (int k = 0; k < 8; ++k) {
    const Cell n{c.x + kDx8[k], c.y + kDy8[k]};
    if (!g.inside(n) || g.at(n) != CellState::kFree) continue;
    const int ns = f.site[static_cast<std::size_t>(g.index(n))];
    if (ns < 0 || ns == site || sqDist(ns, site, g.width()) <= 4) continue;  // same obstacle patch
    const Vec2 b = cellCentre(g, ns) - pc;
    // Equidistance within one cell: the neighbour's site is (almost) as near to c as c's own.
    if (b.norm() - a.norm() > 1.5 * g.resolution()) continue;
    const double ang = angleBetween(a, b);
    if (ang > min_sep) {
      out.voronoi = true;
      if (ang > best) {
        best = ang;
        out.partner = ns;
      }
    }
  }
  out.interesting = out.voronoi && best >= kPi - ic_tol;
  return out;
}

bool segmentsIntersect(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto cross = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cross(b - a, c - a);
  const double d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c);
  const double d4 = cross(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

/// Convex corner test: a wall end or outer corner has few blocked cells around it.
bool convexCorner(const OccupancyGrid& g, const Vec2& p_M, double half_m) {
  const int k = std::max(2, static_cast<int>(std::lround(half_m / g.resolution())));
  const Cell c = g.cellAt(p_M);
  int blocked = 0;
  int total = 0;
  for (int dy = -k; dy <= k; ++dy) {
    for (int dx = -k; dx <= k; ++dx) {
      ++total;
      if (g.blocked({c.x + dx, c.y + dy})) ++blocked;
    }
  }
  return blocked < 0.4 * total;  // a straight wall fills about half the window, a corner about a quarter
}

/// Spatial hash of accepted IBL midpoints for thinning.
struct MidHash {
  double cell;
  std::unordered_map<std::int64_t, std::vector<int>> buckets;
  std::int64_t key(int ix, int iy) const {
    return (static_cast<std::int64_t>(ix) << 32) ^ static_cast<std::uint32_t>(iy);
  }
  void add(const Vec2& p, int id) { buckets[key(ix(p.x()), ix(p.y()))].push_back(id); }
  int ix(double v) const { return static_cast<int>(std::floor(v / cell)); }
  template <class F>
  void near(const Vec2& p, F&& f) const {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        auto it = buckets.find(key(ix(p.x()) + dx, ix(p.y()) + dy));
        if (it == buckets.end()) continue;
        for (int id : it->second) f(id);
      }
    }
  }
};

/// Candidate IBLs from the ICs inside `win`, trimmed to obstacle surfaces.
std::vector<Ibl> candidates(const OccupancyGrid& g, const Structure& s, CellWindow win) {
  std::vector<Ibl> out;
  for (int y = win.lo.y; y <= win.hi.y; ++y) {
    for (int x = win.lo.x; x <= win.hi.x; ++x) {
      const int idx = g.index({x, y});
      if (!s.interesting[static_cast<std::size_t>(idx)]) continue;
      const CellTest t = testCell(g, s.field, idx, s.params);
      if (t.partner < 0) continue;
      Vec2 a = cellCentre(g, s.field.site[static_cast<std::size_t>(idx)]);
      Vec2 b = cellCentre(g, t.partner);
      const Vec2 u = (b - a).normalized();
      a += 0.5 * g.resolution() * u;  // from obstacle cell centres to their surfaces
      b -= 0.5 * g.resolution() * u;
      Ibl ibl;
      ibl.p1_M = a;
      ibl.p2_M = b;
      ibl.mid_M = 0.5 * (a + b);
      ibl.length_m = (b - a).norm();
      out.push_back(ibl);
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const Ibl& l, const Ibl& r) { return l.length_m < r.length_m; });
  return out;
}

/// Greedy thinning, narrowest first (local minima of clearance survive), no crossing lines.
void thinInto(std::vector<Ibl>& kept, std::vector<Ibl> cands, const StructureParams& p) {
  MidHash hash{std::max(p.ibl_spacing_m, 0.5), {}};
  double max_len = 0.0;
  for (const Ibl& k : kept) max_len = std::max(max_len, k.length_m);
  for (std::size_t i = 0; i < kept.size(); ++i) hash.add(kept[i].mid_M, static_cast<int>(i));
  for (Ibl& c : cands) {
    bool ok = true;
    hash.near(c.mid_M, [&](int id) {
      if ((kept[static_cast<std::size_t>(id)].mid_M - c.mid_M).norm() < p.ibl_spacing_m) ok = false;
    });
    if (!ok) continue;
    // Crossing test against IBLs whose midpoints could be within reach of this segment.
    for (const Ibl& k : kept) {
      if ((k.mid_M - c.mid_M).norm() > 0.5 * (k.length_m + c.length_m)) continue;
      if (segmentsIntersect(k.p1_M, k.p2_M, c.p1_M, c.p2_M)) {
        ok = false;
        break;
      }
    }
    if (!ok) continue;
    hash.add(c.mid_M, static_cast<int>(kept.size()));
    kept.push_back(c);
    max_len = std::max(max_len, c.length_m);
  }
}

/// 4-connected (supercover) raster of a segment, so that no 8-connected path crosses it unseen.
template <class F>
void rasterize(const OccupancyGrid& g, const Vec2& a_M, const Vec2& b_M, F&& f) {
  const Vec2 a = (a_M - g.origin()) / g.resolution();
  const Vec2 b = (b_M - g.origin()) / g.resolution();
  int x = static_cast<int>(std::floor(a.x()));
  int y = static_cast<int>(std::floor(a.y()));
  const int xe = static_cast<int>(std::floor(b.x()));
  const int ye = static_cast<int>(std::floor(b.y()));
  const Vec2 d = b - a;
  const int sx = d.x() > 0 ? 1 : -1;
  const int sy = d.y() > 0 ? 1 : -1;
  const double tdx = std::abs(d.x()) > 1e-12 ? 1.0 / std::abs(d.x()) : 1e30;
  const double tdy = std::abs(d.y()) > 1e-12 ? 1.0 / std::abs(d.y()) : 1e30;
  double tx = std::abs(d.x()) > 1e-12 ? ((sx > 0 ? (x + 1 - a.x()) : (a.x() - x)) * tdx) : 1e30;
  double ty = std::abs(d.y()) > 1e-12 ? ((sy > 0 ? (y + 1 - a.y()) : (a.y() - y)) * tdy) : 1e30;
  for (int guard = 0; guard < 100000; ++guard) {
    f(Cell{x, y});
    if (x == xe && y == ye) break;
    if (tx < ty) {
      tx += tdx;
      x += sx;
    } else {
      ty += tdy;
      y += sy;
    }
  }
}

/// Static labels (spec §2.3): wide / narrow / door / corridor.
void labelIbls(const OccupancyGrid& g, Structure& s) {
  const StructureParams& p = s.params;
  auto& ibls = s.ibls;
  const double par = deg2rad(p.corridor_parallel_deg);
  std::vector<int> comp(ibls.size(), -1);
  auto dirOf = [](const Ibl& l) { return (l.p2_M - l.p1_M).normalized(); };
  int ncomp = 0;
  for (std::size_t i = 0; i < ibls.size(); ++i) {
    ibls[i].id = static_cast<int>(i);
    ibls[i].kind = ibls[i].length_m < p.narrow_width_m ? IblKind::kNarrow : IblKind::kWide;
    ibls[i].p1_convex_corner = convexCorner(g, ibls[i].p1_M, p.corner_window_m);
    ibls[i].p2_convex_corner = convexCorner(g, ibls[i].p2_M, p.corner_window_m);
  }
  // Corridor runs: chains of narrow, near-parallel IBLs whose midpoints follow each other.
  for (std::size_t i = 0; i < ibls.size(); ++i) {
    if (ibls[i].kind != IblKind::kNarrow || comp[i] >= 0) continue;
    std::vector<std::size_t> members{i};
    comp[i] = ncomp;
    for (std::size_t head = 0; head < members.size(); ++head) {
      const Ibl& a = ibls[members[head]];
      for (std::size_t j = 0; j < ibls.size(); ++j) {
        if (comp[j] >= 0 || ibls[j].kind != IblKind::kNarrow) continue;
        const Ibl& b = ibls[j];
        if ((a.mid_M - b.mid_M).norm() > 2.5 * p.ibl_spacing_m) continue;
        if (angleBetween(dirOf(a), dirOf(b)) > par && angleBetween(dirOf(a), -dirOf(b)) > par) continue;
        comp[j] = ncomp;
        members.push_back(j);
      }
    }
    // Extent of the run along the corridor axis (perpendicular to the IBLs).
    const Vec2 u = dirOf(ibls[i]);
    const Vec2 axis(-u.y(), u.x());
    double lo = 1e30, hi = -1e30;
    for (auto m : members) {
      const double t = axis.dot(ibls[m].mid_M);
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
    const bool corridor = hi - lo >= p.corridor_min_length_m;
    for (auto m : members) {
      Ibl& l = ibls[m];
      if (corridor) {
        l.kind = IblKind::kCorridor;
        l.component = ncomp;
        continue;
      }
      const Vec2 n(-dirOf(l).y(), dirOf(l).x());
      const double c1 = s.clearance(g, l.mid_M + p.door_probe_m * n);
      const double c2 = s.clearance(g, l.mid_M - p.door_probe_m * n);
      // Space opens up on both sides (clearance well beyond the half-width of the opening).
      const double open = 0.5 * l.length_m + 0.3;
      if (c1 > open && c2 > open && members.size() <= 4) l.kind = IblKind::kDoor;
    }
    ++ncomp;
  }
  s.ibl_at.assign(g.size(), -1);
  for (const Ibl& l : ibls) {
    rasterize(g, l.p1_M, l.p2_M, [&](Cell c) {
      if (g.inside(c) && g.at(c) == CellState::kFree && s.ibl_at[static_cast<std::size_t>(g.index(c))] < 0) {
        s.ibl_at[static_cast<std::size_t>(g.index(c))] = l.id;
      }
    });
  }
}

void classifyCells(const OccupancyGrid& g, Structure& s, CellWindow win) {
  for (int y = win.lo.y; y <= win.hi.y; ++y) {
    for (int x = win.lo.x; x <= win.hi.x; ++x) {
      const int idx = g.index({x, y});
      const CellTest t = testCell(g, s.field, idx, s.params);
      s.voronoi[static_cast<std::size_t>(idx)] = t.voronoi;
      s.interesting[static_cast<std::size_t>(idx)] = t.interesting;
    }
  }
}

}  // namespace

DistanceField computeDistanceField(const OccupancyGrid& g) {
  DistanceField f;
  f.width = g.width();
  f.height = g.height();
  f.resolution = g.resolution();
  const std::size_t n = g.size();
  f.dist_m.assign(n, -1.0f);  // every cell is written by its row pass
  f.site.assign(n, -2);
  f.column_row.resize(n);
  columnPass(g, 0, g.width() - 1, f.column_row);
  RowScratch sc;
  for (int y = 0; y < g.height(); ++y) rowPass(y, f, sc, nullptr);
  return f;
}

namespace {
std::uint64_t nextRevision() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}

/// Largest clearance per coarse block, for the blocks that overlap `win` (fine cells).
void updateCoarse(const OccupancyGrid& g, Structure& s, CellWindow win) {
  CoarseLevel& c = s.coarse;
  const int b = c.block;
  const int w = g.width();
  for (int by = win.lo.y / b; by <= win.hi.y / b; ++by) {
    for (int bx = win.lo.x / b; bx <= win.hi.x / b; ++bx) {
      float m = 0.0f;
      for (int y = by * b; y < std::min(g.height(), (by + 1) * b); ++y) {
        const float* d = s.field.dist_m.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
        for (int x = bx * b; x < std::min(w, (bx + 1) * b); ++x) m = std::max(m, d[x]);
      }
      c.max_clearance_m[static_cast<std::size_t>(by * c.width + bx)] = m;
    }
  }
}

void buildCoarse(const OccupancyGrid& g, Structure& s) {
  CoarseLevel& c = s.coarse;
  c.block = std::max(2, static_cast<int>(std::lround(s.params.coarse_cell_m / g.resolution())));
  c.width = (g.width() + c.block - 1) / c.block;
  c.height = (g.height() + c.block - 1) / c.block;
  c.max_clearance_m.assign(static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height), 0.0f);
  updateCoarse(g, s, {{0, 0}, {g.width() - 1, g.height() - 1}});
}

/// IBL candidates, thinning and labels from the interesting cells of the whole grid: a pure
/// function of (grid, field, interesting), so an incremental update that re-runs it equals a
/// full build.
void extractIbls(const OccupancyGrid& g, Structure& s) {
  s.ibls.clear();
  const CellWindow all{{0, 0}, {g.width() - 1, g.height() - 1}};
  thinInto(s.ibls, candidates(g, s, all), s.params);
  labelIbls(g, s);
}
}  // namespace

Structure buildStructure(const OccupancyGrid& g, const StructureParams& params) {
  Structure s;
  s.params = params;
  s.revision = nextRevision();
  s.field = computeDistanceField(g);
  s.voronoi.assign(g.size(), 0);
  s.interesting.assign(g.size(), 0);
  const CellWindow all{{0, 0}, {g.width() - 1, g.height() - 1}};
  classifyCells(g, s, all);
  extractIbls(g, s);
  buildCoarse(g, s);
  return s;
}

CellWindow updateStructure(Structure& s, const OccupancyGrid& g, CellWindow edited) {
  CellWindow none{{g.width(), g.height()}, {-1, -1}};
  DistanceField& f = s.field;
  if (f.width != g.width() || f.height != g.height() || f.column_row.size() != g.size()) {
    s = buildStructure(g, s.params);  // not this grid's structure: nothing to update
    return {{0, 0}, {g.width() - 1, g.height() - 1}};
  }
  edited.lo = {std::max(0, edited.lo.x), std::max(0, edited.lo.y)};
  edited.hi = {std::min(g.width() - 1, edited.hi.x), std::min(g.height() - 1, edited.hi.y)};
  if (edited.empty()) return none;
  s.revision = nextRevision();
  // Columns crossing the edit: re-run their column pass; rows whose column data changed are
  // the only rows whose envelope can change.
  const int w = g.width();
  std::vector<std::uint8_t> row_dirty(static_cast<std::size_t>(g.height()), 0);
  const int x0 = edited.lo.x, x1 = edited.hi.x, cols = x1 - x0 + 1;
  std::vector<std::int32_t> before(static_cast<std::size_t>(cols) * static_cast<std::size_t>(g.height()));
  for (int y = 0; y < g.height(); ++y) {
    const auto* row = f.column_row.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    std::copy(row + x0, row + x1 + 1, before.begin() + static_cast<std::ptrdiff_t>(y) * cols);
  }
  columnPass(g, x0, x1, f.column_row);
  for (int y = 0; y < g.height(); ++y) {
    const auto* row = f.column_row.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    row_dirty[static_cast<std::size_t>(y)] =
        !std::equal(row + x0, row + x1 + 1, before.begin() + static_cast<std::ptrdiff_t>(y) * cols);
  }
  CellWindow changed = edited;  // cells whose state changed need reclassification too
  RowScratch sc;
  for (int y = 0; y < g.height(); ++y) {
    if (row_dirty[static_cast<std::size_t>(y)]) rowPass(y, f, sc, &changed);
  }
  // A cell's Voronoi/IC test reads its own and its 8 neighbours' states and sites.
  CellWindow win{{std::max(0, changed.lo.x - 1), std::max(0, changed.lo.y - 1)},
                 {std::min(g.width() - 1, changed.hi.x + 1), std::min(g.height() - 1, changed.hi.y + 1)}};
  classifyCells(g, s, win);
  extractIbls(g, s);
  updateCoarse(g, s, changed);
  return win;
}

CellWindow updateStructureLocal(Structure& s, const OccupancyGrid& g, const std::vector<Cell>& new_blocked) {
  CellWindow win{{g.width(), g.height()}, {-1, -1}};
  for (const Cell& c : new_blocked) {
    if (!g.inside(c)) continue;
    win.lo = {std::min(win.lo.x, c.x), std::min(win.lo.y, c.y)};
    win.hi = {std::max(win.hi.x, c.x), std::max(win.hi.y, c.y)};
  }
  if (win.empty()) return win;
  return updateStructure(s, g, win);
}

}  // namespace manava::navigation
