#include "manava/navigation/global_planner.h"

#include <cstdio>

#include "path_util.h"

namespace manava::navigation {

namespace {

std::string point(const Vec2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f)", p.x(), p.y());
  return buf;
}

/// Why a point cannot be an end of a path, or "" when it can.
std::string cellProblem(const OccupancyGrid& g, const Vec2& p) {
  const Cell c = g.cellAt(p);
  if (!g.inside(c)) {
    const Vec2 lo = g.origin();
    const Vec2 hi = lo + g.resolution() * Vec2(g.width(), g.height());
    char buf[128];
    std::snprintf(buf, sizeof buf, "is off the map (x %.2f..%.2f, y %.2f..%.2f)", lo.x(), hi.x(), lo.y(), hi.y());
    return buf;
  }
  if (g.at(c) == CellState::kOccupied) return "is in an occupied cell (a wall)";
  if (g.at(c) == CellState::kUnknown) return "is in unknown space";
  return "";
}

/// 8-connected flood fill of free cells from `from`; true when `to` is reached.
bool sameFreeRegion(const OccupancyGrid& g, Cell from, Cell to) {
  if (g.blocked(from) || g.blocked(to)) return false;
  std::vector<std::uint8_t> seen(g.size(), 0);
  std::vector<int> stack{g.index(from)};
  seen[static_cast<std::size_t>(stack.back())] = 1;
  const int target = g.index(to);
  const int w = g.width();
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    if (i == target) return true;
    const int x = i % w, y = i / w;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell n{x + dx, y + dy};
        if (g.blocked(n)) continue;
        const int j = g.index(n);
        if (seen[static_cast<std::size_t>(j)]) continue;
        seen[static_cast<std::size_t>(j)] = 1;
        stack.push_back(j);
      }
    }
  }
  return false;
}

}  // namespace

Outcome checkEndpoints(const OccupancyGrid& grid, const Vec2& start_M, const Vec2& goal_M) {
  Outcome o;
  if (const std::string why = cellProblem(grid, start_M); !why.empty()) {
    o.status = Status::kInvalidStart;
    o.failures.push_back({"endpoints", "start", {}, "start " + point(start_M) + " " + why});
    return o;
  }
  if (const std::string why = cellProblem(grid, goal_M); !why.empty()) {
    o.status = Status::kInvalidGoal;
    o.failures.push_back({"endpoints", "goal", {}, "goal " + point(goal_M) + " " + why});
    return o;
  }
  if (!sameFreeRegion(grid, grid.cellAt(start_M), grid.cellAt(goal_M))) {
    o.status = Status::kInvalidGoal;
    o.failures.push_back({"endpoints",
                          "goal",
                          {},
                          "goal " + point(goal_M) + " is in another connected free region than the start " +
                              point(start_M) + " (no free cells join them)"});
  }
  return o;
}

Outcome explainNoPath(const OccupancyGrid& grid, const Vec2& start_M, const Vec2& goal_M, double robot_radius_m,
                      const std::string& stage) {
  Outcome o = checkEndpoints(grid, start_M, goal_M);
  if (!o.ok()) {
    for (FailureRecord& f : o.failures) f.stage = stage;
    return o;
  }
  o.status = Status::kInfeasible;
  char buf[160];
  std::snprintf(buf, sizeof buf, "no passage between %s and %s is wide enough for the robot (radius %.2f m)",
                point(start_M).c_str(), point(goal_M).c_str(), robot_radius_m);
  o.failures.push_back({stage, "robot_radius", {}, buf});
  return o;
}

/// kTimeout with its record when the deadline passed before the planner started.
static bool expiredOnEntry(const Deadline& deadline, PlanResult& out) {
  if (!deadline.expired()) return false;
  out.status = Status::kTimeout;
  out.failures.push_back({"start", "deadline", {}, "the deadline had passed before planning started"});
  return true;
}

Outcome searchOutcome(const SearchResult& sr, const OccupancyGrid& grid, const Vec2& start_M, const Vec2& goal_M,
                      double robot_radius_m, const std::string& stage) {
  Outcome o;
  switch (sr.status) {
    case SearchStatus::kFound: return o;
    case SearchStatus::kTimeout:
      o.status = Status::kTimeout;
      o.failures.push_back({stage, "deadline", {{"expanded", sr.expanded}}, "the deadline passed during the search"});
      return o;
    case SearchStatus::kStartBlocked:
    case SearchStatus::kGoalBlocked:
    case SearchStatus::kNoPath: return explainNoPath(grid, start_M, goal_M, robot_radius_m, stage);
  }
  return o;
}

ShortestPlanner::ShortestPlanner(const OccupancyGrid& grid, const Structure& structure, double robot_radius_m,
                                 ShortestParams params)
    : grid_(grid), radius_m_(robot_radius_m), params_(params), search_(grid, structure) {}

PlanResult ShortestPlanner::plan(const PlanRequest& req, const Deadline& deadline) {
  return plan(req, deadline, nullptr);
}

PlanResult ShortestPlanner::plan(const PlanRequest& req, const Deadline& deadline,
                                 const std::vector<std::uint8_t>* extra) {
  Stopwatch sw;
  PlanResult out;
  if (expiredOnEntry(deadline, out)) return out;
  // With the margin first (off the walls), then at the bare radius where the map is tighter.
  double inflation = radius_m_ + params_.wall_margin_m;
  SearchResult sr = search_.search({.start_M = req.start_M,
                                    .goal_M = req.goal_M,
                                    .inflation_m = inflation,
                                    .extra_blocked = extra,
                                    .deadline = deadline});
  if (sr.status == SearchStatus::kNoPath && params_.wall_margin_m > 0.0) {
    inflation = radius_m_;
    sr = search_.search({.start_M = req.start_M,
                         .goal_M = req.goal_M,
                         .inflation_m = inflation,
                         .extra_blocked = extra,
                         .deadline = deadline});
  }
  const Outcome o = searchOutcome(sr, grid_, req.start_M, req.goal_M, radius_m_, "shortest");
  out.status = o.status;
  out.failures = o.failures;
  if (sr.status == SearchStatus::kFound) {
    out.milestones_M = search_.shortcut(sr.path_M, inflation, extra);
    out.path_M = detail::densify(out.milestones_M, 0.05);
    out.length_m = polylineLength(out.path_M);
  }
  out.plan_ms = sw.elapsedMs();
  return out;
}

VoronoiPlanner::VoronoiPlanner(const OccupancyGrid& grid, const Structure& structure, double robot_radius_m)
    : grid_(grid), radius_m_(robot_radius_m), search_(grid, structure) {}

PlanResult VoronoiPlanner::plan(const PlanRequest& req, const Deadline& deadline) {
  Stopwatch sw;
  PlanResult out;
  if (expiredOnEntry(deadline, out)) return out;
  SearchResult sr = search_.search({.start_M = req.start_M,
                                    .goal_M = req.goal_M,
                                    .inflation_m = radius_m_,
                                    .off_voronoi_penalty = 20.0,
                                    .deadline = deadline});
  const Outcome o = searchOutcome(sr, grid_, req.start_M, req.goal_M, radius_m_, "voronoi");
  out.status = o.status;
  out.failures = o.failures;
  if (sr.status == SearchStatus::kFound) {
    out.milestones_M = sr.path_M;
    out.path_M = detail::densify(detail::chaikin(sr.path_M, 2), 0.05);  // staircase rounded, still on the skeleton
    out.length_m = polylineLength(out.path_M);
  }
  out.plan_ms = sw.elapsedMs();
  return out;
}

}  // namespace manava::navigation
