#include "manava/navigation/cost_field.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <queue>

namespace manava::navigation {

namespace {

constexpr std::int32_t kStraight = 70;  // one cell
constexpr std::int32_t kDiagonal = 99;  // √2 cells to 5e-5
constexpr std::int32_t kUnreached = std::numeric_limits<std::int32_t>::max();
constexpr std::size_t kRing = 128;  // > kDiagonal: Dial's buckets, exact for integer costs
constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};

bool onOuterRing(const OccupancyGrid& g, Cell c) {
  return c.x <= 0 || c.y <= 0 || c.x >= g.width() - 1 || c.y >= g.height() - 1;
}

/// Dial's Dijkstra from `goal` over the open cells of a `w`-wide mask whose outer ring is closed
/// (so no bounds checks): integer moves 70 / 99, no corner cutting. `cost` must be kUnreached on
/// every cell it can reach. Returns the cells settled, or -1 when the deadline passed.
std::int64_t dial(std::uint8_t* m, int w, int goal, std::int32_t* cost, std::int32_t* next,
                  std::vector<std::vector<std::int32_t>>& ring, const Deadline& dl) {
  const int off[8] = {1, -1, w, -w, w + 1, -w + 1, w - 1, -w - 1};
  const int off_x[8] = {0, 0, 0, 0, 1, 1, -1, -1};  // orthogonal corner cells of a diagonal move
  const int off_y[8] = {0, 0, 0, 0, w, -w, w, -w};
  const std::int32_t step[8] = {kStraight, kStraight, kStraight, kStraight, kDiagonal, kDiagonal, kDiagonal, kDiagonal};
  const std::uint8_t saved = m[goal];
  m[goal] = 1;  // the goal cell is exempt from the inflation, as in GridSearch
  for (auto& b : ring) b.clear();
  cost[goal] = 0;
  next[goal] = -1;
  ring[0].push_back(goal);
  std::size_t pending = 1;
  std::int64_t settled = 0;
  bool timed_out = false;
  for (std::int64_t cur = 0; pending > 0 && !timed_out; ++cur) {
    std::vector<std::int32_t>& bucket = ring[static_cast<std::size_t>(cur) & (kRing - 1)];
    for (std::size_t j = 0; j < bucket.size(); ++j) {  // pushes go to other buckets (steps < kRing)
      const int u = bucket[j];
      if (cost[u] != cur) continue;  // stale entry
      if ((++settled & 4095) == 0 && dl.expired()) {
        timed_out = true;
        break;
      }
      for (int k = 0; k < 8; ++k) {
        const int v = u + off[k];
        if (!m[v]) continue;
        if (k >= 4 && (!m[u + off_x[k]] || !m[u + off_y[k]])) continue;  // no corner cutting
        const std::int32_t nc = static_cast<std::int32_t>(cur) + step[k];
        if (nc < cost[v]) {
          cost[v] = nc;
          next[v] = u;
          ring[static_cast<std::size_t>(nc) & (kRing - 1)].push_back(v);
          ++pending;
        }
      }
    }
    pending -= bucket.size();
    bucket.clear();
  }
  m[goal] = saved;
  return timed_out ? -1 : settled;
}

}  // namespace

GoalCostField::GoalCostField(const OccupancyGrid& grid, const Structure& structure)
    : grid_(grid), structure_(structure), ring_(kRing) {}

void GoalCostField::setStaticBlocked(BlockedFn fn) {
  blocked_fn_ = std::move(fn);
  invalidate();
}

void GoalCostField::invalidate() {
  have_mask_ = false;
  goal_idx_ = -1;
  any_dirty_ = false;
}

