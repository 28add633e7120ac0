#include "manava/navigation/grid_search.h"

#include <cmath>
#include <queue>

namespace manava::navigation {

const char* toString(SearchStatus s) {
  switch (s) {
    case SearchStatus::kFound: return "found";
    case SearchStatus::kStartBlocked: return "start_blocked";
    case SearchStatus::kGoalBlocked: return "goal_blocked";
    case SearchStatus::kNoPath: return "no_path";
    case SearchStatus::kTimeout: return "timeout";
  }
  return "?";
}

double polylineLength(const std::vector<Vec2>& p) {
  double l = 0.0;
  for (std::size_t i = 1; i < p.size(); ++i) l += (p[i] - p[i - 1]).norm();
  return l;
}

GridSearch::GridSearch(const OccupancyGrid& grid, const Structure& structure) : grid_(grid), structure_(structure) {
  g_.resize(grid.size());
  parent_.resize(grid.size());
  stamp_.assign(grid.size(), 0);
  closed_.assign(grid.size(), 0);
}

SearchStatus endpointStatus(const OccupancyGrid& grid, const Cell& start, const Cell& goal) {
  if (grid.blocked(start)) return SearchStatus::kStartBlocked;
  if (grid.blocked(goal)) return SearchStatus::kGoalBlocked;
  return SearchStatus::kFound;
}

SearchResult GridSearch::search(const SearchRequest& req) {
  SearchResult out;
  const Cell s = grid_.cellAt(req.start_M);
  const Cell t = grid_.cellAt(req.goal_M);
  out.status = endpointStatus(grid_, s, t);
  if (out.status != SearchStatus::kFound) return out;
  if (++generation_ == 0) {  // wrapped: clear the stamps once every 2^32 searches
    std::fill(stamp_.begin(), stamp_.end(), 0);
    generation_ = 1;
  }
  const auto& dist = structure_.field.dist_m;
  const auto& vor = structure_.voronoi;
  const double res = grid_.resolution();
  const float infl = static_cast<float>(req.inflation_m);
  const double escape2 = req.start_escape_m * req.start_escape_m;
  const int w = grid_.width();
  if (base_revision_ != structure_.revision || base_inflation_ != infl || base_.size() != grid_.size() ||
      structure_.revision == 0) {  // revision 0: a hand-made structure, never cached
    base_.resize(grid_.size());
    for (std::size_t i = 0; i < base_.size(); ++i) {
      base_[i] = grid_.at(static_cast<int>(i)) == CellState::kFree && dist[i] >= infl;
    }
    base_revision_ = structure_.revision;
    base_inflation_ = infl;
  }
  const std::uint8_t* base = base_.data();
  const std::uint8_t* extra = req.extra_blocked ? req.extra_blocked->data() : nullptr;
  auto passable = [&](int idx, Cell c) {
    if (extra && extra[idx]) return false;
    if (base[idx]) return true;
    if (grid_.at(idx) != CellState::kFree) return false;
    const double dx = (c.x - s.x) * res, dy = (c.y - s.y) * res;
    return dx * dx + dy * dy <= escape2 || (c.x == t.x && c.y == t.y);
  };
  auto h = [&](Cell c) {
    const double dx = std::abs(c.x - t.x), dy = std::abs(c.y - t.y);
    return res * (std::max(dx, dy) + (std::sqrt(2.0) - 1.0) * std::min(dx, dy));
  };
  using Item = std::pair<float, std::int32_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const int si = grid_.index(s);
  const int ti = grid_.index(t);
  stamp_[static_cast<std::size_t>(si)] = generation_;
  g_[static_cast<std::size_t>(si)] = 0.0f;
  parent_[static_cast<std::size_t>(si)] = -1;
  closed_[static_cast<std::size_t>(si)] = 0;
  open.push({static_cast<float>(h(s)), si});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const double diag = std::sqrt(2.0) * res;
  bool found = false;
  while (!open.empty()) {
    const auto [f, idx] = open.top();
    open.pop();
    const auto ui = static_cast<std::size_t>(idx);
    if (closed_[ui] && stamp_[ui] == generation_) continue;
    closed_[ui] = 1;
    if (idx == ti) {
      found = true;
      break;
    }
    if ((++out.expanded & 1023) == 0 && req.deadline.expired()) {
      out.status = SearchStatus::kTimeout;
      return out;
    }
    const Cell c{idx % w, idx / w};
    const float gc = g_[ui];
    for (int k = 0; k < 8; ++k) {
      const Cell n{c.x + kDx[k], c.y + kDy[k]};
      if (!grid_.inside(n)) continue;
      const int ni = grid_.index(n);
      if (!passable(ni, n)) continue;
      if (k >= 4 && (!passable(grid_.index({c.x + kDx[k], c.y}), {c.x + kDx[k], c.y}) ||
                     !passable(grid_.index({c.x, c.y + kDy[k]}), {c.x, c.y + kDy[k]}))) {
        continue;  // no corner cutting between two blocked cells
      }
      double step = k < 4 ? res : diag;
      if (req.off_voronoi_penalty > 0.0 && !vor[static_cast<std::size_t>(ni)]) step *= 1.0 + req.off_voronoi_penalty;
      const float ng = gc + static_cast<float>(step);
      const auto un = static_cast<std::size_t>(ni);
      if (stamp_[un] != generation_) {
        stamp_[un] = generation_;
        closed_[un] = 0;
      } else if (closed_[un] || ng >= g_[un]) {
        continue;
      }
      g_[un] = ng;
      parent_[un] = idx;
      open.push({ng + static_cast<float>(h(n)), ni});
    }
  }
  if (!found) {
    out.status = SearchStatus::kNoPath;
    return out;
  }
  for (int i = ti; i >= 0; i = parent_[static_cast<std::size_t>(i)])
    out.path_M.push_back(grid_.centre(grid_.cellOf(i)));
  std::reverse(out.path_M.begin(), out.path_M.end());
  out.path_M.front() = req.start_M;
  out.path_M.back() = req.goal_M;
  out.length_m = polylineLength(out.path_M);
  out.status = SearchStatus::kFound;
  return out;
}

bool GridSearch::lineFree(const Vec2& a, const Vec2& b, double clearance_m,
                          const std::vector<std::uint8_t>* extra) const {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * grid_.resolution()))));
  const auto& dist = structure_.field.dist_m;
  for (int i = 0; i <= n; ++i) {
    const Vec2 p = a + (b - a) * (static_cast<double>(i) / n);
    const Cell c = grid_.cellAt(p);
    if (grid_.blocked(c)) return false;
    const auto idx = static_cast<std::size_t>(grid_.index(c));
    if (dist[idx] < clearance_m) return false;
    if (extra && (*extra)[idx]) return false;
  }
  return true;
}

std::vector<Vec2> GridSearch::shortcut(const std::vector<Vec2>& p, double clearance_m,
                                       const std::vector<std::uint8_t>* extra) const {
  if (p.size() <= 2) return p;
  std::vector<Vec2> out{p.front()};
  constexpr std::size_t kStride = 8;  // coarse steps first: grid paths have long visible runs
  std::size_t i = 0;
  while (i + 1 < p.size()) {
    std::size_t k = i + 1;
    while (k + kStride < p.size() && lineFree(p[i], p[k + kStride], clearance_m, extra)) k += kStride;
    while (k + 1 < p.size() && lineFree(p[i], p[k + 1], clearance_m, extra)) ++k;
    out.push_back(p[k]);
    i = k;
  }
  return out;
}

}  // namespace manava::navigation
