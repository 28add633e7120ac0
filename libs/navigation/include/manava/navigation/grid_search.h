// Grid A* for the milestone planner (thesis Alg. .1 step 3 "find_path") and the baselines
// (plain shortest path, Voronoi-skeleton path), plus line-of-sight shortcutting.
#pragma once

#include <cstdint>
#include <vector>

#include "manava/core/deadline.h"
#include "manava/core/math.h"
#include "manava/navigation/grid_map.h"
#include "manava/navigation/structure.h"

namespace manava::navigation {

/// Outcome of a search; planners report it as data, never as an exception.
enum class SearchStatus { kFound, kStartBlocked, kGoalBlocked, kNoPath, kTimeout };
const char* toString(SearchStatus s);
/// kStartBlocked or kGoalBlocked when an end of a query lies on a blocked cell, kFound otherwise.
SearchStatus endpointStatus(const OccupancyGrid& grid, const Cell& start, const Cell& goal);

/// One A* query on the grid. Cells closer than `inflation_m` to a blocked cell are not traversable
/// (the robot is a disc); cells within `start_escape_m` of the start are exempt so a robot that
/// starts near a wall can leave.
struct SearchRequest {
  Vec2 start_M = Vec2::Zero();
  Vec2 goal_M = Vec2::Zero();
  double inflation_m = 0.3;
  double start_escape_m = 0.5;
  /// Extra cost factor of cells that are not Voronoi cells (0: plain shortest path; the
  /// Voronoi baseline uses a large value so the path runs along the skeleton).
  double off_voronoi_penalty = 0.0;
  /// Optional per-cell extra blocking (1 = blocked): C.3 IBLs, people treated as obstacles.
  const std::vector<std::uint8_t>* extra_blocked = nullptr;
  Deadline deadline = Deadline::never();
};

struct SearchResult {
  SearchStatus status = SearchStatus::kNoPath;
  std::vector<Vec2> path_M;  ///< cell centres from start to goal (first = start, last = goal)
  double length_m = 0.0;
  int expanded = 0;
};

/// A* over 8-connected cells with an octile heuristic. Holds reusable scratch memory, so one
/// instance per thread; the grid and structure are borrowed and must outlive it.
class GridSearch {
 public:
  GridSearch(const OccupancyGrid& grid, const Structure& structure);

  SearchResult search(const SearchRequest& req);

  /// True when a disc of radius `clearance_m` can slide from a to b (sampled at half cells).
  bool lineFree(const Vec2& a_M, const Vec2& b_M, double clearance_m,
                const std::vector<std::uint8_t>* extra_blocked = nullptr) const;

  /// Greedy string pulling: keeps a point only where the straight line to a later one is not
  /// free at `clearance_m`. Endpoints are kept.
  std::vector<Vec2> shortcut(const std::vector<Vec2>& path_M, double clearance_m,
                             const std::vector<std::uint8_t>* extra_blocked = nullptr) const;

  const OccupancyGrid& grid() const { return grid_; }
  const Structure& structure() const { return structure_; }

 private:
  const OccupancyGrid& grid_;
  const Structure& structure_;
  std::vector<float> g_;
  std::vector<std::int32_t> parent_;
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> closed_;
  std::uint32_t generation_ = 0;
  // Free cells with clearance >= base_inflation_, for the structure revision base_revision_.
  std::vector<std::uint8_t> base_;
  std::uint64_t base_revision_ = 0;
  float base_inflation_ = -1.0f;
};

/// Length of a polyline in metres.
double polylineLength(const std::vector<Vec2>& p);

}  // namespace manava::navigation