double GoalCostField::costToGoal(Cell c) const {
  if (goal_idx_ < 0 || !grid_.inside(c)) return std::numeric_limits<double>::infinity();
  const std::int32_t v = cost_[static_cast<std::size_t>(grid_.index(c))];
  if (v != kUnreached) return v * grid_.resolution() / kStraight;
  if (corridor_ && coarse_goal_ >= 0) {  // outside the corridor: the coarse estimate
    const int b = structure_.coarse.block;
    const int pc = (c.y / b + 1) * (structure_.coarse.width + 2) + c.x / b + 1;
    const std::int32_t cv = coarse_cost_[static_cast<std::size_t>(pc)];
    if (cv != kUnreached) return cv * b * grid_.resolution() / kStraight;
  }
  return std::numeric_limits<double>::infinity();
}

bool GoalCostField::refreshMask(double inflation_m) {
  if (have_mask_ && structure_.revision != 0 && revision_ == structure_.revision && inflation_m == inflation_m_) {
    return false;
  }
  const std::size_t n = grid_.size();
  static_blocked_.assign(n, 0);
  if (blocked_fn_) blocked_fn_(grid_, structure_, static_blocked_);
  const bool same_inflation = inflation_m == inflation_m_;
  inflation_m_ = inflation_m;
  revision_ = structure_.revision;
  ++stats_.mask_updates;
  if (useCorridor()) {
    // Coarse-to-fine: no whole-grid mask; any revision change drops the field (no reuse test).
    const CoarseLevel& cl = structure_.coarse;
    coarse_static_blocked_.assign(cl.max_clearance_m.size(), 0);
    const int w = grid_.width();
    const std::uint8_t* all = static_blocked_.data();
    for (const void* p = std::memchr(all, 1, n); p;) {  // memchr: the set is sparse (C.3 lines)
      const auto i = static_cast<std::size_t>(static_cast<const std::uint8_t*>(p) - all);
      coarse_static_blocked_[static_cast<std::size_t>(cl.coarseIndex(
          {static_cast<int>(i % static_cast<std::size_t>(w)), static_cast<int>(i / static_cast<std::size_t>(w))}))] = 1;
      p = i + 1 < n ? std::memchr(all + i + 1, 1, n - i - 1) : nullptr;
    }
    goal_idx_ = -1;
    any_dirty_ = false;
    have_mask_ = true;
    return true;
  }
  const bool comparable = structure_.revision != 0 && have_mask_ && same_inflation && goal_idx_ >= 0 && mask_full_ &&
                          !corridor_ && mask_.size() == n;
  std::vector<std::uint8_t> before;
  if (comparable) before = mask_;
  fullMask();
  if (comparable) {
    if (dirty_.size() != n) dirty_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (before[i] && !mask_[i]) {
        dirty_[i] = 1;
        any_dirty_ = true;
      } else if (!before[i] && mask_[i]) {
        goal_idx_ = -1;  // a cell opened: costs may drop anywhere, the field is void
      }
    }
  } else {
    goal_idx_ = -1;
  }
  have_mask_ = true;
  return true;
}

bool GoalCostField::build(int goal_idx, const Deadline& dl) {
  const std::size_t n = grid_.size();
  goal_idx_ = -1;
  if (!corridor_) {  // a corridor build has cleared its cells already
    cost_.assign(n, kUnreached);
    dirty_.assign(n, 0);
  }
  next_.resize(n);
  any_dirty_ = false;
  const std::int64_t settled = dial(mask_.data(), grid_.width(), goal_idx, cost_.data(), next_.data(), ring_, dl);
  if (settled < 0) return false;
  goal_idx_ = goal_idx;
  settled_ = static_cast<int>(settled);
  ++stats_.builds;
  return true;
}

bool GoalCostField::useCorridor() const {
  return c2f_.enabled && grid_.size() >= c2f_.min_cells && structure_.coarse.block >= 2 &&
         structure_.coarse.max_clearance_m.size() ==
             static_cast<std::size_t>(structure_.coarse.width) * static_cast<std::size_t>(structure_.coarse.height);
}

