#include "manava/navigation/cost_field.h"

#include <algorithm>
#include <cmath>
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
  return v == kUnreached ? std::numeric_limits<double>::infinity() : v * grid_.resolution() / kStraight;
}

bool GoalCostField::refreshMask(double inflation_m) {
  if (have_mask_ && structure_.revision != 0 && revision_ == structure_.revision && inflation_m == inflation_m_) {
    return false;
  }
  const std::size_t n = grid_.size();
  static_blocked_.assign(n, 0);
  if (blocked_fn_) blocked_fn_(grid_, structure_, static_blocked_);
  std::vector<std::uint8_t> mask(n, 0);
  const float infl = static_cast<float>(inflation_m);
  const auto& dist = structure_.field.dist_m;
  const int w = grid_.width(), h = grid_.height();
  for (int y = 1; y + 1 < h; ++y) {
    for (int x = 1; x + 1 < w; ++x) {
      const auto i = static_cast<std::size_t>(y * w + x);
      mask[i] = grid_.at(static_cast<int>(i)) == CellState::kFree && dist[i] >= infl && !static_blocked_[i];
    }
  }
  const bool comparable =
      structure_.revision != 0 && have_mask_ && inflation_m == inflation_m_ && goal_idx_ >= 0 && mask_.size() == n;
  if (comparable) {
    if (dirty_.size() != n) dirty_.assign(n, 0);
    for (std::size_t i = 0; i < n; ++i) {
      if (mask_[i] && !mask[i]) {
        dirty_[i] = 1;
        any_dirty_ = true;
      } else if (!mask_[i] && mask[i]) {
        goal_idx_ = -1;  // a cell opened: costs may drop anywhere, the field is void
      }
    }
  } else {
    goal_idx_ = -1;
  }
  mask_ = std::move(mask);
  have_mask_ = true;
  revision_ = structure_.revision;
  inflation_m_ = inflation_m;
  ++stats_.mask_updates;
  return true;
}

bool GoalCostField::build(int goal_idx, const Deadline& dl) {
  const std::size_t n = grid_.size();
  cost_.assign(n, kUnreached);
  next_.resize(n);
  dirty_.assign(n, 0);
  any_dirty_ = false;
  goal_idx_ = -1;
  const int w = grid_.width();
  const int off[8] = {1, -1, w, -w, w + 1, -w + 1, w - 1, -w - 1};
  const int off_x[8] = {0, 0, 0, 0, 1, 1, -1, -1};  // orthogonal corner cells of a diagonal move
  const int off_y[8] = {0, 0, 0, 0, w, -w, w, -w};
  const std::int32_t step[8] = {kStraight, kStraight, kStraight, kStraight, kDiagonal, kDiagonal, kDiagonal, kDiagonal};
  std::uint8_t* m = mask_.data();
  std::int32_t* cost = cost_.data();
  std::int32_t* next = next_.data();
  const std::uint8_t saved = m[goal_idx];
  m[goal_idx] = 1;  // the goal cell is exempt from the inflation, as in GridSearch
  for (auto& b : ring_) b.clear();
  cost[goal_idx] = 0;
  next[goal_idx] = -1;
  ring_[0].push_back(goal_idx);
  std::size_t pending = 1;
  std::int64_t settled = 0;
  bool timed_out = false;
  for (std::int64_t cur = 0; pending > 0 && !timed_out; ++cur) {
    std::vector<std::int32_t>& bucket = ring_[static_cast<std::size_t>(cur) & (kRing - 1)];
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
          ring_[static_cast<std::size_t>(nc) & (kRing - 1)].push_back(v);
          ++pending;
        }
      }
    }
    pending -= bucket.size();
    bucket.clear();
  }
  m[goal_idx] = saved;
  if (timed_out) return false;
  goal_idx_ = goal_idx;
  settled_ = static_cast<int>(settled);
  ++stats_.builds;
  return true;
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
  for (int attempt = 0; attempt < 2; ++attempt) {
    bool fresh = false;
    if (goal_idx_ != ti) {
      if (!build(ti, req.deadline)) {
        out.status = SearchStatus::kTimeout;
        return out;
      }
      fresh = true;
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
