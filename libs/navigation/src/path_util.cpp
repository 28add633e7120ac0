#include "path_util.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace manava::navigation::detail {

std::vector<double> cumulative(const std::vector<Vec2>& p) {
  std::vector<double> a(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) a[i] = a[i - 1] + (p[i] - p[i - 1]).norm();
  return a;
}

std::pair<std::size_t, Vec2> projectOntoPolyline(const std::vector<Vec2>& p, const Vec2& q) {
  if (p.size() < 2) return {0, p.empty() ? q : p.front()};
  double best = 1e18;
  std::pair<std::size_t, Vec2> out{0, p.front()};
  for (std::size_t i = 0; i + 1 < p.size(); ++i) {
    const Vec2 d = p[i + 1] - p[i];
    const double l2 = d.squaredNorm();
    const double t = l2 > 1e-12 ? std::clamp((q - p[i]).dot(d) / l2, 0.0, 1.0) : 0.0;
    const Vec2 x = p[i] + t * d;
    const double e = (x - q).squaredNorm();
    if (e < best) {
      best = e;
      out = {i, x};
    }
  }
  return out;
}

double arcParam(const std::vector<Vec2>& path, const Vec2& q) {
  if (path.size() < 2) return 0.0;
  const auto [seg, x] = projectOntoPolyline(path, q);
  double s = 0.0;
  for (std::size_t i = 0; i < seg; ++i) s += (path[i + 1] - path[i]).norm();
  return s + (x - path[seg]).norm();
}

std::vector<Vec2> densify(const std::vector<Vec2>& p, double step) {
  if (p.size() < 2) return p;
  std::vector<Vec2> out{p.front()};
  for (std::size_t i = 1; i < p.size(); ++i) {
    const Vec2 d = p[i] - p[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step)));
    for (int k = 1; k <= n; ++k) out.push_back(p[i - 1] + d * (static_cast<double>(k) / n));
  }
  return out;
}

std::vector<Vec2> dedupe(const std::vector<Vec2>& p, double gap) {
  if (p.size() < 2) return p;
  std::vector<Vec2> out{p.front()};
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    if ((p[i] - out.back()).norm() >= gap && (p[i] - p.back()).norm() >= gap) out.push_back(p[i]);
  }
  if ((p.back() - out.back()).norm() < 1e-6 && out.size() > 1) out.pop_back();
  out.push_back(p.back());
  return out;
}

std::vector<Vec2> chaikin(const std::vector<Vec2>& p, int rounds) {
  std::vector<Vec2> cur = p;
  for (int r = 0; r < rounds && cur.size() > 2; ++r) {
    std::vector<Vec2> nxt{cur.front()};
    for (std::size_t i = 0; i + 1 < cur.size(); ++i) {
      nxt.push_back(0.75 * cur[i] + 0.25 * cur[i + 1]);
      nxt.push_back(0.25 * cur[i] + 0.75 * cur[i + 1]);
    }
    nxt.push_back(cur.back());
    cur = std::move(nxt);
  }
  return cur;
}

double minClearance(const OccupancyGrid& g, const Structure& s, const std::vector<Vec2>& p, double step) {
  double m = 1e9;
  for (const Vec2& q : densify(p, step)) m = std::min(m, s.clearance(g, q));
  return m;
}

std::vector<Crossing> extractCrossings(const OccupancyGrid& g, const Structure& s, const std::vector<Vec2>& path) {
  std::vector<Crossing> out;
  std::set<int> seen;
  for (std::size_t i = 0; i < path.size(); ++i) {
    const Cell c = g.cellAt(path[i]);
    if (!g.inside(c)) continue;
    const int id = s.ibl_at[static_cast<std::size_t>(g.index(c))];
    if (id < 0 || seen.count(id)) continue;
    seen.insert(id);
    const Ibl& ibl = s.ibls[static_cast<std::size_t>(id)];
    const Vec2 dir = path[std::min(i + 1, path.size() - 1)] - path[i > 0 ? i - 1 : 0];
    const Vec2 u = ibl.p2_M - ibl.p1_M;
    const double cr = dir.x() * (ibl.p1_M - path[i]).y() - dir.y() * (ibl.p1_M - path[i]).x();
    Crossing x;
    x.ibl = id;
    x.left_end_M = cr > 0 ? ibl.p1_M : ibl.p2_M;
    x.right_end_M = cr > 0 ? ibl.p2_M : ibl.p1_M;
    const Vec2 e = (x.right_end_M - x.left_end_M).normalized();
    x.s_m = std::clamp((path[i] - x.left_end_M).dot(e), 0.0, u.norm());
    x.point_M = x.left_end_M + x.s_m * e;
    out.push_back(x);
  }
  return out;
}

namespace {
CrossingLabel staticLabel(const Ibl& l) {
  return (l.kind == IblKind::kNarrow || l.kind == IblKind::kDoor || l.kind == IblKind::kCorridor)
             ? CrossingLabel::kNarrow
             : CrossingLabel::kWide;
}
}  // namespace