void GoalCostField::fullMask() {
  const std::size_t n = grid_.size();
  mask_.assign(n, 0);
  const float infl = static_cast<float>(inflation_m_);
  const auto& dist = structure_.field.dist_m;
  const int w = grid_.width(), h = grid_.height();
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      const auto i = static_cast<std::size_t>(y * w + x);
      mask_[i] = grid_.at(static_cast<int>(i)) == CellState::kFree && dist[i] >= infl && !static_blocked_[i];
    }
  }
  mask_full_ = true;
  corridor_blocks_.clear();
}

void GoalCostField::clearCorridor() {
  const std::size_t n = grid_.size();
  if (mask_full_ || mask_.size() != n || cost_.size() != n) {
    mask_.assign(n, 0);
    cost_.assign(n, kUnreached);
    mask_full_ = false;
    corridor_blocks_.clear();
    return;
  }
  const int b = structure_.coarse.block;
  const int w = grid_.width();
  for (const std::int32_t blk : corridor_blocks_) {
    const int bx = blk % structure_.coarse.width, by = blk / structure_.coarse.width;
    for (int y = by * b; y < std::min(grid_.height(), (by + 1) * b); ++y) {
      const auto row = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
      const auto x0 = static_cast<std::size_t>(bx * b), x1 = static_cast<std::size_t>(std::min(w, (bx + 1) * b));
      std::fill(mask_.begin() + static_cast<std::ptrdiff_t>(row + x0),
                mask_.begin() + static_cast<std::ptrdiff_t>(row + x1), 0);
      std::fill(cost_.begin() + static_cast<std::ptrdiff_t>(row + x0),
                cost_.begin() + static_cast<std::ptrdiff_t>(row + x1), kUnreached);
    }
  }
  corridor_blocks_.clear();
}

GoalCostField::CorridorBuild GoalCostField::buildCorridor(int si, int ti, const Deadline& dl) {
  const CoarseLevel& cl = structure_.coarse;
  const int b = cl.block;
  const int cw = cl.width + 2, ch = cl.height + 2;  // padded by a closed ring
  const auto cn = static_cast<std::size_t>(cw) * static_cast<std::size_t>(ch);
  const float infl = static_cast<float>(inflation_m_);
  auto padded = [&](int fine) { return (fine / grid_.width() / b + 1) * cw + (fine % grid_.width()) / b + 1; };
  coarse_mask_.assign(cn, 0);
  for (int by = 0; by < cl.height; ++by) {
    for (int bx = 0; bx < cl.width; ++bx) {
      const auto c = static_cast<std::size_t>(by * cl.width + bx);
      coarse_mask_[static_cast<std::size_t>((by + 1) * cw + bx + 1)] =
          cl.max_clearance_m[c] >= infl && !coarse_static_blocked_[c];
    }
  }
  const int cs = padded(si), ct = padded(ti);
  coarse_mask_[static_cast<std::size_t>(cs)] = 1;
  coarse_mask_[static_cast<std::size_t>(ct)] = 1;
  coarse_cost_.assign(cn, kUnreached);
  coarse_next_.resize(cn);
  coarse_goal_ = -1;
  if (dial(coarse_mask_.data(), cw, ct, coarse_cost_.data(), coarse_next_.data(), ring_, dl) < 0) {
    return CorridorBuild::kTimeout;
  }
  coarse_goal_ = ct;
  if (coarse_cost_[static_cast<std::size_t>(cs)] == kUnreached) return CorridorBuild::kNoCoarsePath;
  // The corridor: coarse cells within corridor_m of the coarse path (a disc around each).
  clearCorridor();
  coarse_in_corridor_.assign(static_cast<std::size_t>(cl.width) * static_cast<std::size_t>(cl.height), 0);
  const int k = static_cast<int>(std::ceil(c2f_.corridor_m / (b * grid_.resolution())));
  for (int u = cs; u >= 0; u = coarse_next_[static_cast<std::size_t>(u)]) {
    const int ux = u % cw - 1, uy = u / cw - 1;
    for (int dy = -k; dy <= k; ++dy) {
      for (int dx = -k; dx <= k; ++dx) {
        const int x = ux + dx, y = uy + dy;
        if (dx * dx + dy * dy > k * k || x < 0 || y < 0 || x >= cl.width || y >= cl.height) continue;
        std::uint8_t& in = coarse_in_corridor_[static_cast<std::size_t>(y * cl.width + x)];
        if (!in) {
          in = 1;
          corridor_blocks_.push_back(y * cl.width + x);
        }
      }
    }
  }
  // Fine traversability inside the corridor only (the grid's outer ring stays closed).
  const auto& dist = structure_.field.dist_m;
  const int w = grid_.width(), h = grid_.height();
  int cells = 0;
  for (const std::int32_t blk : corridor_blocks_) {
    const int bx = blk % cl.width, by = blk / cl.width;
    for (int y = std::max(1, by * b); y < std::min(h - 1, (by + 1) * b); ++y) {
      for (int x = std::max(1, bx * b); x < std::min(w - 1, (bx + 1) * b); ++x) {
        const auto i = static_cast<std::size_t>(y * w + x);
        mask_[i] = grid_.at(static_cast<int>(i)) == CellState::kFree && dist[i] >= infl && !static_blocked_[i];
        ++cells;
      }
    }
  }
  stats_.corridor_cells = cells;
  corridor_ = true;
  if (!build(ti, dl)) return CorridorBuild::kTimeout;
  ++stats_.corridor_builds;
  return CorridorBuild::kBuilt;
}

