// Goal-rooted cost field for the social planner's A* step (thesis Alg. .1 step 3; spec ch06 §4):
// one Dijkstra from the goal per (goal, map revision), then every path to that goal is read off
// by descent in O(path) — replans with the same goal never search the whole map again.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "manava/navigation/grid_search.h"

namespace manava::navigation {

/// Counters of a GoalCostField (benchmarks and tests read them).
struct CostFieldStats {
  int builds = 0;              ///< full Dijkstra runs from a goal
  int reuses = 0;              ///< queries answered by descent on a cached field
  int rejected = 0;            ///< cached field refused: its path met a cell blocked since it was built
  int mask_updates = 0;        ///< traversability re-derived after a structure revision change
  int corridor_builds = 0;     ///< fields built coarse-to-fine (inside a corridor of a coarse path)
  int corridor_fallbacks = 0;  ///< corridor builds that could not join start and goal: full field built
  int corridor_cells = 0;      ///< fine cells inside the corridor of the last corridor build
};

/// Coarse-to-fine search for large grids. A Dijkstra from the goal on the structure's coarse
/// level (a coarse cell is open when some cell of it can hold the robot and no C.3 line crosses
/// it) gives a coarse path from the start; the fine field is then built only inside the cells
/// within `corridor_m` of that path. Costs stay exact fine-grid costs along the path found; the
/// path is the shortest inside the corridor, so it can be longer than the exact optimum (the
/// ratio is measured in bench/navigation_bench.cpp and tested on random maps). When the corridor
/// holds no path (the coarse level is optimistic), the full field is built, so failures (no
/// path, C.3) are always decided by the exact full-grid search.
struct CoarseToFineParams {
  bool enabled = true;
  std::size_t min_cells = 2'000'000;  ///< grids with fewer cells use the exact full field (LAAS 1x: 0.8 M)
  double corridor_m = 0.6;            ///< half-width of the fine corridor around the coarse path
};

/// Shortest 8-connected paths to a fixed goal, cached.
///
/// Traversable cells are free cells with clearance >= the inflation radius that are not in the
/// static blocked set (e.g. the planner's C.3 IBLs), minus the outermost ring of the grid
/// (queries touching it fall back to GridSearch). Moves cost 1 and 99/70 cells (√2 to 5e-5),
/// no corner cutting — the same graph as GridSearch. Cells within `start_escape_m` of the
/// start are exempt from the inflation, as in GridSearch.
///
/// Invalidation: the field is keyed by goal cell, inflation and Structure::revision. When the
/// revision changes, traversability is re-derived and compared cell by cell. Cells that became
/// blocked (a newly seen obstacle) only raise costs, so a cached descent path that touches none of
/// them is still optimal and is reused; a path that touches one triggers a rebuild. Cells that
/// became traversable (an obstacle removed) drop the field.
///
/// Borrows grid and structure (they must outlive it); not thread-safe (one per planner).
class GoalCostField {
 public:
  GoalCostField(const OccupancyGrid& grid, const Structure& structure);

  /// Fills `blocked` (sized to the grid, zeroed) with cells no query may use; re-run on every
  /// structure revision change. Setting it drops the cache.
  using BlockedFn = std::function<void(const OccupancyGrid&, const Structure&, std::vector<std::uint8_t>& blocked)>;
  void setStaticBlocked(BlockedFn fn);

  /// Same contract as GridSearch::search. `extra_blocked` and `off_voronoi_penalty` are not
  /// supported here: such requests (and ones touching the grid's outer ring) are forwarded to
  /// `fallback`.
  SearchResult search(const SearchRequest& req, GridSearch& fallback);

  /// Cost to the current goal in metres (infinity without a field or when unreachable). For a
  /// corridor field, cells outside the corridor get the coarse level's estimate (coarse cells).
  double costToGoal(Cell c) const;
  void setCoarseToFine(const CoarseToFineParams& p) {
    c2f_ = p;
    invalidate();
  }
  const CoarseToFineParams& coarseToFine() const { return c2f_; }
  /// True when the current field was built inside a corridor.
  bool corridorField() const { return goal_idx_ >= 0 && corridor_; }
  /// Forgets the field and the traversability (the next query rebuilds both).
  void invalidate();
  const CostFieldStats& stats() const { return stats_; }
  /// The static blocked set of the current revision (empty before the first query).
  const std::vector<std::uint8_t>& staticBlocked() const { return static_blocked_; }

 private:
  bool refreshMask(double inflation_m);
  void fullMask();
  bool useCorridor() const;
  enum class CorridorBuild { kBuilt, kNoCoarsePath, kTimeout };
  CorridorBuild buildCorridor(int start_idx, int goal_idx, const Deadline& dl);
  void clearCorridor();
  bool build(int goal_idx, const Deadline& dl);
  bool descend(int from_idx, std::vector<int>& cells) const;

  const OccupancyGrid& grid_;
  const Structure& structure_;
  BlockedFn blocked_fn_;
  std::vector<std::uint8_t> static_blocked_;
  std::vector<std::uint8_t> mask_;   ///< traversable by the field (outer ring 0)
  std::vector<std::uint8_t> dirty_;  ///< became blocked since the field was built
  bool any_dirty_ = false;
  bool have_mask_ = false;
  std::uint64_t revision_ = 0;
  double inflation_m_ = -1.0;
  std::vector<std::int32_t> cost_;  ///< in units of 1/70 cell, kUnreached when not reached
  std::vector<std::int32_t> next_;  ///< neighbour one step closer to the goal
  int goal_idx_ = -1;
  int settled_ = 0;  ///< cells settled by the last build
  // Scratch of the start-escape search.
  std::vector<std::int32_t> local_g_;
  std::vector<std::int32_t> local_parent_;
  std::vector<std::uint32_t> local_stamp_;
  std::uint32_t local_gen_ = 0;
  std::vector<std::vector<std::int32_t>> ring_;
  CostFieldStats stats_;
  // Coarse-to-fine state.
  CoarseToFineParams c2f_;
  bool mask_full_ = false;  ///< mask_ holds the whole grid's traversability (else only corridor cells)
  bool corridor_ = false;   ///< the field was built inside a corridor
  std::vector<std::int32_t> corridor_blocks_;        ///< coarse cells of the last corridor (mask_, cost_ set there)
  std::vector<std::uint8_t> coarse_static_blocked_;  ///< coarse cells holding a statically blocked cell (C.3)
  std::vector<std::uint8_t> coarse_mask_;            ///< padded by one ring of closed cells
  std::vector<std::int32_t> coarse_cost_;
  std::vector<std::int32_t> coarse_next_;
  std::vector<std::uint8_t> coarse_in_corridor_;
  int coarse_goal_ = -1;  ///< padded coarse index of the goal of the coarse field
};

}  // namespace manava::navigation