void labelCrossings(const Structure& s, const std::vector<Crossing>& cbp, std::map<int, CrossingLabel>& labels) {
  for (std::size_t i = 0; i < cbp.size(); ++i) {
    const Ibl& l = s.ibls[static_cast<std::size_t>(cbp[i].ibl)];
    if (l.kind != IblKind::kCorridor) {
      labels[l.id] = staticLabel(l);
      continue;
    }
    // A corridor run along the path: consecutive crossings of one corridor component.
    std::size_t j = i;
    while (j + 1 < cbp.size() && s.ibls[static_cast<std::size_t>(cbp[j + 1].ibl)].component == l.component) ++j;
    labels[cbp[i].ibl] = CrossingLabel::kCorridorEntry;
    labels[cbp[j].ibl] = j > i ? CrossingLabel::kCorridorExit : CrossingLabel::kCorridorEntry;
    Vec2 last = cbp[i].point_M;
    for (std::size_t k = i + 1; k < j; ++k) {
      // Keep one inner crossing every 2 m active (labelled as an entry so S.1 applies), so the
      // straight entry→exit line cannot cut a curved corridor (spec §9.3 INTERP).
      if ((cbp[k].point_M - last).norm() >= 2.0) {
        labels[cbp[k].ibl] = CrossingLabel::kCorridorEntry;
        last = cbp[k].point_M;
      } else {
        labels[cbp[k].ibl] = CrossingLabel::kInactive;
      }
    }
    i = j;
  }
}

void labelNewCrossings(const Structure& s, const std::vector<Crossing>& cbp, std::map<int, CrossingLabel>& labels) {
  for (const Crossing& c : cbp) {
    if (labels.count(c.ibl)) continue;
    const Ibl& l = s.ibls[static_cast<std::size_t>(c.ibl)];
    labels[c.ibl] = l.kind == IblKind::kCorridor ? CrossingLabel::kInactive : staticLabel(l);
  }
}

void markIbl(const OccupancyGrid& g, const Ibl& ibl, std::vector<std::uint8_t>& blocked) {
  for (const Vec2& p : densify({ibl.p1_M, ibl.p2_M}, 0.5 * g.resolution())) {
    const Cell c = g.cellAt(p);
    for (int dy = 0; dy <= 1; ++dy) {
      for (int dx = 0; dx <= 1; ++dx) {  // two cells thick so 8-connected moves cannot slip through
        const Cell n{c.x + dx, c.y + dy};
        if (g.inside(n)) blocked[static_cast<std::size_t>(g.index(n))] = 1;
      }
    }
  }
}

bool applyStaticRules(const RuleSet& R, const Ibl& ibl, Crossing& c, double res) {
  const double L = ibl.length_m;
  double s = c.s_m;
  std::string rule;
  const bool s1_label = c.label == CrossingLabel::kNarrow || c.label == CrossingLabel::kCorridorEntry ||
                        c.label == CrossingLabel::kCorridorExit;
  if (R.enabled.s1 && s1_label) {
    s = (R.traffic == TrafficSide::kRight ? R.s1_fraction : 1.0 - R.s1_fraction) * L;
    rule = "S1";
  }
  // C.2 (and S.4 at occluding corners): keep the required distance from each IBL end.
  const bool left_is_p1 = (c.left_end_M - ibl.p1_M).norm() < 1e-9;
  const bool left_corner = left_is_p1 ? ibl.p1_convex_corner : ibl.p2_convex_corner;
  const bool right_corner = left_is_p1 ? ibl.p2_convex_corner : ibl.p1_convex_corner;
  double dl = R.enabled.c2 ? R.d2() : R.robot.radius_m;
  double dr = dl;
  if (R.enabled.s4 && left_corner) dl = std::max(dl, R.s4_clearance_m);
  if (R.enabled.s4 && right_corner) dr = std::max(dr, R.s4_clearance_m);
  if (s < dl) {
    s = std::min(dl, 0.5 * L);
    rule = dl > R.d2() ? "S4" : "C2";
  }
  if (L - s < dr) {
    s = std::max(L - dr, 0.5 * L);
    rule = dr > R.d2() ? "S4" : "C2";
  }
  if (std::abs(s - c.s_m) <= 0.5 * res) return false;
  c.s_m = s;
  c.point_M = c.left_end_M + s * (c.right_end_M - c.left_end_M).normalized();
  c.rule = rule;
  return true;
}

std::vector<Vec2> assembleMilestones(const GridSearch& search, const std::vector<Vec2>& sp,
                                     const std::vector<std::size_t>& fixed_index, const std::vector<Crossing>& cbp,
                                     const RuleSet& rules) {
  // Milestones by their position along SP: fixed ones by index, crossings by projection.
  std::vector<std::pair<double, Vec2>> keyed;
  const std::vector<double> arc = cumulative(sp);
  for (std::size_t k = 0; k < fixed_index.size(); ++k) keyed.emplace_back(arc[fixed_index[k]], sp[fixed_index[k]]);
  for (const Crossing& c : cbp) {
    if (c.label == CrossingLabel::kInactive || c.processed) continue;  // processed ones are fixed already
    keyed.emplace_back(arcParam(sp, c.point_M), c.point_M);
  }
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Vec2> out{sp.front()};
  std::size_t from = 0;
  for (std::size_t k = 1; k < keyed.size(); ++k) {
    // Corners of SP between consecutive milestones (string pulling), so the spline cannot cut walls.
    std::size_t to = from;
    while (to + 1 < sp.size() && arc[to] < keyed[k].first - 1e-9) ++to;
    std::vector<Vec2> piece(sp.begin() + static_cast<std::ptrdiff_t>(from),
                            sp.begin() + static_cast<std::ptrdiff_t>(to) + 1);
    if (piece.size() >= 3) {
      piece.front() = out.back();
      piece.back() = keyed[k].second;
      std::vector<Vec2> sc = search.shortcut(piece, rules.d2());
      if (sc.size() > 2 && sc.size() * 4 > piece.size()) sc = search.shortcut(piece, rules.robot.radius_m);
      out.insert(out.end(), sc.begin() + 1, sc.end() - 1);
    }
    out.push_back(keyed[k].second);
    from = to;
  }
  return out;
}

}  // namespace manava::navigation::detail