bool GoalCostField::descend(int from, std::vector<int>& cells) const {
  const int w = grid_.width();
  for (int u = from, guard = 0; u != goal_idx_; ++guard) {
    if (guard > static_cast<int>(grid_.size())) return false;
    const int v = next_[static_cast<std::size_t>(u)];
    if (any_dirty_) {
      if (dirty_[static_cast<std::size_t>(v)]) return false;
      const int dx = v % w - u % w, dy = v / w - u / w;
      if (dx != 0 && dy != 0 &&
          (dirty_[static_cast<std::size_t>(u + dx)] || dirty_[static_cast<std::size_t>(u + dy * w)])) {
        return false;
      }
    }
    cells.push_back(v);
    u = v;
  }
  return true;
}

SearchResult GoalCostField::search(const SearchRequest& req, GridSearch& fallback) {
  if (req.extra_blocked || req.off_voronoi_penalty > 0.0) return fallback.search(req);
  SearchResult out;
  const Cell s = grid_.cellAt(req.start_M);
  const Cell t = grid_.cellAt(req.goal_M);
  out.status = endpointStatus(grid_, s, t);
  if (out.status != SearchStatus::kFound) return out;
  if (onOuterRing(grid_, s) || onOuterRing(grid_, t)) return fallback.search(req);
  refreshMask(req.inflation_m);
  const int ti = grid_.index(t);
  const int si = grid_.index(s);
  const double res = grid_.resolution();
  const double escape2 = req.start_escape_m * req.start_escape_m;
  const std::size_t n = grid_.size();
  if (local_g_.size() != n) {
    local_g_.assign(n, 0);
    local_parent_.assign(n, -1);
    local_stamp_.assign(n, 0);
  }
  bool force_full = false;
  for (int attempt = 0; attempt < 4; ++attempt) {
    bool fresh = false;
    if (goal_idx_ != ti) {
      if (useCorridor() && !force_full) {
        const CorridorBuild r = buildCorridor(si, ti, req.deadline);
        if (r == CorridorBuild::kTimeout) {
          out.status = SearchStatus::kTimeout;
          return out;
        }
        fresh = r == CorridorBuild::kBuilt;
        if (!fresh) {
          ++stats_.corridor_fallbacks;
          force_full = true;
        }
      }
      if (!fresh) {
        if (!mask_full_) fullMask();
        corridor_ = false;
        if (!build(ti, req.deadline)) {
          out.status = SearchStatus::kTimeout;
          return out;
        }
        fresh = true;
      }
      out.expanded = settled_;
    }
    // Start escape: a small Dijkstra over the free cells near the start joins the field where
    // g + cost-to-goal is least (stops once no cheaper join is possible).
    if (++local_gen_ == 0) {
      std::fill(local_stamp_.begin(), local_stamp_.end(), 0);
      local_gen_ = 1;
    }
    auto passable = [&](Cell c) {
      if (!grid_.inside(c)) return false;
      const int i = grid_.index(c);
      if (mask_[static_cast<std::size_t>(i)] || i == ti) return true;
      if (grid_.at(i) != CellState::kFree || static_blocked_[static_cast<std::size_t>(i)]) return false;
      const double dx = (c.x - s.x) * res, dy = (c.y - s.y) * res;
      return dx * dx + dy * dy <= escape2;
    };
    auto inDisc = [&](Cell c) {
      const double dx = (c.x - s.x) * res, dy = (c.y - s.y) * res;
      return dx * dx + dy * dy <= escape2;
    };
    using Item = std::pair<std::int64_t, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    local_stamp_[static_cast<std::size_t>(si)] = local_gen_;
    local_g_[static_cast<std::size_t>(si)] = 0;
    local_parent_[static_cast<std::size_t>(si)] = -1;
    open.push({0, si});
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    int join = -1;
    while (!open.empty()) {
      const auto [g, u] = open.top();
      open.pop();
      if (g >= best) break;
      if (g != local_g_[static_cast<std::size_t>(u)]) continue;
      const std::int32_t cu = cost_[static_cast<std::size_t>(u)];
      if (cu != kUnreached && g + cu < best) {
        best = g + cu;
        join = u;
      }
      const Cell c = grid_.cellOf(u);
      if (!inDisc(c) && u != si) continue;  // outside the escape disc the field takes over
      for (int k = 0; k < 8; ++k) {
        const Cell nc{c.x + kDx[k], c.y + kDy[k]};
        if (!passable(nc)) continue;
        if (k >= 4 && (!passable({c.x + kDx[k], c.y}) || !passable({c.x, c.y + kDy[k]}))) continue;
        const int v = grid_.index(nc);
        const std::int64_t ng = g + (k < 4 ? kStraight : kDiagonal);
        const auto uv = static_cast<std::size_t>(v);
        if (local_stamp_[uv] == local_gen_ && local_g_[uv] <= ng) continue;
        local_stamp_[uv] = local_gen_;
        local_g_[uv] = static_cast<std::int32_t>(ng);
        local_parent_[uv] = u;
        open.push({ng, v});
      }
    }
    if (join < 0) {
      if (corridor_) {  // the corridor holds no path from this start: a fresh corridor, else the full field
        if (fresh) {
          ++stats_.corridor_fallbacks;
          force_full = true;
        }
        goal_idx_ = -1;
        continue;
      }
      out.status = SearchStatus::kNoPath;
      return out;
    }
    std::vector<int> head;
    for (int u = join; u >= 0; u = local_parent_[static_cast<std::size_t>(u)]) head.push_back(u);
    std::reverse(head.begin(), head.end());
    std::vector<int> tail;
    if (!descend(join, tail)) {
      if (fresh) break;  // cannot happen on a fresh field; be safe
      ++stats_.rejected;
      goal_idx_ = -1;  // a newly blocked cell lies on the cached path: rebuild once
      continue;
    }
    if (!fresh) ++stats_.reuses;
    for (int u : head) out.path_M.push_back(grid_.centre(grid_.cellOf(u)));
    for (int u : tail) out.path_M.push_back(grid_.centre(grid_.cellOf(u)));
    if (out.path_M.size() == 1) out.path_M.push_back(out.path_M.front());
    out.path_M.front() = req.start_M;
    out.path_M.back() = req.goal_M;
    out.length_m = polylineLength(out.path_M);
    out.status = SearchStatus::kFound;
    return out;
  }
  return fallback.search(req);
}

}  // namespace manava::navigation
